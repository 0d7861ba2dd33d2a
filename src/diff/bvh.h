// SPDX-License-Identifier: GPL-3.0-or-later
// Bounding volume hierarchy over triangles for closest-point queries (the diff's distances).
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <vector>

#include "src/diff/surface.h"

namespace meshpress::diff {

struct ClosestHit {
  double dist2 = INFINITY;
  std::uint32_t triangle = 0;     // index into the triangle list the BVH was built on
  double b0 = 0, b1 = 0, b2 = 0;  // barycentric coordinates of the closest point
  Vec3 point{};
};

// Closest point of triangle (a, b, c) to p, with its barycentric coordinates (Voronoi regions
// of the vertices, edges and face; exact for points in the face region up to rounding).
ClosestHit ClosestOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

class Bvh {
 public:
  // Over `triangles[i]` for every i in `subset` (all when empty). Keeps a reference.
  Bvh(const std::vector<SurfaceTriangle>& triangles, std::vector<std::uint32_t> subset = {});
  bool empty() const { return order_.empty(); }
  // The closest point of all triangles; dist2 is infinite when the BVH is empty.
  ClosestHit Closest(const Vec3& p) const;
  // Calls `f` for every triangle whose closest point is within `radius` of p.
  void ForEachWithin(const Vec3& p, double radius,
                     const std::function<void(const ClosestHit&)>& f) const;

 private:
  struct Node {
    Vec3 lo, hi;
    std::uint32_t first, count;  // leaf: range in order_; inner: count == 0, first = right child
  };
  struct Item {
    std::uint32_t tri;
    float c[3];  // centroid
  };
  std::uint32_t Build(std::vector<Item>& items, std::uint32_t begin, std::uint32_t end);
  static double BoxDist2(const Node& n, const Vec3& p);
  ClosestHit Test(std::uint32_t tri, const Vec3& p) const;

  const std::vector<SurfaceTriangle>& tris_;
  std::vector<std::uint32_t> order_;
  std::vector<Node> nodes_;
};

}  // namespace meshpress::diff
