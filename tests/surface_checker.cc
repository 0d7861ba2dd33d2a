// SPDX-License-Identifier: GPL-3.0-or-later
// The independent exactness checker: its own triangle decoding, a uniform grid for
// point-to-triangle queries, barycentric attribute interpolation.
#include "tests/surface_checker.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <map>
#include <unordered_map>
#include <vector>

#include "src/model/vertex_format.h"

namespace meshpress::testing {
namespace {

using V3 = std::array<double, 3>;
V3 Sub(const V3& a, const V3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
V3 Cross(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double Dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

struct Tri {
  V3 p[3];
  std::vector<double> attr[3];  // every non-position component, declaration order
  V3 normal;
  double area = 0;
};

std::vector<std::vector<Tri>> Decode(const model::Asset& a) {
  std::vector<std::vector<Tri>> out(a.submeshes.size());
  for (std::size_t s = 0; s < a.submeshes.size(); ++s) {
    const model::SubMesh& sm = a.submeshes[s];
    const model::VertexData* vd = a.GeometryOf(sm);
    if (!vd) continue;
    const model::VertexElement* pos = vd->FindElement(model::kPosition);
    if (!pos) continue;
    std::vector<std::uint32_t> idx = sm.index.indices;
    if (idx.empty())
      for (std::uint32_t v = 0; v < vd->vertex_count; ++v) idx.push_back(v);
    std::vector<std::array<std::uint32_t, 3>> faces;
    std::uint16_t op = sm.operation_or_default();
    if (op == model::kTriangleList)
      for (std::size_t i = 0; i + 2 < idx.size(); i += 3)
        faces.push_back({idx[i], idx[i + 1], idx[i + 2]});
    else if (op == model::kTriangleStrip)
      for (std::size_t i = 0; i + 2 < idx.size(); ++i)
        faces.push_back(i % 2 ? std::array<std::uint32_t, 3>{idx[i + 1], idx[i], idx[i + 2]}
                              : std::array<std::uint32_t, 3>{idx[i], idx[i + 1], idx[i + 2]});
    else if (op == model::kTriangleFan)
      for (std::size_t i = 1; i + 1 < idx.size(); ++i)
        faces.push_back({idx[0], idx[i], idx[i + 1]});
    for (const auto& f : faces) {
      Tri t;
      bool ok = true;
      for (int k = 0; k < 3; ++k) {
        if (f[k] >= vd->vertex_count) ok = false;
        if (!ok) break;
        auto p = model::DecodeElement(pos->type, vd->ElementBytes(*pos, f[k]));
        t.p[k] = {p[0], p[1], p[2]};
        for (const model::VertexElement& e : vd->elements) {
          if (&e == pos) continue;
          auto v = model::DecodeElement(e.type, vd->ElementBytes(e, f[k]));
          for (int c = 0; c < model::TypeInfo(e.type).components; ++c) t.attr[k].push_back(v[c]);
        }
      }
      if (!ok) continue;
      t.normal = Cross(Sub(t.p[1], t.p[0]), Sub(t.p[2], t.p[0]));
      t.area = std::sqrt(Dot(t.normal, t.normal)) / 2;
      out[s].push_back(std::move(t));
    }
  }
  return out;
}

// Closest point on triangle (Ericson, Real-Time Collision Detection 5.1.5), with barycentrics.
V3 ClosestPoint(const V3& p, const Tri& t, double bary[3]) {
  const V3 &a = t.p[0], &b = t.p[1], &c = t.p[2];
  V3 ab = Sub(b, a), ac = Sub(c, a), ap = Sub(p, a);
  double d1 = Dot(ab, ap), d2 = Dot(ac, ap);
  auto set = [&](double u, double v, double w) {
    bary[0] = u;
    bary[1] = v;
    bary[2] = w;
    return V3{u * a[0] + v * b[0] + w * c[0], u * a[1] + v * b[1] + w * c[1],
              u * a[2] + v * b[2] + w * c[2]};
  };
  if (d1 <= 0 && d2 <= 0) return set(1, 0, 0);
  V3 bp = Sub(p, b);
  double d3 = Dot(ab, bp), d4 = Dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return set(0, 1, 0);
  double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    double v = d1 / (d1 - d3);
    return set(1 - v, v, 0);
  }
  V3 cp = Sub(p, c);
  double d5 = Dot(ab, cp), d6 = Dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return set(0, 0, 1);
  double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    double w = d2 / (d2 - d6);
    return set(1 - w, 0, w);
  }
  double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return set(0, 1 - w, w);
  }
  double denom = 1 / (va + vb + vc);
  double v = vb * denom, w = vc * denom;
  return set(1 - v - w, v, w);
}

struct Grid {
  V3 lo{};
  double cell = 1;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells;
  std::uint64_t Key(long x, long y, long z) const {
    return (static_cast<std::uint64_t>(x & 0x1FFFFF) << 42) |
           (static_cast<std::uint64_t>(y & 0x1FFFFF) << 21) |
           static_cast<std::uint64_t>(z & 0x1FFFFF);
  }
  long Coord(double v, int k) const { return static_cast<long>(std::floor((v - lo[k]) / cell)); }
};

// Samples of `from` against `to`, one submesh at a time.
void Match(const std::vector<Tri>& from, const std::vector<Tri>& to, double tol,
           SurfaceComparison& r, const char* direction) {
  if (from.empty()) return;
  Grid g;
  g.lo = from[0].p[0];
  for (const auto* set : {&from, &to})
    for (const Tri& t : *set)
      for (const V3& p : t.p)
        for (int k = 0; k < 3; ++k) g.lo[k] = std::min(g.lo[k], p[k]);
  double total = 0;
  for (const Tri& t : to) total += t.area;
  g.cell = std::max(std::sqrt(total / static_cast<double>(std::max<std::size_t>(to.size(), 1))) * 2,
                    r.diagonal / 128);
  g.cell = std::max(g.cell, 1e-30);
  for (std::uint32_t i = 0; i < to.size(); ++i) {
    V3 lo = to[i].p[0], hi = lo;
    for (const V3& p : to[i].p)
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], p[k]);
        hi[k] = std::max(hi[k], p[k]);
      }
    long x0 = g.Coord(lo[0] - tol, 0), x1 = g.Coord(hi[0] + tol, 0);
    long y0 = g.Coord(lo[1] - tol, 1), y1 = g.Coord(hi[1] + tol, 1);
    long z0 = g.Coord(lo[2] - tol, 2), z1 = g.Coord(hi[2] + tol, 2);
    if ((x1 - x0 + 1) * (y1 - y0 + 1) * (z1 - z0 + 1) > 4000000) continue;  // pathological
    for (long x = x0; x <= x1; ++x)
      for (long y = y0; y <= y1; ++y)
        for (long z = z0; z <= z1; ++z) g.cells[g.Key(x, y, z)].push_back(i);
  }
  static const double kBary[][3] = {{1, 0, 0},
                                    {0, 1, 0},
                                    {0, 0, 1},
                                    {0.5, 0.5, 0},
                                    {0, 0.5, 0.5},
                                    {0.5, 0, 0.5},
                                    {1. / 3, 1. / 3, 1. / 3},
                                    {0.6, 0.3, 0.1},
                                    {0.1, 0.2, 0.7}};
  for (const Tri& t : from) {
    // Needles (area tiny against the longest edge squared) carry no surface worth sampling
    // and their barycentric coordinates are numerically meaningless.
    double longest = 0;
    for (int k = 0; k < 3; ++k) {
      V3 e = Sub(t.p[(k + 1) % 3], t.p[k]);
      longest = std::max(longest, Dot(e, e));
    }
    if (t.area <= 1e-7 * longest) continue;
    for (const auto& b : kBary) {
      V3 p;
      for (int k = 0; k < 3; ++k) p[k] = b[0] * t.p[0][k] + b[1] * t.p[1][k] + b[2] * t.p[2][k];
      std::vector<double> want(t.attr[0].size());
      for (std::size_t c = 0; c < want.size(); ++c)
        want[c] = b[0] * t.attr[0][c] + b[1] * t.attr[1][c] + b[2] * t.attr[2][c];
      auto it = g.cells.find(g.Key(g.Coord(p[0], 0), g.Coord(p[1], 1), g.Coord(p[2], 2)));
      double best = INFINITY, worst_attr = 0;
      bool matched = false, facing = false;
      if (it != g.cells.end())
        for (std::uint32_t i : it->second) {
          const Tri& u = to[i];
          double bb[3];
          V3 q = ClosestPoint(p, u, bb);
          V3 d = Sub(p, q);
          double dist = std::sqrt(Dot(d, d));
          best = std::min(best, dist);
          if (dist > tol || u.area <= 0 || Dot(u.normal, t.normal) <= 0) continue;
          facing = true;
          bool same = u.attr[0].size() == want.size();
          double diff = 0;
          for (std::size_t c = 0; same && c < want.size(); ++c) {
            double got = bb[0] * u.attr[0][c] + bb[1] * u.attr[1][c] + bb[2] * u.attr[2][c];
            diff = std::max(diff, std::fabs(got - want[c]) / std::max(1.0, std::fabs(want[c])));
          }
          same = same && diff <= 1e-6;
          worst_attr = matched ? worst_attr : std::max(worst_attr, diff);
          matched = matched || same;
        }
      r.max_distance = std::max(r.max_distance, best);
      if (!matched) {
        ++r.unmatched_samples;
        if (r.first_problem.empty())
          r.first_problem = std::string(direction) + ": sample (" + std::to_string(b[0]) + "," +
                            std::to_string(b[1]) + "," + std::to_string(b[2]) + ") of (" +
                            std::to_string(t.p[0][0]) + " " + std::to_string(t.p[0][1]) + " " +
                            std::to_string(t.p[0][2]) + ")(" + std::to_string(t.p[1][0]) + " " +
                            std::to_string(t.p[1][1]) + " " + std::to_string(t.p[1][2]) + ")(" +
                            std::to_string(t.p[2][0]) + " " + std::to_string(t.p[2][1]) + " " +
                            std::to_string(t.p[2][2]) + "): no matching point for (" +
                            std::to_string(p[0]) + ", " + std::to_string(p[1]) + ", " +
                            std::to_string(p[2]) + "), nearest " + std::to_string(best) +
                            (facing ? ", attributes differ by " + std::to_string(worst_attr)
                                    : ", no triangle facing the same way");
      }
    }
  }
}

std::uint64_t OpenEdges(const std::vector<std::vector<Tri>>& s, double& length) {
  std::map<std::array<std::uint64_t, 6>, int> count;
  auto key = [](const V3& a) {
    return std::array<std::uint64_t, 3>{std::bit_cast<std::uint64_t>(a[0] + 0.0),
                                        std::bit_cast<std::uint64_t>(a[1] + 0.0),
                                        std::bit_cast<std::uint64_t>(a[2] + 0.0)};
  };
  for (const auto& sub : s)
    for (const Tri& t : sub)
      for (int k = 0; k < 3; ++k) {
        auto a = key(t.p[k]), b = key(t.p[(k + 1) % 3]);
        if (b < a) std::swap(a, b);
        if (a == b) continue;
        ++count[{a[0], a[1], a[2], b[0], b[1], b[2]}];
      }
  std::uint64_t open = 0;
  length = 0;
  for (const auto& [e, n] : count) {
    if (n != 1) continue;
    ++open;
    V3 a{std::bit_cast<double>(e[0]), std::bit_cast<double>(e[1]), std::bit_cast<double>(e[2])};
    V3 b{std::bit_cast<double>(e[3]), std::bit_cast<double>(e[4]), std::bit_cast<double>(e[5])};
    V3 d = Sub(a, b);
    length += std::sqrt(Dot(d, d));
  }
  return open;
}

}  // namespace

bool SurfaceComparison::Exact() const {
  return max_distance <= 1e-6 * diagonal && max_area_error <= 1e-6 && unmatched_samples == 0 &&
         open_edges_after <= open_edges_before &&
         open_length_after <= open_length_before * (1 + 1e-9) + 1e-9 * diagonal;
}

SurfaceComparison CompareSurfaces(const model::Asset& before, const model::Asset& after) {
  SurfaceComparison r;
  auto a = Decode(before), b = Decode(after);
  V3 lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
  for (const auto& sub : a)
    for (const Tri& t : sub)
      for (const V3& p : t.p)
        for (int k = 0; k < 3; ++k) {
          lo[k] = std::min(lo[k], p[k]);
          hi[k] = std::max(hi[k], p[k]);
        }
  V3 d = Sub(hi, lo);
  r.diagonal = std::isfinite(d[0]) ? std::sqrt(Dot(d, d)) : 0;
  const double tol = 1e-6 * r.diagonal;
  if (a.size() != b.size()) {
    r.first_problem = "submesh count differs";
    r.unmatched_samples = 1;
    return r;
  }
  for (std::size_t s = 0; s < a.size(); ++s) {
    double area_a = 0, area_b = 0;
    for (const Tri& t : a[s]) area_a += t.area;
    for (const Tri& t : b[s]) area_b += t.area;
    double err = std::fabs(area_a - area_b) / std::max(area_a, 1e-300);
    if (area_a == 0 && area_b == 0) err = 0;
    r.max_area_error = std::max(r.max_area_error, err);
    Match(a[s], b[s], tol, r, "before->after");
    Match(b[s], a[s], tol, r, "after->before");
  }
  r.open_edges_before = OpenEdges(a, r.open_length_before);
  r.open_edges_after = OpenEdges(b, r.open_length_after);
  return r;
}

}  // namespace meshpress::testing
