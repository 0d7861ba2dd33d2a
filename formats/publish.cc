// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/publish.h"

#include <algorithm>
#include <chrono>
#include <map>

#include "formats/draco/draco_mesh.h"
#include "formats/draco/drc.h"
#include "formats/gltf/gltf.h"
#include "src/base/json.h"
#include "src/diff/diff.h"
#include "src/diff/web_error.h"

namespace meshpress::publish {

Result<std::vector<std::uint8_t>> Publish(const model::Asset& input, const std::string& extension,
                                          const PublishOptions& options, Diagnostics& diag,
                                          PublishReport& report) {
  const auto start = std::chrono::steady_clock::now();
  const bool glb = extension == ".glb";
  if (!glb && extension != ".drc")
    return Status(ErrorCode::kUnsupported, "publish writes .glb or .drc, not '" + extension + "'");
  if (!glb && !options.draco)
    return Status(ErrorCode::kUnsupported, "a .drc file is always Draco-compressed (--no-draco)");
  report.format = glb ? "glb" : "drc";
  report.draco = options.draco;

  model::Asset asset = input;
  if (options.optimize) {
    ASSIGN_OR_RETURN(merge::MergeReport m, merge::Optimize(asset, {}, diag));
    report.optimize = m;
  }
  const double default_error = formats::draco_io::DefaultMaxError(input);
  report.diagonal = default_error * 1e4;
  report.max_error_requested = options.max_error > 0 ? options.max_error : default_error;

  formats::draco_io::WebWriteOptions wo;
  wo.compress = options.draco;
  wo.max_error = report.max_error_requested;
  ASSIGN_OR_RETURN(std::vector<std::uint8_t> bytes, glb ? formats::gltf::Write(asset, wo, diag)
                                                        : formats::drc::Write(asset, wo, diag));
  report.bytes = bytes.size();

  // What a client gets: decode our own bytes and compare with the input.
  Diagnostics decode_diag;
  Result<model::Asset> decoded =
      glb ? formats::gltf::Read(bytes, decode_diag) : formats::drc::Read(bytes, decode_diag);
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

std::string ReportJson(const PublishReport& r) {
  JsonWriter j;
  j.BeginObject();
  j.String("format", r.format);
  j.Bool("draco", r.draco);
  j.Bool("optimized", r.optimize.has_value());
  if (r.optimize) {
    j.BeginObject("optimize");
    j.UInt("triangles_before", r.optimize->triangles_before);
    j.UInt("triangles_after", r.optimize->triangles_after);
    j.UInt("vertices_before", r.optimize->vertices_before);
    j.UInt("vertices_after", r.optimize->vertices_after);
    j.UInt("lower_bound_triangles", r.optimize->lower_bound_triangles);
    j.UInt("regions_skipped", r.optimize->regions_skipped.size());
    j.EndObject();
  }
  j.UInt("triangles", r.triangles);
  j.UInt("vertices", r.vertices);
  j.UInt("bytes", r.bytes);
  j.Double("diagonal", r.diagonal);
  j.Double("max_error_requested", r.max_error_requested);
  j.Double("max_error_achieved", r.max_error_achieved);
  j.Double("vertex_deviation", r.vertex_deviation);
  j.Double("hausdorff", r.hausdorff);
  j.BeginArray("meshes");
  for (const PublishedMesh& m : r.meshes) {
    j.BeginObject();
    j.String("name", m.name);
    j.String("material", m.material);
    j.UInt("triangles", m.triangles);
    j.EndObject();
  }
  j.EndArray();
  j.BeginArray("materials");
  for (const std::string& m : r.materials) j.String("", m);
  j.EndArray();
  j.BeginArray("warnings");
  for (const Warning& w : r.warnings) {
    j.BeginObject();
    j.String("part", w.part);
    j.String("message", w.message);
    j.Bool("loss", w.loss);
    j.EndObject();
  }
  j.EndArray();
  j.Double("seconds", r.seconds);
  j.EndObject();
  return j.str();
}

}  // namespace meshpress::publish
