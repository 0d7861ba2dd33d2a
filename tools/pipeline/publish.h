// SPDX-License-Identifier: GPL-3.0-or-later
// `publish`: the lossless optimize, then the web format's writer (Draco compression into .glb
// or .drc), then an honest measurement of what the written file decodes to.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "src/base/diagnostics.h"
#include "src/base/status.h"
#include "src/merge/merge.h"
#include "src/model/asset.h"
#include "src/model/web_material.h"

namespace meshpress::pipeline {

struct PublishOptions {
  bool optimize = true;
  bool draco = true;     // false: plain .glb
  double max_error = 0;  // model units; <= 0: 1e-4 of the bounding-box diagonal
  // .glb: the materials and images to embed (WebMaterialsOf); nullptr: materials by name.
  const model::WebMaterials* materials = nullptr;
};

// One primitive / submesh as a client decodes it.
struct PublishedMesh {
  std::string name;
  std::string material;
  std::uint64_t triangles = 0;
};

struct PublishReport {
  std::string format;  // "glb" or "drc"
  bool draco = true;
  std::optional<merge::MergeReport> optimize;  // absent without the optimize step
  double diagonal = 0;                         // of the input's bounding box
  double max_error_requested = 0;              // model units
  // Measured on the decoded output: the nearest-vertex distance (both ways) to the mesh that
  // was encoded (after optimizing), the symmetric surface distance to the input, and the
  // larger of the two (src/diff/web_error.h, diff::Diff).
  double vertex_deviation = 0;
  double hausdorff = 0;
  double max_error_achieved = 0;
  std::uint64_t triangles = 0;  // decoded
  std::uint64_t vertices = 0;   // decoded
  std::uint64_t bytes = 0;
  std::vector<PublishedMesh> meshes;
  std::vector<std::string> materials;  // distinct, in order of first use
  std::vector<Warning> warnings;
  double seconds = 0;
};

// Publishes `input` in the web format of `output` (a path, or just its extension: ".glb" or
// ".drc"), written and decoded again through the format registry: returns the file's bytes
// and fills `report`. Losses are warned in `diag` (the caller applies the strict rule, see
// WriteOutput). Options the format cannot honour fail before any work.
Result<std::vector<std::uint8_t>> Publish(const model::Asset& input, const std::string& output,
                                          const PublishOptions& options, Diagnostics& diag,
                                          PublishReport& report);

}  // namespace meshpress::pipeline
