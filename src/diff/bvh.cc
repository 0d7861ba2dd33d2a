// SPDX-License-Identifier: GPL-3.0-or-later
// Median-split BVH with nearest-first traversal; point-triangle distance by Voronoi regions
// (the classic method of Ericson, Real-Time Collision Detection, 5.1.5, written anew here).
#include "src/diff/bvh.h"

#include <algorithm>
#include <cmath>

namespace meshpress::diff {
namespace {

constexpr std::uint32_t kLeafSize = 4;

Vec3 Sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double Dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

}  // namespace

ClosestHit ClosestOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  ClosestHit h;
  auto finish = [&](double w0, double w1, double w2) {
    h.b0 = w0;
    h.b1 = w1;
    h.b2 = w2;
    for (int k = 0; k < 3; ++k) h.point[k] = w0 * a[k] + w1 * b[k] + w2 * c[k];
    Vec3 d = Sub(p, h.point);
    h.dist2 = Dot(d, d);
    return h;
  };
  const Vec3 ab = Sub(b, a), ac = Sub(c, a), ap = Sub(p, a);
  const double d1 = Dot(ab, ap), d2 = Dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return finish(1, 0, 0);
  const Vec3 bp = Sub(p, b);
  const double d3 = Dot(ab, bp), d4 = Dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return finish(0, 1, 0);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    double v = d1 / (d1 - d3);
    return finish(1 - v, v, 0);
  }
  const Vec3 cp = Sub(p, c);
  const double d5 = Dot(ab, cp), d6 = Dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return finish(0, 0, 1);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    double w = d2 / (d2 - d6);
    return finish(1 - w, 0, w);
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return finish(0, 1 - w, w);
  }
  const double denom = va + vb + vc;
  if (!(std::abs(denom) > 0)) return finish(1, 0, 0);  // degenerate triangle: a vertex
  const double v = vb / denom, w = vc / denom;
  finish(1 - v - w, v, w);
  // Inside the face the distance is the distance to the plane, which stays accurate for
  // slivers where the barycentric coordinates lose digits.
  const Vec3 n = {ab[1] * ac[2] - ab[2] * ac[1], ab[2] * ac[0] - ab[0] * ac[2],
                  ab[0] * ac[1] - ab[1] * ac[0]};
  const double nn = Dot(n, n);
  if (nn > 0) {
    const double t = Dot(ap, n);
    h.dist2 = t * t / nn;
    for (int k = 0; k < 3; ++k) h.point[k] = p[k] - n[k] * (t / nn);
  }
  return h;
}

Bvh::Bvh(const std::vector<SurfaceTriangle>& triangles, std::vector<std::uint32_t> subset)
    : tris_(triangles), order_(std::move(subset)) {
  if (order_.empty()) {
    order_.resize(triangles.size());
    for (std::uint32_t i = 0; i < order_.size(); ++i) order_[i] = i;
  }
  if (order_.empty()) return;
  // Centroids beside the ids, so partitioning touches contiguous memory only.
  std::vector<Item> items(order_.size());
  for (std::size_t i = 0; i < order_.size(); ++i) {
    const SurfaceTriangle& t = triangles[order_[i]];
    items[i].tri = order_[i];
    for (int k = 0; k < 3; ++k)
      items[i].c[k] = static_cast<float>((t.p[0][k] + t.p[1][k] + t.p[2][k]) / 3);
  }
  nodes_.reserve(2 * order_.size() / kLeafSize + 2);
  Build(items, 0, static_cast<std::uint32_t>(items.size()));
  for (std::size_t i = 0; i < items.size(); ++i) order_[i] = items[i].tri;
}

// Boxes are made bottom-up (leaves from their triangles, inner nodes from their children), so
// every triangle is read once.
std::uint32_t Bvh::Build(std::vector<Item>& items, std::uint32_t begin, std::uint32_t end) {
  std::uint32_t id = static_cast<std::uint32_t>(nodes_.size());
  nodes_.push_back({});
  Node n{{INFINITY, INFINITY, INFINITY}, {-INFINITY, -INFINITY, -INFINITY}, begin, end - begin};
  if (end - begin <= kLeafSize) {
    for (std::uint32_t i = begin; i < end; ++i)
      for (const Vec3& p : tris_[items[i].tri].p)
        for (int k = 0; k < 3; ++k) {
          n.lo[k] = std::min(n.lo[k], p[k]);
          n.hi[k] = std::max(n.hi[k], p[k]);
        }
    nodes_[id] = n;
    return id;
  }
  float clo[3] = {INFINITY, INFINITY, INFINITY}, chi[3] = {-INFINITY, -INFINITY, -INFINITY};
  for (std::uint32_t i = begin; i < end; ++i)
    for (int k = 0; k < 3; ++k) {
      clo[k] = std::min(clo[k], items[i].c[k]);
      chi[k] = std::max(chi[k], items[i].c[k]);
    }
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (chi[k] - clo[k] > chi[axis] - clo[axis]) axis = k;
  std::uint32_t mid = begin + (end - begin) / 2;
  std::nth_element(items.begin() + begin, items.begin() + mid, items.begin() + end,
                   [axis](const Item& x, const Item& y) { return x.c[axis] < y.c[axis]; });
  std::uint32_t left = Build(items, begin, mid);
  std::uint32_t right = Build(items, mid, end);
  for (int k = 0; k < 3; ++k) {
    n.lo[k] = std::min(nodes_[left].lo[k], nodes_[right].lo[k]);
    n.hi[k] = std::max(nodes_[left].hi[k], nodes_[right].hi[k]);
  }
  n.first = right;
  n.count = 0;
  nodes_[id] = n;
  return id;
}

double Bvh::BoxDist2(const Node& n, const Vec3& p) {
  double d2 = 0;
  for (int k = 0; k < 3; ++k) {
    double d = p[k] < n.lo[k] ? n.lo[k] - p[k] : (p[k] > n.hi[k] ? p[k] - n.hi[k] : 0.0);
    d2 += d * d;
  }
  return d2;
}

ClosestHit Bvh::Test(std::uint32_t tri, const Vec3& p) const {
  const SurfaceTriangle& t = tris_[tri];
  ClosestHit h = ClosestOnTriangle(p, t.p[0], t.p[1], t.p[2]);
  h.triangle = tri;
  return h;
}

ClosestHit Bvh::Closest(const Vec3& p) const {
  ClosestHit best;
  if (nodes_.empty()) return best;
  std::uint32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& n = nodes_[stack[--top]];
    if (BoxDist2(n, p) >= best.dist2) continue;
    if (n.count > 0) {
      for (std::uint32_t i = n.first; i < n.first + n.count; ++i) {
        ClosestHit h = Test(order_[i], p);
        if (h.dist2 < best.dist2) best = h;
      }
      continue;
    }
    std::uint32_t left = static_cast<std::uint32_t>(&n - nodes_.data()) + 1, right = n.first;
    double dl = BoxDist2(nodes_[left], p), dr = BoxDist2(nodes_[right], p);
    // Push the farther child first so the nearer one is searched first.
    if (dl < dr) std::swap(left, right);
    if (top + 2 <= 128) {
      stack[top++] = left;
      stack[top++] = right;
    }
  }
  return best;
}

void Bvh::ForEachWithin(const Vec3& p, double radius,
                        const std::function<void(const ClosestHit&)>& f) const {
  if (nodes_.empty()) return;
  const double r2 = radius * radius;
  std::uint32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& n = nodes_[stack[--top]];
    if (BoxDist2(n, p) > r2) continue;
    if (n.count > 0) {
      for (std::uint32_t i = n.first; i < n.first + n.count; ++i) {
        ClosestHit h = Test(order_[i], p);
        if (h.dist2 <= r2) f(h);
      }
      continue;
    }
    if (top + 2 <= 128) {
      stack[top++] = static_cast<std::uint32_t>(&n - nodes_.data()) + 1;
      stack[top++] = n.first;
    }
  }
}

}  // namespace meshpress::diff
