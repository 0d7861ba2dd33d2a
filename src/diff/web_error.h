// SPDX-License-Identifier: GPL-3.0-or-later
// The error of a lossy re-encoding (web delivery), one definition for publish's report and
// for the benchmark's measurement of every tool's output: vertex to nearest vertex, and the
// attributes at counterpart vertices.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "src/diff/diff.h"
#include "src/diff/surface.h"
#include "src/model/asset.h"

namespace meshpress::diff {

// Triangles as corners (three per triangle) with the attributes every triangle-bearing part
// had: positions, unit normals, the first UV set and colours.
struct Corners {
  std::vector<Vec3> p;
  std::vector<Vec3> n;
  std::vector<std::array<double, 2>> uv;
  std::vector<std::array<double, 4>> c;
  bool has_n = true, has_uv = true, has_c = true;
  std::uint64_t triangles() const { return p.size() / 3; }
  // After the last part is added: drops an attribute some part lacked.
  void Finish();
};

// The corners of `surface`'s triangles (an attribute some triangle-bearing submesh lacks is
// dropped, normals are made unit length).
Corners CornersOf(const Surface& surface);

// A one-submesh Asset of the corners' positions in doubles, every corner its own vertex: the
// surface distances of diff::Diff without the submeshes, which tools regroup.
model::Asset FlatAsset(const Corners& corners);

// `v` scaled to unit length (unchanged when it is zero).
Vec3 Normalized(const Vec3& v);

// Exact nearest points of a fixed set: a k-d tree, O(n log n) to build, about O(log n) a
// query. Keeps a reference to the points.
class PointTree {
 public:
  explicit PointTree(const std::vector<Vec3>& points);
  // Squared distance from q to the nearest point (infinite when there is none).
  double Nearest2(const Vec3& q) const;
  // Appends every point within sqrt(r2) of q to `out` (indices into the points).
  void Within(const Vec3& q, double r2, std::vector<std::uint32_t>& out) const;

 private:
  void Build(std::size_t lo, std::size_t hi, int axis);
  void Search(std::size_t lo, std::size_t hi, int axis, const Vec3& q, double& best) const;
  void Collect(std::size_t lo, std::size_t hi, int axis, const Vec3& q, double r2,
               std::vector<std::uint32_t>& out) const;
  const std::vector<Vec3>& p_;
  std::vector<std::uint32_t> order_;
};

// The largest distance from a point of `from` to its nearest point of `to` (0 when `from`
// is empty, infinite when only `to` is).
double LargestNearestDistance(const std::vector<Vec3>& from, const std::vector<Vec3>& to);

// Position error of a re-encoded mesh (quantization): the largest distance from a vertex that
// a triangle of one asset uses to the nearest such vertex of the other, both ways. Unlike the
// surface distance it sees a vertex that slid within its plane.
double VertexDeviation(const model::Asset& a, const model::Asset& b);
double VertexDeviation(const Corners& a, const Corners& b);

// Attribute deviation of a lossy output, vertex to vertex. Quantization moves a vertex by up
// to some largest displacement D, which the largest distance of a decoded corner from its
// nearest original corner estimates (isolated vertices have no nearer stranger). The
// counterparts of a decoded corner are the original corners within D of it (at least its
// nearest, and all those at the same position: seams duplicate positions), and the smallest
// difference among them counts: a lower estimate that does not confuse a vertex with its seam
// neighbour. Corners among whose counterparts some original normal is zero (no direction;
// writers substitute one) are left out of the normal figures. The diff's own attribute
// comparison (at closest surface points) suits lossless outputs only: once positions move, the
// closest point of a thin part can be on its other side.
struct Deviation {
  double normal_max = 0, normal_mean = 0;  // length of the difference of unit normals
  double uv_max = 0, uv_mean = 0;          // UV units
  double colour_max = 0;                   // largest channel difference
  double position_max = 0;                 // decoded corner to its nearest original corner
};

// `n`, `uv`, `c`: which attributes to compare (both sides must have them); `diagonal` bounds
// D (to 1e-3 of it), so that a foreign output cannot make every corner a counterpart of every
// other.
Deviation AttributeDeviation(const Corners& original, const Corners& output, bool n, bool uv,
                             bool c, double diagonal);

// Everything the benchmark measures of an output against its original.
struct WebError {
  DiffReport surface;           // diff::Diff of the two FlatAssets (submeshes ignored)
  double vertex_max = 0;        // largest distance of an output corner from the original surface
  double vertex_deviation = 0;  // VertexDeviation of the corners (publish's vertex figure)
  bool normals = false, uvs = false, colours = false;  // compared (both sides have them)
  Deviation attributes;
};

WebError MeasureWebError(const Corners& original, const Corners& output,
                         const DiffOptions& options);

}  // namespace meshpress::diff
