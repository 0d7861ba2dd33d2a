// SPDX-License-Identifier: GPL-3.0-or-later
// The position error bound of the Draco-based writers, without Draco: the registry and
// publish use it, and neither loads libdraco for it (formats/web_plugin.h).
#pragma once

#include "src/model/asset.h"

namespace meshpress::formats::draco_io {

// The quantization grid spacing for `max_error`: a position moves by at most half a cell per
// axis, so spacing = 2 * max_error / sqrt(3) (slightly less, for float rounding).
double GridSpacing(double max_error);
// The default max_error for `asset`: 1e-4 of its bounding-box diagonal (of every vertex
// position that a triangle uses). 0 for an asset without triangles.
double DefaultMaxError(const model::Asset& asset);

}  // namespace meshpress::formats::draco_io
