// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/draco/error_bound.h"

#include <array>
#include <cmath>

#include "src/model/bounds.h"

namespace meshpress::formats::draco_io {

double GridSpacing(double max_error) { return 2.0 * max_error / std::sqrt(3.0) * (1 - 1e-5); }

double DefaultMaxError(const model::Asset& asset) {
  const model::PositionBox box =
      model::BoxOf(asset, model::BoundsArithmetic::kDouble, model::BoundsPoints::kTriangleCorners);
  const std::array<double, 3>& lo = box.lo();
  const std::array<double, 3>& hi = box.hi();
  if (!(lo[0] <= hi[0])) return 0;  // no corner (with a number)
  const double d = std::hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
  return 1e-4 * d;
}

}  // namespace meshpress::formats::draco_io
