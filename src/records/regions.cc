// SPDX-License-Identifier: GPL-3.0-or-later
// The records' regions: seed-plane growth with tolerances, and the groups and region lists of
// a submesh from its records' roots.
#include "src/records/regions.h"

#include <cmath>

#include "src/geometry/predicates.h"

namespace meshpress::records {
namespace {

using Vec3 = std::array<double, 3>;

}  // namespace

std::vector<std::uint32_t> GrowRegions(const std::vector<TriangleRecord>& records,
                                       const std::vector<Vec3>& positions, double cos_limit,
                                       double distance) {
  constexpr std::uint32_t kUnassigned = 0xFFFFFFFFu;
  const std::uint32_t n = static_cast<std::uint32_t>(records.size());
  std::vector<std::uint32_t> root(n, kUnassigned);
  std::vector<std::uint32_t> stack;
  for (std::uint32_t seed = 0; seed < n; ++seed) {
    if (root[seed] != kUnassigned) continue;
    root[seed] = seed;
    const TriangleRecord& sr = records[seed];
    if (!sr.eligible) continue;
    // The seed's plane: through its first corner, with its unit normal.
    const Vec3& origin = positions[sr.position[0]];
    Vec3 normal =
        geometry::TriangleNormal(origin, positions[sr.position[1]], positions[sr.position[2]]);
    double len = std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
    for (double& c : normal) c /= len;
    stack.assign(1, seed);
    while (!stack.empty()) {
      std::uint32_t r = stack.back();
      stack.pop_back();
      for (std::uint32_t e = 0; e < 3; ++e) {
        if (!records[r].mergeable[e]) continue;
        std::uint32_t y = records[r].neighbour[e] / 3;
        if (root[y] != kUnassigned) continue;
        const TriangleRecord& ry = records[y];
        Vec3 ny = geometry::TriangleNormal(positions[ry.position[0]], positions[ry.position[1]],
                                           positions[ry.position[2]]);
        double ly = std::sqrt(ny[0] * ny[0] + ny[1] * ny[1] + ny[2] * ny[2]);
        bool ok =
            (normal[0] * ny[0] + normal[1] * ny[1] + normal[2] * ny[2]) / ly >= cos_limit - 1e-15;
        for (int k = 0; k < 3 && ok; ++k) {
          const Vec3& p = positions[ry.position[k]];
          double dist = std::fabs((p[0] - origin[0]) * normal[0] + (p[1] - origin[1]) * normal[1] +
                                  (p[2] - origin[2]) * normal[2]);
          ok = dist <= distance;
        }
        if (!ok) continue;
        root[y] = seed;
        stack.push_back(y);
      }
    }
  }
  return root;
}

void AssignRegions(std::vector<std::uint32_t> root, bool exact, TriangleRecordSet& set) {
  const std::uint32_t n = static_cast<std::uint32_t>(set.records.size());
  std::vector<std::uint32_t> size(n, 0);
  for (std::uint32_t r = 0; r < n; ++r) ++size[root[r]];
  std::size_t in_regions = 0;
  for (std::uint32_t r = 0; r < n; ++r) in_regions += size[root[r]] >= 2;
  set.group1.reserve(n - in_regions);
  set.group2.reserve(in_regions);
  std::vector<std::int32_t> region_of_root(n, -1);
  std::uint32_t regions = 0;
  for (std::uint32_t r = 0; r < n; ++r) {
    std::uint32_t rt = root[r];
    if (size[rt] < 2) {
      set.group1.push_back(r);
      continue;
    }
    if (region_of_root[rt] < 0) region_of_root[rt] = static_cast<std::int32_t>(regions++);
    set.records[r].region = region_of_root[rt];
    set.group2.push_back(r);
  }
  set.regions.Assign(set.records, regions);
  // In exact mode mergeable neighbours were united, so they share a region.
  if (!exact)
    for (TriangleRecord& rec : set.records)
      for (std::uint32_t e = 0; e < 3; ++e)
        if (rec.mergeable[e] && set.records[rec.neighbour[e] / 3].region != rec.region)
          rec.mergeable[e] = false;
}

}  // namespace meshpress::records
