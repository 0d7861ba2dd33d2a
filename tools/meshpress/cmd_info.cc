// SPDX-License-Identifier: GPL-3.0-or-later
// `meshpress info IN [--json]`: what a mesh file holds.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "src/model/vertex_format.h"
#include "tools/meshpress/cli.h"
#include "tools/pipeline/report_json.h"

namespace meshpress::cli {
namespace {

void PrintInfo(const std::string& path, const model::Asset& a) {
  model::AssetStats stats = model::ComputeStats(a);
  pipeline::PresentParts p = pipeline::Present(a);
  std::printf("%s: %s %s, %s-endian\n", path.c_str(), a.source.format.c_str(),
              a.source.version.c_str(), a.source.byte_order == ByteOrder::kBig ? "big" : "little");
  std::printf("  %llu triangles, %llu vertices, %zu submeshes\n",
              static_cast<unsigned long long>(stats.triangles),
              static_cast<unsigned long long>(stats.vertices), a.submeshes.size());
  if (a.shared_geometry)
    std::printf("  shared geometry: %u vertices [%s]\n", a.shared_geometry->vertex_count,
                pipeline::Declaration(*a.shared_geometry).c_str());
  for (std::size_t i = 0; i < a.submeshes.size(); ++i) {
    const model::SubMesh& sm = a.submeshes[i];
    const model::VertexData* g = a.GeometryOf(sm);
    std::printf("  submesh %zu '%s': %s, %llu triangles, %u vertices%s%s\n", i, sm.material.c_str(),
                model::OperationName(sm.operation_or_default()).c_str(),
                static_cast<unsigned long long>(model::TriangleCount(sm, a)),
                g ? g->vertex_count : 0, sm.use_shared_vertices ? " (shared)" : "",
                sm.geometry ? (" [" + pipeline::Declaration(*sm.geometry) + "]").c_str() : "");
  }
  std::string parts;
  auto add = [&](bool on, const char* name) {
    if (on) parts += std::string(parts.empty() ? "" : ", ") + name;
  };
  add(p.lod, "lod");
  add(p.edge_lists, "edge_lists");
  add(p.poses, "poses");
  add(p.animations, "animations");
  add(p.bone_assignments, "bone_assignments");
  add(p.skeleton, "skeleton");
  std::printf("  present: %s\n", parts.empty() ? "(none)" : parts.c_str());
}

}  // namespace

void AddInfoCommand(CLI::App& app, int& exit_code) {
  struct Args {
    std::string in;
    bool json = false;
    InputOptions input;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("info", "Describe a mesh file");
  cmd->add_option("IN", args->in, "Input file")->required();
  cmd->add_flag("--json", args->json, "Machine-readable output");
  AddInputOptions(cmd, args->input);
  cmd->callback([args, &exit_code] {
    pipeline::InfoResult r = pipeline::Info({Input(args->in, args->input)});
    exit_code = Finish(r.outcome);
    if (exit_code != kExitOk) return;
    const model::Asset& asset = r.bundle.meshes[0].asset;
    if (args->json) {
      std::fputs(pipeline::InfoJson(args->in, asset).c_str(), stdout);
    } else {
      PrintInfo(args->in, asset);
    }
  });
}

}  // namespace meshpress::cli
