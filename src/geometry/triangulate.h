// SPDX-License-Identifier: GPL-3.0-or-later
// The constrained Delaunay triangulation of a polygon with holes: the only part of meshpress
// that uses CGAL (implemented in triangulate.cc, with the exact predicates' slow paths).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "src/geometry/predicates.h"

namespace meshpress::geometry {

// Constrained Delaunay triangulation of the region bounded by `segments` (pairs of indices
// into `points`): the faces at odd nesting depth (inside the outer loops, outside the holes)
// are returned counter-clockwise, as indices into `points`. No point is added: constraints
// that cross, duplicate points and points on a constraint they do not end make it fail with
// a reason in `error` (and an empty result). Cost O(n log n) expected.
struct TriangulationResult {
  bool ok = false;
  std::string error;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};
// `result` is overwritten (its vectors' storage is reused).
void TriangulatePolygon(const std::vector<Point2>& points,
                        const std::vector<std::pair<std::uint32_t, std::uint32_t>>& segments,
                        TriangulationResult& result);

}  // namespace meshpress::geometry
