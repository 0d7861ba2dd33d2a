// SPDX-License-Identifier: GPL-3.0-or-later
// An exactness checker written independently of src/records and src/merge: compares two
// assets as surfaces (sampled symmetric Hausdorff distance per material, area per submesh,
// interpolated attributes and facing at sampled points, open edges).
#pragma once

#include <cstdint>
#include <string>

#include "src/model/asset.h"

namespace meshpress::testing {

struct SurfaceComparison {
  double diagonal = 0;                  // of the original's bounding box
  double max_distance = 0;              // sampled symmetric Hausdorff distance (same submesh only)
  double max_area_error = 0;            // relative, worst submesh
  std::uint64_t unmatched_samples = 0;  // no same-facing, same-attribute point within tol
  std::uint64_t open_edges_before = 0, open_edges_after = 0;
  // Total length of the open edges (edges of one triangle, by position). Merging collinear
  // runs lowers the count but not the length; a crack or a new T-junction adds length.
  double open_length_before = 0, open_length_after = 0;
  std::string first_problem;
  // Everything the acceptance criteria ask for, with distance tolerance 1e-6 * diagonal: no
  // new open edges means open length not larger and open edge count not larger.
  bool Exact() const;
};

// Samples each non-degenerate triangle (corners, edge midpoints, interior points) of each
// surface and looks for a triangle of the same submesh of the other surface within
// 1e-6 * diagonal that faces the same way and interpolates the same attributes (within
// 1e-6 * max(1, |value|)).
SurfaceComparison CompareSurfaces(const model::Asset& before, const model::Asset& after);

}  // namespace meshpress::testing
