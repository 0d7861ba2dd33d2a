// SPDX-License-Identifier: GPL-3.0-or-later
// The paper's records (JL_triangle), groups (JL_group1, JL_group2) and regions: which
// triangles of a submesh may be merged with which (architecture.md, merge steps 1-2).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <vector>

#include "src/base/status.h"
#include "src/model/asset.h"

namespace meshpress::records {

// When two neighbouring triangles are "on the same plane". Both zero (the default): exactly
// coplanar (an exact orientation test on the stored coordinates). Otherwise a region grows
// from a seed triangle while every added triangle's normal is within `angle_degrees` of the
// seed's and its corners are within `distance` (model units) of the seed's plane; one of the
// two given alone leaves the other unbounded (see Resolved).
struct RecordOptions {
  double angle_degrees = 0;
  double distance = 0;
  int threads = 0;  // submeshes built in parallel by this many threads; 0: one per core
  // Submeshes of up to this many triangles match their edges in a hash table (32 bytes a
  // triangle, so up to 32 KB, a typical L1 data cache; 42 more of keys and pairs), bigger
  // ones in lists sorted by position; the result is the same (a test compares). The table
  // is faster on small submeshes, the lists on bigger ones despite more instructions: their
  // accesses are mostly sequential, the table's random (docs/benchmarks.md, optimizer).
  std::size_t hashed_edge_records = 1024;
  bool exact() const { return angle_degrees <= 0 && distance <= 0; }
  // The tolerances as applied: an angle alone allows any distance from the seed's plane, a
  // distance alone any angle (up to 90 degrees); both or neither are taken as they are.
  RecordOptions Resolved() const {
    RecordOptions r = *this;
    if (r.angle_degrees > 0 && r.distance <= 0) r.distance = INFINITY;
    if (r.distance > 0 && r.angle_degrees <= 0) r.angle_degrees = 90;
    return r;
  }
};

// Per vertex of one geometry (the shared one or a submesh's own).
struct GeometryRecords {
  bool present = false;
  std::vector<std::uint32_t> position;  // welded position id (asset-wide)
  std::vector<std::uint32_t> skin;      // bone-assignment set id, 0 = none (empty: none)
  std::vector<std::uint8_t> moves;      // 1 when a pose or a morph keyframe moves it
                                        // (empty: nothing moves)
  // Every element but the position, in the asset's vertex buffers (valid while those are
  // unchanged).
  struct Column {
    const std::uint8_t* base;
    std::size_t stride, size;
    const std::uint8_t* at(std::uint32_t v) const { return base + stride * v; }
  };
  std::vector<Column> others;

  std::uint32_t SkinOf(std::uint32_t v) const { return skin.empty() ? 0 : skin[v]; }
  bool Moves(std::uint32_t v) const { return !moves.empty() && moves[v] != 0; }
  // Vertices v and w have identical bytes in every element but the position, and identical
  // bone assignments.
  bool SameAttributes(std::uint32_t v, std::uint32_t w) const {
    if (v == w) return true;
    if (SkinOf(v) != SkinOf(w)) return false;
    for (const Column& c : others)
      if (!SameBytes(c.at(v), c.at(w), c.size)) return false;
    return true;
  }
  // Fixed sizes compile to a few loads (vertex elements are 4 to 16 bytes, mostly).
  static bool SameBytes(const std::uint8_t* a, const std::uint8_t* b, std::size_t n) {
    switch (n) {
      case 4:
        return std::memcmp(a, b, 4) == 0;
      case 8:
        return std::memcmp(a, b, 8) == 0;
      case 12:
        return std::memcmp(a, b, 12) == 0;
      case 16:
        return std::memcmp(a, b, 16) == 0;
      default:
        return std::memcmp(a, b, n) == 0;
    }
  }
};

// One JL_triangle: three corners, three edges (corner e to corner e+1), keyed by welded
// position so that duplicated vertices still share edges. Record r is triangle r of the
// submesh's index list: its vertices are indices 3r, 3r+1, 3r+2 (not stored again).
struct TriangleRecord {
  std::array<std::uint32_t, 3> position{};  // welded position ids
  std::int32_t region = -1;                 // -1: JL_group1; else the JL_group2 region id
  bool eligible = false;                    // non-degenerate, no moving corner
  std::uint8_t axis = 2;  // eligible: DominantAxis of its normal (its projection is not degenerate)
  // Eligible: the sign of Orient2D of its corners projected along `axis` (+1 or -1), that of
  // any rotation of them too.
  std::int8_t orientation = 0;
  // Neighbour across edge e as record * 3 + its edge (fits: a submesh has at most 2^32 - 1
  // indices), or kNoNeighbour (open, non-manifold, or inconsistently oriented).
  static constexpr std::uint32_t kNoNeighbour = 0xFFFFFFFFu;
  std::array<std::uint32_t, 3> neighbour{kNoNeighbour, kNoNeighbour, kNoNeighbour};
  bool has_neighbour(int e) const { return neighbour[e] != kNoNeighbour; }
  std::array<bool, 3> mergeable{};  // the neighbour across edge e may join the same region
};

// Region id -> its records (ascending), stored in one array.
class RegionList {
 public:
  std::size_t size() const { return start_.empty() ? 0 : start_.size() - 1; }
  std::span<const std::uint32_t> operator[](std::size_t k) const {
    return {records_.data() + start_[k], start_[k + 1] - start_[k]};
  }
  // Builds the list from each record's region (-1: none) and the region count.
  void Assign(const std::vector<TriangleRecord>& records, std::uint32_t regions);

 private:
  std::vector<std::uint32_t> start_;  // region k's records: records_[start_[k], start_[k+1])
  std::vector<std::uint32_t> records_;
};

struct TriangleRecordSet {
  std::uint32_t submesh = 0;
  std::uint16_t target = 0;  // 0 = shared geometry, k = submesh k-1
  // Empty when the submesh takes part; otherwise why it does not (strips, fans, points...).
  std::string skip_reason;
  std::vector<TriangleRecord> records;
  std::vector<std::uint32_t> group1;  // JL_group1: no mergeable neighbour
  std::vector<std::uint32_t> group2;  // JL_group2: in a region of two or more
  RegionList regions;                 // region id -> its records
};

struct AssetRecords {
  // Welded positions, canonical (-0 stored as +0, NaNs quiet): equal positions, equal bits.
  std::vector<std::array<double, 3>> positions;
  // Their bounding box and largest squared distance from the origin (lo > hi: none).
  std::array<double, 3> lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
  double radius2 = 0;
  std::vector<GeometryRecords> geometries;  // by target (0 shared, k submesh k-1)
  std::vector<TriangleRecordSet> submeshes;
};

// Builds the records of every submesh of `asset`. Cost O(t log t) for t triangles.
Result<AssetRecords> BuildRecords(const model::Asset& asset, const RecordOptions& options = {});

// The boundary of region `region` of `set`: closed loops of welded position ids, each loop
// in the triangles' winding (the outer loop and its holes wind opposite ways in the plane).
std::vector<std::vector<std::uint32_t>> BoundaryLoops(const TriangleRecordSet& set,
                                                      std::uint32_t region);

}  // namespace meshpress::records
