// SPDX-License-Identifier: GPL-3.0-or-later
// The lossless record-merging optimizer (architecture.md, merge steps 1-8): coplanar regions
// with continuous, affine attributes are re-triangulated with the fewest triangles.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "src/base/diagnostics.h"
#include "src/base/status.h"
#include "src/model/asset.h"

namespace meshpress::merge {

struct MergeOptions {
  // Both 0: merge only what is exactly planar in the stored coordinates. Otherwise
  // near-planar regions (see records::RecordOptions; one given alone leaves the other
  // unbounded, records::RecordOptions::Resolved) merge and the report gives the largest
  // deviation introduced.
  double angle_degrees = 0;
  double distance = 0;
  int threads = 0;  // 0: one per core (big meshes only; the result does not depend on it)
  bool exact() const { return angle_degrees <= 0 && distance <= 0; }
};

struct SkippedRegion {
  std::uint32_t submesh = 0;
  std::uint32_t region = 0;
  std::uint32_t triangles = 0;
  std::string reason;
};

struct SkippedSubmesh {
  std::uint32_t submesh = 0;
  std::string reason;
};

struct MergeReport {
  std::uint64_t triangles_before = 0, triangles_after = 0;
  std::uint64_t vertices_before = 0, vertices_after = 0;
  // Sum over regions of n + 2h - 2 (+ 2 per interior vertex that must stay) after the
  // removable vertices go, plus every triangle outside the regions.
  std::uint64_t lower_bound_triangles = 0;
  std::uint64_t regions = 0;            // JL_group2 regions (two or more triangles)
  std::uint64_t regions_merged = 0;     // re-triangulated
  std::uint64_t regions_unchanged = 0;  // already minimal: no vertex could go
  std::vector<SkippedRegion> regions_skipped;
  std::vector<SkippedSubmesh> submeshes_skipped;
  double max_deviation = 0;  // upper bound of the distance moved (0 in exact mode)
  double seconds = 0;
};

// Optimizes `asset` in place. Unchanged when nothing can merge (byte-identical output).
// Warnings: dropped edge lists / LOD levels. Cost O(t log t) for t triangles.
Result<MergeReport> Optimize(model::Asset& asset, const MergeOptions& options, Diagnostics& diag);

}  // namespace meshpress::merge
