// SPDX-License-Identifier: GPL-3.0-or-later
// `meshpress info IN [--json]`: what a mesh file holds.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "src/base/json.h"
#include "src/model/vertex_format.h"
#include "tools/meshpress/cli.h"

namespace meshpress::cli {
namespace {

struct Parts {
  bool lod, edge_lists, poses, animations, bone_assignments, skeleton, shared_geometry;
};

Parts PresentParts(const model::Asset& a) {
  Parts p{};
  p.lod = a.lod.has_value();
  p.edge_lists = a.edge_lists.has_value();
  p.poses = a.poses && !a.poses->empty();
  p.animations = a.animations && !a.animations->empty();
  p.bone_assignments = !a.shared_bone_assignments.empty();
  for (const model::SubMesh& sm : a.submeshes)
    p.bone_assignments = p.bone_assignments || !sm.bone_assignments.empty();
  p.skeleton = a.skeleton.has_value();
  p.shared_geometry = a.shared_geometry.has_value();
  return p;
}

std::string Declaration(const model::VertexData& vd) {
  std::string s;
  for (const model::VertexElement& e : vd.elements) {
    if (!s.empty()) s += ' ';
    s += std::string(model::SemanticName(e.semantic));
    if (e.semantic == model::kTexCoord) s += std::to_string(e.index);
    s += ':';
    s += std::string(model::TypeInfo(e.type).name);
  }
  return s;
}

void PrintJson(const std::string& path, const model::Asset& a) {
  model::AssetStats stats = model::ComputeStats(a);
  Parts p = PresentParts(a);
  JsonWriter j;
  j.BeginObject();
  j.String("file", path);
  j.String("format", a.source.format);
  j.String("version", a.source.version);
  j.String("endian", a.source.byte_order == ByteOrder::kBig ? "big" : "little");
  j.UInt("triangles", stats.triangles);
  j.UInt("vertices", stats.vertices);
  if (a.shared_geometry) {
    j.BeginObject("shared_geometry");
    j.UInt("vertices", a.shared_geometry->vertex_count);
    j.String("declaration", Declaration(*a.shared_geometry));
    j.EndObject();
  }
  j.BeginArray("submeshes");
  for (const model::SubMesh& sm : a.submeshes) {
    const model::VertexData* g = a.GeometryOf(sm);
    j.BeginObject();
    j.String("material", sm.material);
    j.String("operation", model::OperationName(sm.operation_or_default()));
    j.UInt("triangles", model::TriangleCount(sm, a));
    j.UInt("indices", sm.index.indices.size());
    j.Bool("indices_32bit", sm.index.is_32bit);
    j.UInt("vertices", g ? g->vertex_count : 0);
    j.Bool("shared_vertices", sm.use_shared_vertices);
    if (sm.geometry) j.String("declaration", Declaration(*sm.geometry));
    j.UInt("bone_assignments", sm.bone_assignments.size());
    j.EndObject();
  }
  j.EndArray();
  j.BeginObject("present");
  j.Bool("lod", p.lod);
  j.Bool("edge_lists", p.edge_lists);
  j.Bool("poses", p.poses);
  j.Bool("animations", p.animations);
  j.Bool("bone_assignments", p.bone_assignments);
  j.Bool("skeleton", p.skeleton);
  j.Bool("shared_geometry", p.shared_geometry);
  j.Bool("bounds", a.bounds.has_value());
  j.Bool("submesh_names", a.submesh_names.has_value());
  j.Bool("extremes", !a.extremes.empty());
  j.EndObject();
  if (a.lod) j.UInt("lod_levels", a.lod->num_levels);
  if (a.skeleton) j.String("skeleton", *a.skeleton);
  if (a.poses) j.UInt("poses", a.poses->size());
  if (a.animations) j.UInt("animations", a.animations->size());
  j.UInt("unknown_chunks", a.opaque_chunks.size());
  j.EndObject();
  std::fputs(j.str().c_str(), stdout);
}

void PrintText(const std::string& path, const model::Asset& a) {
  model::AssetStats stats = model::ComputeStats(a);
  Parts p = PresentParts(a);
  std::printf("%s: %s %s, %s-endian\n", path.c_str(), a.source.format.c_str(),
              a.source.version.c_str(), a.source.byte_order == ByteOrder::kBig ? "big" : "little");
  std::printf("  %llu triangles, %llu vertices, %zu submeshes\n",
              static_cast<unsigned long long>(stats.triangles),
              static_cast<unsigned long long>(stats.vertices), a.submeshes.size());
  if (a.shared_geometry)
    std::printf("  shared geometry: %u vertices [%s]\n", a.shared_geometry->vertex_count,
                Declaration(*a.shared_geometry).c_str());
  for (std::size_t i = 0; i < a.submeshes.size(); ++i) {
    const model::SubMesh& sm = a.submeshes[i];
    const model::VertexData* g = a.GeometryOf(sm);
    std::printf("  submesh %zu '%s': %s, %llu triangles, %u vertices%s%s\n", i, sm.material.c_str(),
                model::OperationName(sm.operation_or_default()).c_str(),
                static_cast<unsigned long long>(model::TriangleCount(sm, a)),
                g ? g->vertex_count : 0, sm.use_shared_vertices ? " (shared)" : "",
                sm.geometry ? (" [" + Declaration(*sm.geometry) + "]").c_str() : "");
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
    Diagnostics diag;
    Result<model::Asset> asset = LoadAsset(args->in, diag, args->input);
    PrintWarnings(diag);
    if (!asset.ok()) {
      exit_code = Fail(asset.status(), true);
      return;
    }
    if (args->json) {
      PrintJson(args->in, *asset);
    } else {
      PrintText(args->in, *asset);
    }
    exit_code = kExitOk;
  });
}

}  // namespace meshpress::cli
