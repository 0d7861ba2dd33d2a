// SPDX-License-Identifier: GPL-3.0-or-later
// The jobs: each one loads, runs its step and saves, and stops at the first failure.
#include "tools/pipeline/pipeline.h"

#include <stb/stb_image_write.h>

#include <vector>

#include "formats/registry.h"
#include "src/base/file_io.h"
#include "src/diff/render.h"
#include "src/diff/surface.h"
#include "src/model/vertex_format.h"
#include "tools/pipeline/materials.h"
#include "tools/pipeline/report_json.h"

namespace meshpress::pipeline {
namespace {

void PngSink(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(context);
  const auto* p = static_cast<const std::uint8_t*>(data);
  out->insert(out->end(), p, p + size);
}

Status WritePng(const std::string& path, const diff::Image& img) {
  std::vector<std::uint8_t> png;
  if (stbi_write_png_to_func(&PngSink, &png, img.width, img.height, 3, img.rgb.data(),
                             img.width * 3) == 0)
    return Status(ErrorCode::kIoError, "cannot encode the PNG");
  return WriteFileAtomic(path, png);
}

// The load step of info and convert: a skeleton file is their input too, and a mesh's linked
// skeleton is read (for LinkOf).
LoadRequest WithSkeletons(LoadRequest input) {
  input.accept_skeleton = true;
  input.read_skeleton = true;
  return input;
}

}  // namespace

bool Outcome::Check(Status s, Step at) {
  if (s.ok()) return true;
  status = std::move(s);
  step = at;
  return false;
}

PresentParts Present(const model::Asset& a) {
  PresentParts p;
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

std::optional<SkeletonLink> LinkOf(const model::Bundle& bundle) {
  const model::Reference* r = bundle.Find(model::ReferenceKind::kSkeleton);
  if (r == nullptr || bundle.meshes.empty()) return std::nullopt;
  SkeletonLink link;
  link.reference = *r;
  if (r->loaded) {
    const model::Skeleton& skeleton = bundle.skeletons[*r->loaded].skeleton;
    link.bones = skeleton.bones.size();
    link.check = model::CheckBoneLink(bundle.meshes[r->mesh].asset, skeleton);
  }
  return link;
}

std::string Describe(const SkeletonLink& link) {
  const model::Reference& r = link.reference;
  std::string s =
      r.from_caller ? "skeleton '" + r.path->string() + "' (given)" : "skeleton '" + r.name + "'";
  if (!link.found()) return s + " not found next to the mesh: the mesh will not be animated";
  if (!r.from_caller) {
    s += " found";
    if (r.resolution.letter_case) s += " by letter case";
    if (r.resolution.backslashes) s += " with '\\' read as '/'";
    if (r.resolution.base_name) s += " by its base name";
    s += " (" + r.path->string() + ")";
  }
  if (!link.read()) return s + ", but it cannot be read: " + r.load_error;
  s += ", " + std::to_string(link.bones) + " bones; ";
  const model::BoneLinkCheck& c = link.check;
  if (c.unknown_assignments == 0) {
    s += c.assignments == 0 ? "the mesh has no bone assignments"
                            : "every bone assignment names one of its bones";
  } else {
    s += std::to_string(c.unknown_assignments) + " of " + std::to_string(c.assignments) +
         " bone assignments name bones it does not have (handles";
    for (std::size_t i = 0; i < c.unknown_bones.size() && i < 8; ++i)
      s += " " + std::to_string(c.unknown_bones[i]);
    s += c.unknown_bones.size() > 8 ? " ...)" : ")";
  }
  if (c.assignments_past_vertices > 0)
    s += "; " + std::to_string(c.assignments_past_vertices) +
         " assignments name vertices past their geometry";
  if (c.vertices_over_four > 0)
    s += "; " + std::to_string(c.vertices_over_four) +
         " vertices have more than 4 (Ogre keeps the 4 largest)";
  return s;
}

InfoResult Info(const InfoRequest& request) {
  InfoResult r;
  LoadRequest input = WithSkeletons(request.input);
  input.accept_material_script = true;
  input.read_materials = true;
  Result<model::Bundle> bundle = Load(input, r.outcome.diagnostics);
  if (!r.outcome.Check(bundle.status(), Step::kLoad)) return r;
  r.bundle = std::move(bundle).value();
  if (r.bundle.meshes.empty() && r.bundle.skeletons.empty()) return r;  // a script
  r.link = LinkOf(r.bundle);
  if (r.bundle.meshes.empty())
    for (model::SkeletonFinding& f : model::CheckSkeleton(r.bundle.skeletons[0].skeleton))
      if (f.severity != model::Severity::kError) r.findings.push_back(std::move(f));
  return r;
}

ConvertResult Convert(const ConvertRequest& request) {
  ConvertResult r;
  Diagnostics& diag = r.outcome.diagnostics;
  Result<model::Bundle> bundle = Load(WithSkeletons(request.input), diag);
  if (!r.outcome.Check(bundle.status(), Step::kLoad)) return r;
  if (bundle->meshes.empty()) {
    r.outcome.Check(Save(bundle->skeletons[0].skeleton, request.output, diag), Step::kSave);
    return r;
  }
  if (std::optional<SkeletonLink> link = LinkOf(*bundle)) diag.Note("skeleton", Describe(*link));
  r.outcome.Check(Save(bundle->meshes[0].asset, request.output, diag), Step::kSave);
  return r;
}

RecordsResult Records(const RecordsRequest& request) {
  RecordsResult r;
  Result<model::Bundle> bundle = Load(request.input, r.outcome.diagnostics);
  if (!r.outcome.Check(bundle.status(), Step::kLoad)) return r;
  r.bundle = std::move(bundle).value();
  // The records point into the asset's vertex buffers: built on the asset where it stays.
  Result<records::AssetRecords> rec =
      records::BuildRecords(r.bundle.meshes[0].asset, request.options);
  if (r.outcome.Check(rec.status(), Step::kProcess)) r.records = std::move(rec).value();
  return r;
}

OptimizeResult Optimize(const OptimizeRequest& request) {
  OptimizeResult r;
  Diagnostics& diag = r.outcome.diagnostics;
  Result<model::Bundle> bundle = Load(request.input, diag);
  if (!r.outcome.Check(bundle.status(), Step::kLoad)) return r;
  model::Asset& asset = bundle->meshes[0].asset;
  Result<merge::MergeReport> report = merge::Optimize(asset, request.options, diag);
  if (!r.outcome.Check(report.status(), Step::kProcess)) return r;
  r.report = std::move(report).value();
  if (!r.outcome.Check(Save(asset, request.output, diag), Step::kSave)) return r;
  if (!request.report_path.empty())
    r.outcome.Check(WriteText(request.report_path, OptimizeReportJson(r.report)), Step::kSave);
  return r;
}

DiffResult Diff(const DiffRequest& request) {
  DiffResult r;
  Diagnostics& diag = r.outcome.diagnostics;
  LoadRequest in_a = request.a, in_b = request.b;
  in_a.accept_skeleton = in_b.accept_skeleton = true;
  Result<model::Bundle> a = Load(in_a, diag);
  if (!r.outcome.Check(a.status(), Step::kLoad)) return r;
  Result<model::Bundle> b = Load(in_b, diag);
  if (!r.outcome.Check(b.status(), Step::kLoad)) return r;
  if (a->meshes.empty() != b->meshes.empty()) {
    r.outcome.Check(InvalidInput("'" + request.a.path + "' and '" + request.b.path +
                                 "' are not both meshes or both skeletons"),
                    Step::kLoad);
    return r;
  }
  if (a->meshes.empty()) {
    r.skeletons = true;
    r.skeleton_report = diff::DiffSkeletons(a->skeletons[0].skeleton, b->skeletons[0].skeleton,
                                            request.skeleton_options);
    r.compared = true;
    if (!request.image_path.empty())
      r.outcome.Check(Status(ErrorCode::kUnsupported, "--image draws meshes, not skeletons"),
                      Step::kSave);
    return r;
  }
  const model::Asset& asset_a = a->meshes[0].asset;
  const model::Asset& asset_b = b->meshes[0].asset;
  r.report = diff::Diff(asset_a, asset_b, request.options);
  r.compared = true;
  if (!request.image_path.empty()) {
    const diff::Image img =
        diff::RenderComparison(diff::BuildSurface(asset_a), diff::BuildSurface(asset_b));
    r.outcome.Check(WritePng(request.image_path, img), Step::kSave);
  }
  return r;
}

PublishResult Publish(const PublishRequest& request) {
  PublishResult r;
  Diagnostics& diag = r.outcome.diagnostics;
  // The materials (and their textures) only a .glb can carry; resolved only when the output
  // and its options are valid, so that a refusal comes before any work.
  const formats::Format* format = formats::FindFormatByPath(request.output);
  formats::WriteOptions check;
  check.draco = request.options.draco;
  const bool glb = format != nullptr && format->id == "glb" && format->check_write(check).ok();
  LoadRequest input = request.input;
  input.read_materials = glb;
  Result<model::Bundle> bundle = Load(input, diag);
  if (!r.outcome.Check(bundle.status(), Step::kLoad)) return r;
  PublishOptions options = request.options;
  model::WebMaterials materials;
  if (glb) {
    materials = WebMaterialsOf(*bundle, diag);
    options.materials = &materials;
  }
  Result<std::vector<std::uint8_t>> bytes =
      Publish(bundle->meshes[0].asset, request.output, options, diag, r.report);
  if (!r.outcome.Check(bytes.status(), Step::kProcess)) return r;
  if (!r.outcome.Check(WriteOutput(request.output, *bytes, request.strict, diag), Step::kSave))
    return r;
  if (!request.report_path.empty())
    r.outcome.Check(WriteText(request.report_path, PublishReportJson(r.report)), Step::kSave);
  return r;
}

}  // namespace meshpress::pipeline
