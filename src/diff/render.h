// SPDX-License-Identifier: GPL-3.0-or-later
// A small software rasterizer for the diff picture: before, after and a distance heat map,
// each from three viewpoints, with no GPU or display.
#pragma once

#include <cstdint>
#include <vector>

#include "src/diff/surface.h"

namespace meshpress::diff {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // row-major, 3 bytes per pixel
};

// Rows: views along -Z (front), +X (side), -Y (top); columns: A and B shaded with their
// triangle edges drawn, then B coloured by the
// distance of its vertices to A (blue 0 to red at the largest distance; all blue when the
// surfaces coincide). Panels are `panel` pixels square and share one framing, so the same
// point is at the same pixel in every column of a row. Background is white.
Image RenderComparison(const Surface& a, const Surface& b, int panel = 256);

}  // namespace meshpress::diff
