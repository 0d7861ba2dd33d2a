// SPDX-License-Identifier: GPL-3.0-or-later
// Structural and geometric comparison of two Assets, for regression checks of pipelines:
// symmetric Hausdorff distance by point-to-triangle queries on a BVH over area-weighted
// samples plus every vertex, areas, boxes, volumes of closed meshes, and the deviation of
// UVs, normals and colours at matched points of the same submesh.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "src/diff/structural_change.h"
#include "src/diff/surface.h"
#include "src/model/asset.h"

namespace meshpress::diff {

struct DiffOptions {
  // Largest distance still "equivalent": absolute in model units, or relative to the bounding
  // box diagonal of A when `relative`.
  double tolerance = 1e-6;
  bool relative = true;
  double attribute_tolerance = 1e-6;  // UV units, normal components, colour channels (0..1)
  // Area-weighted samples per surface, on top of every vertex (at least this many, and at
  // least one per triangle on average).
  std::uint64_t samples = 200000;
  std::uint32_t seed = 1;
  int threads = 0;  // 0: one per core
};

// Where the largest distance was found.
struct WorstPoint {
  bool found = false;
  char side = 'A';  // the surface the point lies on ('A': distance from A to B)
  std::uint32_t submesh = 0;
  std::uint32_t triangle = 0;
  Vec3 position{};
  double distance = 0;
};

struct SubmeshDiff {
  std::string material_a, material_b;  // empty when that side has no such submesh
  double area_a = 0, area_b = 0;
  std::uint64_t triangles_a = 0, triangles_b = 0;
  double hausdorff = 0;                   // symmetric, between the two submeshes' surfaces
  double uv = 0, normal = 0, colour = 0;  // largest attribute deviation at matched points
};

struct DiffReport {
  std::vector<StructuralChange> structure;
  double hausdorff = 0;  // symmetric
  double hausdorff_ab = 0, hausdorff_ba = 0;
  double mean_ab = 0, mean_ba = 0;
  double diagonal = 0;   // of A's box
  double tolerance = 0;  // absolute, as applied
  double area_a = 0, area_b = 0;
  Vec3 min_a{}, max_a{}, min_b{}, max_b{};
  std::optional<double> volume_a, volume_b;
  double uv = 0, normal = 0, colour = 0;  // largest deviations over all matched submeshes
  std::uint64_t queries = 0;              // point-to-surface queries made
  WorstPoint worst;
  std::vector<SubmeshDiff> submeshes;
  bool geometry_equivalent = false;
  bool equivalent = false;  // no significant structural change and geometry equivalent
};

DiffReport Diff(const model::Asset& a, const model::Asset& b, const DiffOptions& options);

// Distance from each vertex of A's triangles (per triangle corner) to B's surface, for the
// heat map of `render`.
std::vector<std::array<double, 3>> CornerDistances(const Surface& a, const Surface& b);

}  // namespace meshpress::diff
