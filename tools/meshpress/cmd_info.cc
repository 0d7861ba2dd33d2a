// SPDX-License-Identifier: GPL-3.0-or-later
// `meshpress info IN [--json]`: what a mesh or skeleton file holds; for a mesh, whether its
// linked skeleton is there and fits its bone assignments.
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

void PrintSkeletonInfo(const std::string& path, const model::Skeleton& s,
                       const std::vector<model::SkeletonFinding>& findings) {
  const model::SkeletonStats stats = model::ComputeStats(s);
  std::printf("%s: %s %s, %s-endian\n", path.c_str(), s.source.format.c_str(),
              s.source.version.c_str(), s.source.byte_order == ByteOrder::kBig ? "big" : "little");
  std::string roots;
  for (std::uint16_t h : model::RootBones(s))
    roots += (roots.empty() ? "" : ", ") +
             model::OgreName(s.bones[static_cast<std::size_t>(s.BoneIndex(h))].name);
  std::printf("  %zu bones (%zu with a scale), roots: %s\n", stats.bones, stats.bone_scales,
              roots.empty() ? "(none)" : roots.c_str());
  if (s.blend_mode)
    std::printf("  blend mode %u (%s)\n", *s.blend_mode,
                *s.blend_mode == 0 ? "average" : "cumulative");
  std::printf("  %zu animations, %zu tracks, %zu keyframes (%zu with a scale)\n", stats.animations,
              stats.tracks, stats.keyframes, stats.keyframe_scales);
  for (const model::SkeletonAnimation& a : s.animations) {
    std::size_t keyframes = 0;
    for (const model::BoneTrack& t : a.tracks) keyframes += t.keyframes.size();
    std::printf("  animation '%s': length %.9g s, %zu tracks, %zu keyframes%s\n",
                model::OgreName(a.name).c_str(), static_cast<double>(a.length.value),
                a.tracks.size(), keyframes, a.base_info ? ", relative to a base pose" : "");
  }
  for (const model::AnimationLink& l : s.links)
    std::printf("  link to '%s', scale %.9g\n", model::OgreName(l.skeleton).c_str(),
                static_cast<double>(l.scale.value));
  if (!s.opaque_chunks.empty()) std::printf("  %zu unknown chunks kept\n", s.opaque_chunks.size());
  for (const model::SkeletonFinding& f : findings)
    std::printf("  %s: %s\n", f.severity == model::Severity::kWarning ? "warning" : "note",
                f.message.c_str());
}

void PrintMaterialScriptInfo(const std::string& path, const model::BundleMaterialScript& script) {
  std::printf("%s: %s, %zu materials\n", path.c_str(), script.file.format.c_str(),
              script.materials.size());
  for (const model::Material& m : script.materials) {
    std::string parents;
    for (const std::string& p : m.parents) parents += (parents.empty() ? " : " : " ") + p;
    std::printf("  material '%s'%s (line %d): %zu techniques\n", m.name.c_str(), parents.c_str(),
                m.at.line, m.techniques.size());
    for (std::size_t t = 0; t < m.techniques.size(); ++t) {
      const model::Technique& tech = m.techniques[t];
      std::printf("    technique %zu '%s' (scheme %s, lod %u): %zu passes\n", t, tech.name.c_str(),
                  tech.scheme.c_str(), tech.lod_index, tech.passes.size());
      for (std::size_t p = 0; p < tech.passes.size(); ++p) {
        const model::Pass& pass = tech.passes[p];
        std::printf("      pass %zu '%s': lighting %s, scene_blend %s %s, %zu texture units%s\n", p,
                    pass.name.c_str(), pass.lighting ? "on" : "off", pass.scene_blend[0].c_str(),
                    pass.scene_blend[1].c_str(), pass.units.size(),
                    pass.programs.empty() ? "" : ", shader programs");
        for (std::size_t u = 0; u < pass.units.size(); ++u) {
          const model::TextureUnit& unit = pass.units[u];
          std::printf("        unit %zu '%s': texture '%s' (%s, set %u, %s)\n", u,
                      unit.name.c_str(), unit.texture.c_str(), unit.texture_type.c_str(),
                      unit.tex_coord_set, unit.colour_op.empty() ? "" : unit.colour_op[0].c_str());
        }
      }
    }
  }
}

// Each material the mesh names: where it is defined, and its textures' files.
void PrintMaterials(const model::Bundle& bundle) {
  for (const model::Reference& m : bundle.references) {
    if (m.kind != model::ReferenceKind::kMaterialScript) continue;
    if (m.built_in)
      std::printf("  material '%s': Ogre's built-in\n", m.name.c_str());
    else if (m.path)
      std::printf("  material '%s': %s:%d\n", m.name.c_str(), m.path->string().c_str(), m.line);
    else
      std::printf("  material '%s': not defined (white)\n", m.name.c_str());
    for (const model::Reference& t : bundle.references)
      if (t.kind == model::ReferenceKind::kTexture && t.material == m.name)
        std::printf("    %s '%s': %s\n", t.role.c_str(), t.name.c_str(),
                    t.path ? t.path->string().c_str() : "not found");
  }
}

}  // namespace

void AddInfoCommand(CLI::App& app, int& exit_code) {
  struct Args {
    std::string in, skeleton;
    std::vector<std::string> materials, textures;
    bool json = false;
    InputOptions input;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("info", "Describe a mesh, skeleton or material script");
  cmd->add_option("IN", args->in, "Input file")->required();
  cmd->add_flag("--json", args->json, "Machine-readable output");
  cmd->add_option("--skeleton", args->skeleton,
                  "The mesh's skeleton file (default: the one its link names, next to it)");
  cmd->add_option("--materials", args->materials,
                  "A folder of .material scripts, after the mesh's own (repeatable)");
  cmd->add_option("--textures", args->textures,
                  "A folder of textures, after the script's and the mesh's (repeatable)");
  AddInputOptions(cmd, args->input);
  cmd->callback([args, &exit_code] {
    pipeline::InfoRequest request{Input(args->in, args->input)};
    request.input.skeleton_path = args->skeleton;
    request.input.material_folders.assign(args->materials.begin(), args->materials.end());
    request.input.texture_folders.assign(args->textures.begin(), args->textures.end());
    request.input.search_folders.insert(request.input.search_folders.end(), args->materials.begin(),
                                        args->materials.end());
    pipeline::InfoResult r = pipeline::Info(request);
    exit_code = Finish(r.outcome);
    if (exit_code != kExitOk) return;
    if (r.bundle.meshes.empty() && r.bundle.skeletons.empty()) {  // a material script
      const model::BundleMaterialScript& script = r.bundle.material_scripts[0];
      if (args->json)
        std::fputs(pipeline::MaterialScriptInfoJson(args->in, script).c_str(), stdout);
      else
        PrintMaterialScriptInfo(args->in, script);
      return;
    }
    if (r.bundle.meshes.empty()) {
      const model::Skeleton& skeleton = r.bundle.skeletons[0].skeleton;
      if (args->json)
        std::fputs(pipeline::SkeletonInfoJson(args->in, skeleton, r.findings).c_str(), stdout);
      else
        PrintSkeletonInfo(args->in, skeleton, r.findings);
      return;
    }
    const model::Asset& asset = r.bundle.meshes[0].asset;
    if (args->json) {
      std::fputs(pipeline::InfoJson(args->in, asset, r.link, &r.bundle).c_str(), stdout);
    } else {
      PrintInfo(args->in, asset);
      if (r.link) std::printf("  %s\n", pipeline::Describe(*r.link).c_str());
      PrintMaterials(r.bundle);
    }
  });
}

}  // namespace meshpress::cli
