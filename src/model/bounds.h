// SPDX-License-Identifier: GPL-3.0-or-later
// Bounding boxes and radii of an Asset's positions, by one of two named rounding rules.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>

#include "src/model/asset.h"

namespace meshpress::model {

// How positions are rounded and compared. (Both give the same box for float positions; the
// radius can differ in its last bit.)
enum class BoundsArithmetic : std::uint8_t {
  // Ogre's (OgreXMLConverter's): each position rounded to float first, the box and the squared
  // distance from the origin in float arithmetic.
  kOgreFloat,
  // Positions as decoded, the box and the squared distance in double; each value rounded to
  // float once, in ToBounds.
  kDouble,
};

// Which points a box covers.
enum class BoundsPoints : std::uint8_t {
  kAllVertices,      // every vertex of every geometry, used or not (what Ogre's bounds cover)
  kTriangleCorners,  // the corners of the faces (Faces) of the submeshes, in their geometry
};

// A box and the largest squared distance from the origin, grown one point at a time.
// Coordinates that are NaN are passed over (a comparison with NaN is false). (Inline, so that
// a caller's loop keeps the box in registers: out of line it cost the optimizer 1%.)
class PositionBox {
 public:
  explicit PositionBox(BoundsArithmetic arithmetic) : arithmetic_(arithmetic) {}
  void Add(double x, double y, double z) {
    ++count_;
    if (arithmetic_ == BoundsArithmetic::kOgreFloat) {
      // (Floats held in doubles compare as they do as floats; the sum is a float's.)
      const float f[3] = {static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)};
      for (int k = 0; k < 3; ++k) {
        lo_[k] = std::min(lo_[k], static_cast<double>(f[k]));
        hi_[k] = std::max(hi_[k], static_cast<double>(f[k]));
      }
      radius2_ = std::max(radius2_, static_cast<double>(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]));
      return;
    }
    const double p[3] = {x, y, z};
    for (int k = 0; k < 3; ++k) {
      lo_[k] = std::min(lo_[k], p[k]);
      hi_[k] = std::max(hi_[k], p[k]);
    }
    radius2_ = std::max(radius2_, x * x + y * y + z * z);
  }
  std::uint64_t count() const { return count_; }  // points added
  // Per axis: +inf and -inf while no point with a number on that axis has been added.
  const std::array<double, 3>& lo() const { return lo_; }
  const std::array<double, 3>& hi() const { return hi_; }
  double radius2() const { return radius2_; }
  // As stored in a mesh: min, max and the radius sqrt(radius2) in float; an axis without a
  // number (no point, or NaN at every point) is 0.
  Bounds ToBounds() const {
    Bounds b;
    for (int k = 0; k < 3; ++k) {
      const bool number = lo_[k] <= hi_[k];
      b.min[k] = static_cast<float>(number ? lo_[k] : 0);
      b.max[k] = static_cast<float>(number ? hi_[k] : 0);
    }
    b.radius = arithmetic_ == BoundsArithmetic::kOgreFloat
                   ? std::sqrt(static_cast<float>(radius2_))
                   : static_cast<float>(std::sqrt(radius2_));
    return b;
  }

 private:
  BoundsArithmetic arithmetic_;
  std::array<double, 3> lo_{INFINITY, INFINITY, INFINITY}, hi_{-INFINITY, -INFINITY, -INFINITY};
  double radius2_ = 0;
  std::uint64_t count_ = 0;
};

// The box of `points` of `asset` (their position elements, decoded). Geometries without a
// position element, and vertices beyond their buffers, add nothing. Cost O(vertices), or
// O(indices) for kTriangleCorners.
PositionBox BoxOf(const Asset& asset, BoundsArithmetic arithmetic,
                  BoundsPoints points = BoundsPoints::kAllVertices);

// The bounds a mesh file stores (no padding, radius from the origin) of every vertex of every
// geometry; nullopt when no vertex has a position.
std::optional<Bounds> ComputeBounds(const Asset& asset, BoundsArithmetic arithmetic);

}  // namespace meshpress::model
