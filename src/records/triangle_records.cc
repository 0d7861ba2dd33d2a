// SPDX-License-Identifier: GPL-3.0-or-later
// Records, groups and regions. Method: weld positions by their exact decoded values
// (geometry_records.cc), match each submesh's record edges between welded ends (in a hash
// table for small submeshes, in lists sorted by position for big ones: edge_matching.h), test
// each matched pair for the merge conditions, and flood-fill (regions.h: union-find in exact
// mode; seed-plane growth with tolerances).
#include "src/records/triangle_records.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <string>
#include <unordered_map>
#include <utility>

#include "src/base/parallel.h"
#include "src/base/scratch.h"
#include "src/geometry/predicates.h"
#include "src/records/edge_matching.h"
#include "src/records/geometry_records.h"
#include "src/records/regions.h"

namespace meshpress::records {
namespace {

using Vec3 = std::array<double, 3>;
using geometry::DominantAxis;
using geometry::Project;
using geometry::TriangleNormal;

// Below this many indices in all, the records are built on one thread.
constexpr std::size_t kParallelIndices = 60000;

// RecordOptions' "on the same plane", as the per-submesh steps test it.
struct Coplanarity {
  bool exact;
  double cos_limit;  // of the angle limit
  double distance;
};

// Why submesh `sm`, of geometry `g`, takes no part in the merge; empty when it does.
std::string SkipReason(const model::SubMesh& sm, const GeometryRecords& g) {
  const std::size_t faces = sm.index.indices.size() / 3;
  if (sm.operation_or_default() != model::kTriangleList)
    return "operation " + model::OperationName(sm.operation_or_default()) +
           " is not a triangle list";
  if (!g.present) return "geometry without a readable position element";
  if (sm.index.indices.empty()) return "no index buffer";
  if ((!sm.smoothing_groups.empty() && sm.smoothing_groups.size() != faces) ||
      (!sm.face_flags.empty() && sm.face_flags.size() != faces))
    return "per-face 3DS smoothing groups / flags do not match the triangles";
  return {};
}

// Sets rec's projection axis, the dominant axis of the normal of its corners a, b, c (where
// the triangle is not degenerate unless it is in 3D), and its orientation there (0:
// degenerate).
void Orient(const Vec3& a, const Vec3& b, const Vec3& c, TriangleRecord& rec) {
  const int axis = DominantAxis(TriangleNormal(a, b, c));
  // Orient2D of the projection, its filter first on the products the normal's component
  // along the axis is made of (relative to a: shared with the normal's).
  const int i = geometry::kOtherAxes[axis][0], j = geometry::kOtherAxes[axis][1];
  int sign = geometry::Orient2DFilter((b[i] - a[i]) * (c[j] - a[j]), (b[j] - a[j]) * (c[i] - a[i]));
  if (sign == 0) sign = geometry::Orient2D(Project(a, axis), Project(b, axis), Project(c, axis));
  rec.axis = static_cast<std::uint8_t>(axis);
  rec.orientation = static_cast<std::int8_t>(sign);
}

// One record per triangle of the index list `idx` of geometry `g`: its welded corners, and
// whether it is eligible (every index valid, no corner moving, not degenerate, its corners
// of one skin), with an eligible one's projection and orientation.
void MakeRecords(const std::vector<std::uint32_t>& idx, const GeometryRecords& g,
                 const std::vector<Vec3>& positions, std::vector<TriangleRecord>& records) {
  const std::size_t n = idx.size() / 3;
  records.resize(n);
  for (std::size_t r = 0; r < n; ++r) {
    TriangleRecord& rec = records[r];
    bool valid = true;
    const std::uint32_t* v = &idx[3 * r];
    for (int k = 0; k < 3; ++k) {
      if (v[k] >= g.position.size()) {
        valid = false;
        rec.position[k] = kNone;
      } else {
        rec.position[k] = g.position[v[k]];
        if (g.Moves(v[k])) valid = false;
      }
    }
    if (valid) {
      Orient(positions[rec.position[0]], positions[rec.position[1]], positions[rec.position[2]],
             rec);
      valid = rec.orientation != 0;
      valid = valid && g.SkinOf(v[0]) == g.SkinOf(v[1]) && g.SkinOf(v[0]) == g.SkinOf(v[2]);
    }
    rec.eligible = valid;
  }
}

// The merge conditions of neighbours x, edge e of record r (the lower), and y, edge f of
// record t: attributes continuous (the same attributes and skin at both ends: x's corner e
// sits where y's f+1; a record's corners share one skin), one 3DS smoothing mask (a region
// keeps one), the same plane and the same facing.
class MergeConditions {
 public:
  MergeConditions(const model::SubMesh& sm, const GeometryRecords& g,
                  const std::vector<TriangleRecord>& records, const std::vector<Vec3>& positions,
                  Coplanarity plane)
      : idx_(sm.index.indices),
        smoothing_(sm.smoothing_groups),
        g_(g),
        records_(records),
        positions_(positions),
        plane_(plane) {}

  bool operator()(std::uint32_t r, std::uint32_t e, std::uint32_t t, std::uint32_t f) const {
    static constexpr std::uint32_t kNext[3] = {1, 2, 0}, kLast[3] = {2, 0, 1};
    if (!g_.SameAttributes(idx_[3 * r + e], idx_[3 * t + kNext[f]]) ||
        !g_.SameAttributes(idx_[3 * r + kNext[e]], idx_[3 * t + f]) ||
        (!smoothing_.empty() && smoothing_[r] != smoothing_[t]))
      return false;
    const TriangleRecord &rx = records_[r], &ry = records_[t];
    const Vec3& p = positions_[rx.position[e]];
    const Vec3& q = positions_[rx.position[kNext[e]]];
    const Vec3& c = positions_[rx.position[kLast[e]]];
    const Vec3& d = positions_[ry.position[kLast[f]]];
    // A projection in which x is not degenerate: exactly coplanar, y is not either.
    int axis = rx.axis;
    if (plane_.exact) {
      if (geometry::Orient3D(p, q, c, d) != 0) return false;
    } else {
      Vec3 nx = TriangleNormal(p, q, c);
      axis = DominantAxis(nx);
      Vec3 ny = TriangleNormal(q, p, d);
      double lx = std::sqrt(nx[0] * nx[0] + nx[1] * nx[1] + nx[2] * nx[2]);
      double ly = std::sqrt(ny[0] * ny[0] + ny[1] * ny[1] + ny[2] * ny[2]);
      double cosang = (nx[0] * ny[0] + nx[1] * ny[1] + nx[2] * ny[2]) / (lx * ly);
      if (!(cosang >= plane_.cos_limit - 1e-15)) return false;
    }
    // Same facing: c and d on opposite sides of p->q in the plane. In a record's own
    // projection the sides are its orientation: (p, q, c) is x's corners rotated, (q, p, d)
    // y's.
    const int side_c =
        axis == rx.axis ? rx.orientation
                        : geometry::Orient2D(Project(p, axis), Project(q, axis), Project(c, axis));
    const int side_d =
        axis == ry.axis ? -ry.orientation
                        : geometry::Orient2D(Project(p, axis), Project(q, axis), Project(d, axis));
    return side_c * side_d < 0;
  }

 private:
  const std::vector<std::uint32_t>& idx_;
  const std::vector<std::uint32_t>& smoothing_;
  const GeometryRecords& g_;
  const std::vector<TriangleRecord>& records_;
  const std::vector<Vec3>& positions_;
  const Coplanarity plane_;
};

// Neighbours are pairs of edges, the only two between their ends, in opposite directions
// (they start at different ends), of two records: each record's `neighbour` and `mergeable`
// across each edge; in exact mode, mergeable neighbours united in `classes`. The matching is
// hashed for up to `hashed_records` records, sorted above (the same result).
void MatchNeighbours(std::vector<TriangleRecord>& records, const MergeConditions& mergeable,
                     bool exact, std::size_t all_positions, std::size_t hashed_records,
                     EdgeScratch& scratch, UnionFind& classes) {
  auto link = [&](std::uint32_t x, std::uint32_t y) __attribute__((always_inline)) {
    const std::uint32_t r = x / 3, e = x - 3 * r, t = y / 3, f = y - 3 * t;
    TriangleRecord &rx = records[r], &ry = records[t];
    if (r == t || rx.position[e] == ry.position[f]) return;
    rx.neighbour[e] = y;
    ry.neighbour[f] = x;
    const bool m = mergeable(r, e, t, f);
    rx.mergeable[e] = ry.mergeable[f] = m;
    if (m && exact) classes.Unite(r, t);
  };
  if (records.size() <= hashed_records)
    MatchEdgesHashed(records, scratch, link);
  else
    MatchEdgesSorted(records, all_positions, scratch, link);
}

// Submesh s's TriangleRecordSet, from the asset's per-vertex tables in `out`.
void BuildSubmeshRecords(const model::Asset& asset, std::uint32_t s, const Coplanarity& plane,
                         std::size_t hashed_records, EdgeScratch& scratch, AssetRecords& out) {
  const model::SubMesh& sm = asset.submeshes[s];
  TriangleRecordSet& set = out.submeshes[s];
  set.submesh = s;
  set.target = sm.use_shared_vertices ? 0 : static_cast<std::uint16_t>(s + 1);
  const GeometryRecords& g = out.geometries[set.target];
  set.skip_reason = SkipReason(sm, g);
  if (!set.skip_reason.empty()) return;
  MakeRecords(sm.index.indices, g, out.positions, set.records);
  UnionFind classes(plane.exact ? set.records.size() : 0);
  MatchNeighbours(set.records, MergeConditions(sm, g, set.records, out.positions, plane),
                  plane.exact, out.positions.size(), hashed_records, scratch, classes);
  AssignRegions(plane.exact
                    ? std::move(classes).Roots()
                    : GrowRegions(set.records, out.positions, plane.cos_limit, plane.distance),
                plane.exact, set);
}

}  // namespace

Result<AssetRecords> BuildRecords(const model::Asset& asset, const RecordOptions& requested) {
  const RecordOptions options = requested.Resolved();
  AssetRecords out;
  BuildGeometryRecords(asset, out);
  const Coplanarity plane{options.exact(),
                          std::cos(options.angle_degrees * std::numbers::pi / 180.0),
                          options.distance};
  // Per submesh, independently: biggest first, taken by whichever thread is free (the result
  // does not depend on the schedule). Threads only where they pay for their start.
  out.submeshes.resize(asset.submeshes.size());
  std::vector<std::uint32_t> order(asset.submeshes.size());
  std::iota(order.begin(), order.end(), 0u);
  auto size_of = [&](std::uint32_t s) { return asset.submeshes[s].index.indices.size(); };
  std::stable_sort(order.begin(), order.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return size_of(a) > size_of(b); });
  std::size_t indices = 0;
  for (const model::SubMesh& sm : asset.submeshes) indices += sm.index.indices.size();
  const unsigned threads =
      indices < kParallelIndices ? 1 : ThreadCount(options.threads, order.size());
  WorkerScratch<EdgeScratch> scratch(threads);
  ParallelFor(order.size(), threads, [&](std::size_t k, unsigned worker) {
    BuildSubmeshRecords(asset, order[k], plane, options.hashed_edge_records, scratch[worker], out);
  });
  return out;
}

void RegionList::Assign(const std::vector<TriangleRecord>& records, std::uint32_t regions) {
  start_.assign(std::size_t{regions} + 1, 0);
  for (const TriangleRecord& rec : records)
    if (rec.region >= 0) ++start_[static_cast<std::size_t>(rec.region) + 1];
  for (std::size_t k = 1; k < start_.size(); ++k) start_[k] += start_[k - 1];
  records_.resize(start_.back());
  std::vector<std::uint32_t> next(start_.begin(), start_.end() - 1);
  for (std::uint32_t r = 0; r < records.size(); ++r)
    if (records[r].region >= 0) records_[next[static_cast<std::size_t>(records[r].region)]++] = r;
}

std::vector<std::vector<std::uint32_t>> BoundaryLoops(const TriangleRecordSet& set,
                                                      std::uint32_t region) {
  std::unordered_multimap<std::uint32_t, std::uint32_t> next;
  for (std::uint32_t r : set.regions[region]) {
    const TriangleRecord& rec = set.records[r];
    for (std::uint32_t e = 0; e < 3; ++e) {
      if (rec.has_neighbour(static_cast<int>(e)) &&
          set.records[rec.neighbour[e] / 3].region == rec.region)
        continue;
      next.emplace(rec.position[e], rec.position[(e + 1) % 3]);
    }
  }
  std::vector<std::vector<std::uint32_t>> loops;
  while (!next.empty()) {
    auto it = next.begin();
    std::uint32_t start = it->first;
    std::vector<std::uint32_t> loop{start};
    std::uint32_t cur = it->second;
    next.erase(it);
    while (cur != start) {
      loop.push_back(cur);
      auto nit = next.find(cur);
      if (nit == next.end()) break;  // open chain (cannot happen for a closed region)
      cur = nit->second;
      next.erase(nit);
    }
    loops.push_back(std::move(loop));
  }
  std::sort(loops.begin(), loops.end(),
            [](const auto& a, const auto& b) { return a.size() > b.size(); });
  return loops;
}

}  // namespace meshpress::records
