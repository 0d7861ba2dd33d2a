// SPDX-License-Identifier: GPL-3.0-or-later
// CGAL behind a small interface: exact orientation predicates and the constrained Delaunay
// triangulation of one planar region (architecture.md, merge step 6). Points are the input's
// own coordinates with the dominant normal axis dropped, so only predicates are evaluated and
// Exact_predicates_inexact_constructions_kernel is exact for us: the triangulation never
// constructs a point (intersecting constraints are refused, not split).
#include "src/geometry/triangulate.h"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wpedantic"
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#pragma GCC diagnostic pop

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <exception>
#include <vector>

#include "src/base/scratch.h"

namespace meshpress::geometry {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
struct FaceInfo {
  int nesting = -1;
};
using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, K>;
using Fbb = CGAL::Triangulation_face_base_with_info_2<FaceInfo, K>;
using Fb = CGAL::Constrained_triangulation_face_base_2<K, Fbb>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Itag = CGAL::No_constraint_intersection_tag;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, Itag>;

// TriangulatePolygon's lists (a ThreadScratch: one set per thread, reused from call to call).
struct CdtScratch {
  std::vector<Cdt::Vertex_handle> handles;
  std::vector<Cdt::Edge> border;
  std::vector<Cdt::Face_handle> stack;
  std::size_t Bytes() const { return CapacityBytes(handles, border, stack); }
};

// Flood fill from `start` over non-constrained edges, giving `level`; constrained edges lead
// to the next level (CGAL's polygon_triangulation example, with vectors for its lists: the
// border is still taken first in, first out, so levels grow outward).
void MarkDomains(Cdt::Face_handle start, int level, std::vector<Cdt::Edge>& border,
                 std::vector<Cdt::Face_handle>& stack, const Cdt& cdt) {
  if (start->info().nesting != -1) return;
  stack.assign(1, start);
  while (!stack.empty()) {
    Cdt::Face_handle fh = stack.back();
    stack.pop_back();
    if (fh->info().nesting != -1) continue;
    fh->info().nesting = level;
    for (int i = 0; i < 3; ++i) {
      Cdt::Edge e(fh, i);
      Cdt::Face_handle n = fh->neighbor(i);
      if (n->info().nesting != -1) continue;
      if (cdt.is_constrained(e))
        border.push_back(e);
      else
        stack.push_back(n);
    }
  }
}

__extension__ typedef __int128 Int128;

// Integers out[i] = x[i] * 2^e for one e with |out[i]| < 2^limit (limit < 63), when there
// are such (the significant bits of all of `x` fit in one window of `limit` bits); false
// otherwise (or for inf / NaN). Meshes' coordinates are floats of similar magnitudes: a few
// dozen bits in all.
template <int limit, int n>
bool CommonIntegers(const double (&x)[n], std::int64_t (&out)[n]) {
  static_assert(limit < 63);
  int top = 0;  // the largest biased exponent: every |x[i]| < 2^(top - 1022)
  if constexpr (limit <= 50) {
    // Of the largest magnitude, in four independent chains (a NaN may be passed over here: it
    // fails the test below).
    double largest[4] = {0, 0, 0, 0};
#pragma GCC unroll 12
    for (int i = 0; i < n; ++i) largest[i % 4] = std::max(largest[i % 4], std::fabs(x[i]));
    const double m = std::max(std::max(largest[0], largest[1]), std::max(largest[2], largest[3]));
    top = static_cast<int>(std::bit_cast<std::uint64_t>(m) >> 52);
  } else {
#pragma GCC unroll 12
    for (double v : x)
      top = std::max(top, static_cast<int>(std::bit_cast<std::uint64_t>(v) >> 52 & 0x7FF));
  }
  if (top == 0x7FF) return false;
  // 2^(limit - (top - 1022)) puts the largest below 2^limit; it must be a normal double.
  const int e = limit - (top - 1022) + 1023;
  if (e <= 0 || e >= 0x7FF) return false;
  const double scale = std::bit_cast<double>(static_cast<std::uint64_t>(e) << 52);
  bool ok = true;  // without branches: they would be mispredicted
  if constexpr (limit <= 50) {
    // |y| < 2^51: y + 1.5 * 2^52 rounds y to an integer, which its low bits hold, and y is
    // that integer exactly when the difference is +0 (a NaN leaves bits set). Bit operations,
    // not compares: the compares' flags would chain.
    constexpr double kRound = 0x1.8p52;
    std::uint64_t inexact = 0;
#pragma GCC unroll 12
    for (int i = 0; i < n; ++i) {
      const double y = x[i] * scale;  // exact unless it underflows
      const double t = y + kRound;
      out[i] = std::bit_cast<std::int64_t>(t) - std::bit_cast<std::int64_t>(kRound);
      inexact |= std::bit_cast<std::uint64_t>((t - kRound) - y);
    }
    ok = inexact == 0;
    // Below 1 (the largest is 2^limit or more) a nonzero x can underflow to 0.
    if (scale < 1)
      for (int i = 0; i < n; ++i) ok &= (out[i] != 0) | (x[i] == 0);
  } else {
    double y[n];
#pragma GCC unroll 12
    for (int i = 0; i < n; ++i) {
      y[i] = x[i] * scale;  // exact unless it underflows, and then it is not a nonzero integer
      out[i] = static_cast<std::int64_t>(y[i]);
    }
#pragma GCC unroll 12
    for (int i = 0; i < n; ++i)
      ok &= (static_cast<double>(out[i]) == y[i]) & ((out[i] != 0) | (x[i] == 0));
  }
  return ok;
}

int Sign(Int128 v) { return (v > 0) - (v < 0); }

}  // namespace

int Orient2DUncertain(const Point2& a, const Point2& b, const Point2& c) {
  // (Orient2D has taken the points on one axis-aligned line.)
  // In integers (differences below 2^61, products below 2^122: exact in 128 bits).
  const double x[6] = {a.x, a.y, b.x, b.y, c.x, c.y};
  if (std::int64_t n[6]; CommonIntegers<60>(x, n))
    return Sign(Int128{n[0] - n[4]} * (n[3] - n[5]) - Int128{n[1] - n[5]} * (n[2] - n[4]));
  return Orient2DExact(a, b, c);
}

int Orient3DUncertain(const std::array<double, 3>& a, const std::array<double, 3>& b,
                      const std::array<double, 3>& c, const std::array<double, 3>& d) {
  // (Orient3D has taken the points in one axis-aligned plane.)
  // In integers: differences below 2^41, minors below 2^83, the determinant below 2^126.
  const double x[12] = {a[0], a[1], a[2], b[0], b[1], b[2], c[0], c[1], c[2], d[0], d[1], d[2]};
  if (std::int64_t n[12]; CommonIntegers<40>(x, n)) {
    const std::int64_t u[3] = {n[3] - n[0], n[4] - n[1], n[5] - n[2]},
                       v[3] = {n[6] - n[0], n[7] - n[1], n[8] - n[2]},
                       w[3] = {n[9] - n[0], n[10] - n[1], n[11] - n[2]};
    const Int128 m0 = Int128{v[1]} * w[2] - Int128{v[2]} * w[1],
                 m1 = Int128{v[2]} * w[0] - Int128{v[0]} * w[2],
                 m2 = Int128{v[0]} * w[1] - Int128{v[1]} * w[0];
    return Sign(u[0] * m0 + u[1] * m1 + u[2] * m2);
  }
  return Orient3DExact(a, b, c, d);
}

int Orient2DExact(const Point2& a, const Point2& b, const Point2& c) {
  return static_cast<int>(
      CGAL::orientation(K::Point_2(a.x, a.y), K::Point_2(b.x, b.y), K::Point_2(c.x, c.y)));
}

int Orient3DExact(const std::array<double, 3>& a, const std::array<double, 3>& b,
                  const std::array<double, 3>& c, const std::array<double, 3>& d) {
  return static_cast<int>(
      CGAL::orientation(K::Point_3(a[0], a[1], a[2]), K::Point_3(b[0], b[1], b[2]),
                        K::Point_3(c[0], c[1], c[2]), K::Point_3(d[0], d[1], d[2])));
}

void TriangulatePolygon(const std::vector<Point2>& points,
                        const std::vector<std::pair<std::uint32_t, std::uint32_t>>& segments,
                        TriangulationResult& result) {
  result.ok = false;
  result.error.clear();
  result.triangles.clear();
  // A triangle (three points, one segment between each pair): the only triangulation, without
  // building one; counter-clockwise from the corner CGAL's triangle starts at, so the result
  // is CGAL's.
  if (points.size() == 3 && segments.size() == 3) {
    unsigned pairs = 0;  // bit a + b - 1 for the pair {a, b}
    for (const auto& [a, b] : segments)
      if (a < 3 && b < 3 && a != b) pairs |= 1u << (a + b - 1);
    if (const int o = Orient2D(points[0], points[1], points[2]); pairs == 7 && o != 0) {
      result.ok = true;
      result.triangles.push_back(o > 0 ? std::array<std::uint32_t, 3>{0, 1, 2}
                                       : std::array<std::uint32_t, 3>{1, 0, 2});
      return;
    }
  }
  try {
    Cdt cdt;
    ThreadScratch<CdtScratch> scratch;
    std::vector<Cdt::Vertex_handle>& handles = scratch->handles;
    std::vector<Cdt::Edge>& border = scratch->border;
    std::vector<Cdt::Face_handle>& stack = scratch->stack;
    handles.clear();
    border.clear();
    for (std::uint32_t i = 0; i < points.size(); ++i) {
      Cdt::Vertex_handle v = cdt.insert(K::Point_2(points[i].x, points[i].y));
      v->info() = i;
      handles.push_back(v);
    }
    if (cdt.number_of_vertices() != points.size()) {
      result.error = "two boundary vertices project to the same point";
      return;
    }
    for (const auto& [a, b] : segments) {
      // Already an edge (most boundary edges are): marked on both sides as CGAL's
      // insert_constraint would, without its per-call stack (two allocations).
      Cdt::Face_handle f;
      int i = 0;
      if (cdt.dimension() == 2 && cdt.is_edge(handles[a], handles[b], f, i) &&
          !f->is_constrained(i)) {
        f->set_constraint(i, true);
        f->neighbor(i)->set_constraint(cdt.mirror_index(f, i), true);
        continue;
      }
      cdt.insert_constraint(handles[a], handles[b]);
    }
    if (cdt.number_of_vertices() != points.size()) {
      result.error = "boundary edges cross";
      return;
    }
    // A constraint through another vertex is split there: then the boundary is not simple.
    std::size_t constrained = 0;
    for (auto e = cdt.finite_edges_begin(); e != cdt.finite_edges_end(); ++e)
      if (cdt.is_constrained(*e)) ++constrained;
    if (constrained != segments.size()) {
      result.error = "a boundary edge passes through another boundary vertex";
      return;
    }
    for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info().nesting = -1;
    MarkDomains(cdt.infinite_face(), 0, border, stack, cdt);
    for (std::size_t next = 0; next < border.size(); ++next) {
      const Cdt::Edge e = border[next];
      Cdt::Face_handle n = e.first->neighbor(e.second);
      if (n->info().nesting == -1) MarkDomains(n, e.first->info().nesting + 1, border, stack, cdt);
    }
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
      if (f->info().nesting % 2 != 1) continue;
      result.triangles.push_back(
          {f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
    }
    result.ok = true;
  } catch (const std::exception& e) {
    result.triangles.clear();
    result.error = std::string("triangulation failed: ") + e.what();
  } catch (...) {
    result.triangles.clear();
    result.error = "triangulation failed";
  }
}

}  // namespace meshpress::geometry
