// SPDX-License-Identifier: GPL-3.0-or-later
// Exact geometric predicates and the constrained Delaunay triangulation of a polygon with
// holes: the only part of meshpress that uses CGAL (implemented in triangulate.cc).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace meshpress::merge {

struct Point2 {
  double x = 0, y = 0;
};

// Sign (-1, 0, +1) of the orientation of (a, b, c): +1 counter-clockwise. Exact for any
// finite doubles (CGAL's filtered predicates fall back to exact arithmetic).
int Orient2D(const Point2& a, const Point2& b, const Point2& c);
// Sign of the orientation of d against the plane through a, b, c (CGAL's convention: +1 when
// d is on the positive side, i.e. a, b, c appear counter-clockwise seen from d... see
// CGAL::orientation). 0 exactly when the four points are coplanar.
int Orient3D(const std::array<double, 3>& a, const std::array<double, 3>& b,
             const std::array<double, 3>& c, const std::array<double, 3>& d);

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
TriangulationResult TriangulatePolygon(
    const std::vector<Point2>& points,
    const std::vector<std::pair<std::uint32_t, std::uint32_t>>& segments);

}  // namespace meshpress::merge
