// SPDX-License-Identifier: GPL-3.0-or-later
// The publish step: optimize, write through the registry, decode the written bytes, measure.
#include "tools/pipeline/publish.h"

#include <algorithm>
#include <chrono>
#include <map>

#include "formats/draco/error_bound.h"
#include "formats/registry.h"
#include "src/diff/diff.h"
#include "src/diff/web_error.h"

namespace meshpress::pipeline {

Result<std::vector<std::uint8_t>> Publish(const model::Asset& input, const std::string& output,
                                          const PublishOptions& options, Diagnostics& diag,
                                          PublishReport& report) {
  const auto start = std::chrono::steady_clock::now();
  const formats::Format* format = formats::FindFormatByPath(output);
  if (format == nullptr || (format->id != "glb" && format->id != "drc"))
    return Status(ErrorCode::kUnsupported, "publish writes .glb or .drc, not '" + output + "'");
  formats::WriteOptions wo;
  wo.draco = options.draco;
  if (format->id == "glb") wo.materials = options.materials;
  RETURN_IF_ERROR(format->check_write(wo));
  report.format = std::string(format->id);
  report.draco = options.draco;

  model::Asset asset = input;
  if (options.optimize) {
    ASSIGN_OR_RETURN(merge::MergeReport m, merge::Optimize(asset, {}, diag));
    report.optimize = m;
  }
  const double default_error = formats::draco_io::DefaultMaxError(input);
  report.diagonal = default_error * 1e4;
  report.max_error_requested = options.max_error > 0 ? options.max_error : default_error;

  wo.max_error = report.max_error_requested;
  ASSIGN_OR_RETURN(std::vector<std::uint8_t> bytes,
                   formats::WriteToMemory(*format, asset, wo, diag));
  report.bytes = bytes.size();

  // What a client gets: decode our own bytes and compare with the input.
  Diagnostics decode_diag;
  Result<model::Asset> decoded = format->read(bytes, decode_diag, formats::ReadOptions{});
  if (!decoded.ok())
    return Status(ErrorCode::kProcessing,
                  "our own output does not decode: " + decoded.status().ToString());
  const model::AssetStats stats = model::ComputeStats(*decoded);
  report.triangles = stats.triangles;
  report.vertices = stats.vertices;
  std::map<std::uint16_t, std::string> names;
  if (decoded->submesh_names)
    for (const model::SubMeshName& n : *decoded->submesh_names) names[n.index] = n.name;
  for (std::size_t i = 0; i < decoded->submeshes.size(); ++i) {
    const model::SubMesh& sm = decoded->submeshes[i];
    PublishedMesh& m = report.meshes.emplace_back();
    m.name = names[static_cast<std::uint16_t>(i)];
    m.material = sm.material;
    m.triangles = model::TriangleCount(sm, *decoded);
    if (std::find(report.materials.begin(), report.materials.end(), sm.material) ==
        report.materials.end())
      report.materials.push_back(sm.material);
  }
  // Vertices against what was encoded (the optimizer removes vertices, exactly), the surface
  // against the input.
  report.vertex_deviation = diff::VertexDeviation(asset, *decoded);
  diff::DiffOptions d;
  d.tolerance = report.max_error_requested;
  d.relative = false;
  d.samples = 0;  // every vertex and one area-weighted sample per triangle on average
  report.hausdorff = diff::Diff(input, *decoded, d).hausdorff;
  report.max_error_achieved = std::max(report.vertex_deviation, report.hausdorff);
  report.warnings = diag.warnings();
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return bytes;
}

}  // namespace meshpress::pipeline
