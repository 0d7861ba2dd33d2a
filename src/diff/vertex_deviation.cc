// SPDX-License-Identifier: GPL-3.0-or-later
// Symmetric nearest-vertex distance between two assets, on a uniform hash grid.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "src/diff/diff.h"
#include "src/diff/surface.h"

namespace meshpress::diff {
namespace {

struct CellKey {
  std::int64_t x, y, z;
  bool operator==(const CellKey&) const = default;
};
struct CellHash {
  std::size_t operator()(const CellKey& k) const {
    std::uint64_t h = static_cast<std::uint64_t>(k.x) * 0x9E3779B97F4A7C15ull;
    h ^= static_cast<std::uint64_t>(k.y) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
    h ^= static_cast<std::uint64_t>(k.z) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
    return static_cast<std::size_t>(h);
  }
};

// The distinct corner positions of a surface's triangles.
std::vector<Vec3> Corners(const Surface& s) {
  std::vector<Vec3> v;
  v.reserve(s.triangles.size() * 3);
  for (const SurfaceTriangle& t : s.triangles)
    for (const Vec3& p : t.p) v.push_back(p);
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

class PointGrid {
 public:
  PointGrid(const std::vector<Vec3>& points, double cell) : points_(points), cell_(cell) {
    for (std::uint32_t i = 0; i < points.size(); ++i) cells_[Key(points[i])].push_back(i);
  }
  double Nearest(const Vec3& q) const {
    if (points_.empty()) return INFINITY;
    const CellKey c = Key(q);
    double best = INFINITY;
    // Ring r holds the cells at Chebyshev distance r; any point beyond ring r is at least
    // r * cell away, so stop once the best is within that.
    for (std::int64_t r = 0; r <= kMaxRing; ++r) {
      for (std::int64_t dx = -r; dx <= r; ++dx)
        for (std::int64_t dy = -r; dy <= r; ++dy)
          for (std::int64_t dz = -r; dz <= r; ++dz) {
            if (std::max({std::llabs(dx), std::llabs(dy), std::llabs(dz)}) != r) continue;
            auto it = cells_.find({c.x + dx, c.y + dy, c.z + dz});
            if (it == cells_.end()) continue;
            for (std::uint32_t i : it->second) best = std::min(best, Distance(q, points_[i]));
          }
      if (best <= static_cast<double>(r) * cell_) return best;
    }
    for (const Vec3& p : points_) best = std::min(best, Distance(q, p));  // far outlier
    return best;
  }

 private:
  static constexpr std::int64_t kMaxRing = 8;
  static double Distance(const Vec3& a, const Vec3& b) {
    return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                     (a[2] - b[2]) * (a[2] - b[2]));
  }
  CellKey Key(const Vec3& p) const {
    return {static_cast<std::int64_t>(std::floor(p[0] / cell_)),
            static_cast<std::int64_t>(std::floor(p[1] / cell_)),
            static_cast<std::int64_t>(std::floor(p[2] / cell_))};
  }
  const std::vector<Vec3>& points_;
  double cell_;
  std::unordered_map<CellKey, std::vector<std::uint32_t>, CellHash> cells_;
};

double OneWay(const std::vector<Vec3>& from, const std::vector<Vec3>& to, double cell) {
  PointGrid grid(to, cell);
  double worst = 0;
  for (const Vec3& p : from) worst = std::max(worst, grid.Nearest(p));
  return worst;
}

}  // namespace

double VertexDeviation(const model::Asset& a, const model::Asset& b) {
  const Surface sa = BuildSurface(a), sb = BuildSurface(b);
  const std::vector<Vec3> va = Corners(sa), vb = Corners(sb);
  if (va.empty() && vb.empty()) return 0;
  if (va.empty() || vb.empty()) return INFINITY;
  // Cells of about the mean spacing of the points keep buckets small.
  const double diag = std::max(sa.diagonal(), 1e-30);
  const double cell =
      std::max(diag / std::cbrt(static_cast<double>(va.size() + vb.size())), diag * 1e-9);
  return std::max(OneWay(va, vb, cell), OneWay(vb, va, cell));
}

}  // namespace meshpress::diff
