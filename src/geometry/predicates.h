// SPDX-License-Identifier: GPL-3.0-or-later
// Exact geometric predicates on doubles: orientation in 2D and 3D, and the projection of a
// plane onto its dominant axis. Filtered inline; the rare uncertain cases are decided in
// triangulate.cc, the one translation unit that includes CGAL.
#pragma once

#include <array>
#include <cmath>

namespace meshpress::geometry {

struct Point2 {
  double x = 0, y = 0;
};

// The axis of the largest component of a normal (ties: the first), and a point's other two
// coordinates in cyclic order: the projection along that axis keeps a triangle's winding as
// seen from the positive axis, and the triangle's projected area is the largest of the three.
// Branch-free: on mixed planes the branches of a comparison chain are unpredictable.
inline int DominantAxis(const std::array<double, 3>& n) {
  const double ax = std::fabs(n[0]), ay = std::fabs(n[1]), az = std::fabs(n[2]);
  const int yz = ay >= az ? 1 : 2;
  return ((ax >= ay) & (ax >= az)) ? 0 : yz;
}
inline constexpr int kOtherAxes[3][2] = {{1, 2}, {2, 0}, {0, 1}};  // by axis, cyclic
inline Point2 Project(const std::array<double, 3>& p, int axis) {
  return {p[kOtherAxes[axis][0]], p[kOtherAxes[axis][1]]};
}

// CGAL's exact predicates (triangulate.cc).
int Orient2DExact(const Point2& a, const Point2& b, const Point2& c);
int Orient3DExact(const std::array<double, 3>& a, const std::array<double, 3>& b,
                  const std::array<double, 3>& c, const std::array<double, 3>& d);
// The exact predicates below decide in doubles when the sign is certain or the points are on
// one axis-aligned line or plane, and call these otherwise (out of line: rarer, and kept out
// of the callers' loops).
int Orient2DUncertain(const Point2& a, const Point2& b, const Point2& c);
int Orient3DUncertain(const std::array<double, 3>& a, const std::array<double, 3>& b,
                      const std::array<double, 3>& c, const std::array<double, 3>& d);

// Both predicates first evaluate the determinant in doubles and trust its sign when it
// exceeds Shewchuk's forward error bound for that evaluation (errboundA of "Adaptive
// Precision Floating-Point Arithmetic and Fast Robust Geometric Predicates", 1997, which
// covers the rounding of the differences too). Otherwise: points on one axis-aligned line or
// plane are exactly collinear or coplanar; coordinates whose significant bits fit in one
// window of 40 bits (2D: 60) are evaluated exactly in 128-bit integers (float coordinates of
// one mesh part, whatever their scale); for the rest CGAL's exact predicate decides. Inline: the
// records and the merge call them for every triangle and every shared edge.
inline constexpr double kOrientEpsilon = 0x1p-53;
inline constexpr double kOrient2DBound = (3.0 + 16.0 * kOrientEpsilon) * kOrientEpsilon;
inline constexpr double kOrient3DBound = (7.0 + 56.0 * kOrientEpsilon) * kOrientEpsilon;
inline constexpr double kOrientTiny = 1e-290;

// Orient2D's filter: the sign (+1 or -1) of left - right when the bound certifies it, 0 when
// it does not; left and right are the two products of a 2x2 orientation determinant of
// rounded coordinate differences (relative to any one of the three points).
inline int Orient2DFilter(double left, double right) {
  const double det = left - right;
  const double bound = kOrient2DBound * (std::fabs(left) + std::fabs(right));
  if (std::fabs(det) > bound && std::fabs(det) > kOrientTiny) return det > 0 ? 1 : -1;
  return 0;
}

// Sign (-1, 0, +1) of the orientation of (a, b, c): +1 counter-clockwise. Exact for any
// finite doubles.
inline int Orient2D(const Point2& a, const Point2& b, const Point2& c) {
  if (const int sign = Orient2DFilter((a.x - c.x) * (b.y - c.y), (a.y - c.y) * (b.x - c.x)))
    return sign;
  // A line x or y = const (boundaries along the axes) here, without the call.
  if (((a.x == c.x) & (b.x == c.x)) | ((a.y == c.y) & (b.y == c.y))) return 0;
  return Orient2DUncertain(a, b, c);
}

// Sign of the orientation of d against the plane through a, b, c: CGAL::orientation's, the
// sign of the determinant of (b - a, c - a, d - a). 0 exactly when the four points are
// coplanar.
inline int Orient3D(const std::array<double, 3>& a, const std::array<double, 3>& b,
                    const std::array<double, 3>& c, const std::array<double, 3>& d) {
  const double adx = b[0] - a[0], ady = b[1] - a[1], adz = b[2] - a[2];
  const double bdx = c[0] - a[0], bdy = c[1] - a[1], bdz = c[2] - a[2];
  const double cdx = d[0] - a[0], cdy = d[1] - a[1], cdz = d[2] - a[2];
  const double bc1 = bdx * cdy, bc2 = cdx * bdy, ca1 = cdx * ady, ca2 = adx * cdy, ab1 = adx * bdy,
               ab2 = bdx * ady;
  const double det = adz * (bc1 - bc2) + bdz * (ca1 - ca2) + cdz * (ab1 - ab2);
  const double permanent = (std::fabs(bc1) + std::fabs(bc2)) * std::fabs(adz) +
                           (std::fabs(ca1) + std::fabs(ca2)) * std::fabs(bdz) +
                           (std::fabs(ab1) + std::fabs(ab2)) * std::fabs(cdz);
  if (std::fabs(det) > kOrient3DBound * permanent && std::fabs(det) > kOrientTiny)
    return det > 0 ? 1 : -1;
  // A plane x, y or z = const (most coplanar neighbours: walls, floors, CAD faces) here,
  // without the call: a column of exact zeros (x - y == 0 only for x == y).
  if (((adx == 0) & (bdx == 0) & (cdx == 0)) | ((ady == 0) & (bdy == 0) & (cdy == 0)) |
      ((adz == 0) & (bdz == 0) & (cdz == 0)))
    return 0;
  return Orient3DUncertain(a, b, c, d);
}

// The double-precision normal (b - a) x (c - a), not normalised.
inline std::array<double, 3> TriangleNormal(const std::array<double, 3>& a,
                                            const std::array<double, 3>& b,
                                            const std::array<double, 3>& c) {
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]},
               w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  return {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
}

}  // namespace meshpress::geometry
