// SPDX-License-Identifier: GPL-3.0-or-later
// The JSON builders; their key order and number formatting are part of the documented output.
#include "tools/pipeline/report_json.h"

#include "src/base/json.h"
#include "src/model/vertex_format.h"
#include "tools/pipeline/pipeline.h"

namespace meshpress::pipeline {
namespace {

// `structure`: what a diff found, people's words and whether it changes what the file is.
void JsonStructure(JsonWriter& j, const std::vector<diff::StructuralChange>& changes) {
  j.BeginArray("structure");
  for (const diff::StructuralChange& c : changes) {
    j.BeginObject();
    j.String("change", c.what);
    j.Bool("significant", c.significant);
    j.EndObject();
  }
  j.EndArray();
}

void JsonVec(JsonWriter& j, const char* key, const diff::Vec3& v) {
  j.BeginArray(key);
  for (double x : v) j.Double("", x);
  j.EndArray();
}

}  // namespace

std::string OptimizeReportJson(const merge::MergeReport& r) {
  JsonWriter j;
  j.BeginObject();
  j.UInt("triangles_before", r.triangles_before);
  j.UInt("triangles_after", r.triangles_after);
  j.UInt("vertices_before", r.vertices_before);
  j.UInt("vertices_after", r.vertices_after);
  j.UInt("lower_bound_triangles", r.lower_bound_triangles);
  j.UInt("regions", r.regions);
  j.UInt("regions_merged", r.regions_merged);
  j.UInt("regions_unchanged", r.regions_unchanged);
  j.BeginArray("regions_skipped");
  for (const merge::SkippedRegion& s : r.regions_skipped) {
    j.BeginObject();
    j.UInt("submesh", s.submesh);
    j.UInt("region", s.region);
    j.UInt("triangles", s.triangles);
    j.String("reason", s.reason);
    j.EndObject();
  }
  j.EndArray();
  j.BeginArray("submeshes_skipped");
  for (const merge::SkippedSubmesh& s : r.submeshes_skipped) {
    j.BeginObject();
    j.UInt("submesh", s.submesh);
    j.String("reason", s.reason);
    j.EndObject();
  }
  j.EndArray();
  j.Double("max_deviation", r.max_deviation);
  j.Double("seconds", r.seconds);
  j.EndObject();
  return j.str() + "\n";
}

std::string PublishReportJson(const PublishReport& r) {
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

std::string DiffJson(const std::string& a, const std::string& b, const diff::DiffReport& r) {
  JsonWriter j;
  j.BeginObject();
  j.String("a", a);
  j.String("b", b);
  j.Bool("equivalent", r.equivalent);
  j.Bool("geometry_equivalent", r.geometry_equivalent);
  j.Double("tolerance", r.tolerance);
  j.Double("diagonal", r.diagonal);
  j.Double("hausdorff", r.hausdorff);
  j.Double("hausdorff_a_to_b", r.hausdorff_ab);
  j.Double("hausdorff_b_to_a", r.hausdorff_ba);
  j.Double("mean_a_to_b", r.mean_ab);
  j.Double("mean_b_to_a", r.mean_ba);
  j.Double("area_a", r.area_a);
  j.Double("area_b", r.area_b);
  JsonVec(j, "min_a", r.min_a);
  JsonVec(j, "max_a", r.max_a);
  JsonVec(j, "min_b", r.min_b);
  JsonVec(j, "max_b", r.max_b);
  if (r.volume_a)
    j.Double("volume_a", *r.volume_a);
  else
    j.Null("volume_a");
  if (r.volume_b)
    j.Double("volume_b", *r.volume_b);
  else
    j.Null("volume_b");
  j.Double("uv_deviation", r.uv);
  j.Double("normal_deviation", r.normal);
  j.Double("colour_deviation", r.colour);
  j.UInt("queries", r.queries);
  j.BeginObject("worst");
  j.Bool("found", r.worst.found);
  j.String("side", std::string(1, r.worst.side));
  j.UInt("submesh", r.worst.submesh);
  j.UInt("triangle", r.worst.triangle);
  JsonVec(j, "position", r.worst.position);
  j.Double("distance", r.worst.distance);
  j.EndObject();
  JsonStructure(j, r.structure);
  j.BeginArray("submeshes");
  for (const diff::SubmeshDiff& s : r.submeshes) {
    j.BeginObject();
    j.String("material_a", s.material_a);
    j.String("material_b", s.material_b);
    j.UInt("triangles_a", s.triangles_a);
    j.UInt("triangles_b", s.triangles_b);
    j.Double("area_a", s.area_a);
    j.Double("area_b", s.area_b);
    j.Double("hausdorff", s.hausdorff);
    j.Double("uv_deviation", s.uv);
    j.Double("normal_deviation", s.normal);
    j.Double("colour_deviation", s.colour);
    j.EndObject();
  }
  j.EndArray();
  j.EndObject();
  return j.str();
}

std::string InfoJson(const std::string& path, const model::Asset& a,
                     const std::optional<SkeletonLink>& link, const model::Bundle* bundle) {
  model::AssetStats stats = model::ComputeStats(a);
  PresentParts p = Present(a);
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
  if (link) {
    j.BeginObject("skeleton_link");
    const model::Reference& r = link->reference;
    j.String("name", r.name);
    j.Bool("found", link->found());
    if (r.path) j.String("path", r.path->string());
    j.Bool("given", r.from_caller);
    j.Bool("letter_case", r.resolution.letter_case);
    j.Bool("backslashes", r.resolution.backslashes);
    j.Bool("base_name", r.resolution.base_name);
    j.Bool("read", link->read());
    if (!r.load_error.empty()) j.String("error", r.load_error);
    if (link->read()) {
      const model::BoneLinkCheck& c = link->check;
      j.UInt("bones", link->bones);
      j.UInt("assignments", c.assignments);
      j.Bool("assignments_name_bones", c.unknown_assignments == 0);
      j.UInt("unknown_assignments", c.unknown_assignments);
      j.BeginArray("unknown_bones");
      for (std::uint16_t h : c.unknown_bones) j.UInt("", h);
      j.EndArray();
      j.UInt("assignments_past_vertices", c.assignments_past_vertices);
      j.UInt("max_assignments_per_vertex", c.max_per_vertex);
      j.UInt("vertices_over_4", c.vertices_over_four);
      j.UInt("vertices_unassigned", c.vertices_unassigned);
    }
    j.EndObject();
  }
  if (bundle != nullptr) {
    j.BeginArray("materials");
    for (const model::Reference& m : bundle->references) {
      if (m.kind != model::ReferenceKind::kMaterialScript) continue;
      j.BeginObject();
      j.String("name", m.name);
      if (m.built_in)
        j.String("defined_in", "built-in");
      else if (m.path)
        j.String("defined_in", m.path->string());
      else
        j.Null("defined_in");
      if (m.path) j.UInt("line", static_cast<std::uint64_t>(m.line));
      j.Bool("letter_case", m.resolution.letter_case);
      j.BeginArray("textures");
      for (const model::Reference& t : bundle->references) {
        if (t.kind != model::ReferenceKind::kTexture || t.material != m.name) continue;
        j.BeginObject();
        j.String("role", t.role);
        j.String("name", t.name);
        if (t.path)
          j.String("file", t.path->string());
        else
          j.Null("file");
        j.Bool("found", t.path.has_value());
        j.EndObject();
      }
      j.EndArray();
      j.EndObject();
    }
    j.EndArray();
  }
  if (a.poses) j.UInt("poses", a.poses->size());
  if (a.animations) j.UInt("animations", a.animations->size());
  j.UInt("unknown_chunks", a.opaque_chunks.size());
  j.EndObject();
  return j.str();
}

namespace {

void ColourJson(JsonWriter& j, std::string_view key, const model::MaterialColour& c) {
  if (c.vertex) {
    j.String(key, "vertexcolour");
    return;
  }
  j.BeginArray(key);
  for (float v : c.rgba) j.Float("", v);
  j.EndArray();
}

void UnitJson(JsonWriter& j, const model::TextureUnit& u) {
  j.BeginObject();
  j.String("name", u.name);
  j.String("texture", u.texture);
  j.String("texture_type", u.texture_type);
  if (!u.frames.empty()) {
    j.BeginArray("frames");
    for (const std::string& f : u.frames) j.String("", f);
    j.EndArray();
  }
  j.UInt("tex_coord_set", u.tex_coord_set);
  j.String("colour_op", u.colour_op.empty() ? "" : u.colour_op[0]);
  j.String("env_map", u.env_map);
  j.UInt("line", static_cast<std::uint64_t>(u.at.line));
  j.EndObject();
}

}  // namespace

std::string MaterialScriptInfoJson(const std::string& path,
                                   const model::BundleMaterialScript& script) {
  JsonWriter j;
  j.BeginObject();
  j.String("file", path);
  j.String("format", script.file.format);
  j.BeginArray("materials");
  for (const model::Material& m : script.materials) {
    j.BeginObject();
    j.String("name", m.name);
    j.UInt("line", static_cast<std::uint64_t>(m.at.line));
    j.BeginArray("parents");
    for (const std::string& p : m.parents) j.String("", p);
    j.EndArray();
    j.BeginArray("techniques");
    for (const model::Technique& t : m.techniques) {
      j.BeginObject();
      j.String("name", t.name);
      j.String("scheme", t.scheme);
      j.UInt("lod_index", t.lod_index);
      j.BeginArray("passes");
      for (const model::Pass& p : t.passes) {
        j.BeginObject();
        j.String("name", p.name);
        ColourJson(j, "ambient", p.ambient);
        ColourJson(j, "diffuse", p.diffuse);
        ColourJson(j, "specular", p.specular);
        j.Float("shininess", p.shininess);
        ColourJson(j, "emissive", p.emissive);
        j.BeginArray("scene_blend");
        for (const std::string& f : p.scene_blend) j.String("", f);
        j.EndArray();
        j.Bool("lighting", p.lighting);
        j.Bool("depth_write", p.depth_write);
        j.String("cull_hardware", p.cull_hardware);
        j.String("alpha_rejection", p.alpha_rejection);
        j.UInt("alpha_rejection_value", p.alpha_rejection_value);
        j.UInt("programs", p.programs.size());
        j.UInt("rtss", p.rtss.size());
        j.BeginArray("units");
        for (const model::TextureUnit& u : p.units) UnitJson(j, u);
        j.EndArray();
        j.EndObject();
      }
      j.EndArray();
      j.EndObject();
    }
    j.EndArray();
    j.EndObject();
  }
  j.EndArray();
  j.EndObject();
  return j.str() + "\n";
}

std::string SkeletonInfoJson(const std::string& path, const model::Skeleton& s,
                             const std::vector<model::SkeletonFinding>& findings) {
  JsonWriter j;
  j.BeginObject();
  j.String("file", path);
  j.String("format", s.source.format);
  j.String("version", s.source.version);
  j.String("endian", s.source.byte_order == ByteOrder::kBig ? "big" : "little");
  j.UInt("bones", s.bones.size());
  j.BeginArray("roots");
  for (std::uint16_t h : model::RootBones(s))
    j.String("", model::OgreName(s.bones[static_cast<std::size_t>(s.BoneIndex(h))].name));
  j.EndArray();
  // Ogre's default is average when the chunk is absent; `blend_mode_chunk` says whether it was.
  const std::uint16_t blend = s.blend_mode.value_or(0);
  j.String("blend_mode", blend == 0 ? "average" : blend == 1 ? "cumulative" : "other");
  j.Bool("blend_mode_chunk", s.blend_mode.has_value());
  if (s.blend_mode) j.UInt("blend_mode_value", *s.blend_mode);
  const model::SkeletonStats stats = model::ComputeStats(s);
  j.UInt("bone_scales", stats.bone_scales);
  j.BeginArray("animations");
  for (const model::SkeletonAnimation& a : s.animations) {
    std::size_t keyframes = 0, scales = 0;
    for (const model::BoneTrack& t : a.tracks) {
      keyframes += t.keyframes.size();
      for (const model::BoneKeyframe& k : t.keyframes) scales += k.scale.has_value();
    }
    j.BeginObject();
    j.String("name", model::OgreName(a.name));
    j.Float("length", a.length);
    j.UInt("tracks", a.tracks.size());
    j.UInt("keyframes", keyframes);
    j.UInt("keyframe_scales", scales);
    if (a.base_info) {
      j.BeginObject("base");
      j.String("animation", model::OgreName(a.base_info->animation));
      j.Float("time", a.base_info->time);
      j.EndObject();
    }
    j.EndObject();
  }
  j.EndArray();
  j.UInt("tracks", stats.tracks);
  j.UInt("keyframes", stats.keyframes);
  j.BeginArray("links");
  for (const model::AnimationLink& l : s.links) {
    j.BeginObject();
    j.String("skeleton", model::OgreName(l.skeleton));
    j.Float("scale", l.scale);
    j.EndObject();
  }
  j.EndArray();
  j.UInt("unknown_chunks", s.opaque_chunks.size());
  j.BeginArray("findings");
  for (const model::SkeletonFinding& f : findings) {
    j.BeginObject();
    j.String("severity", f.severity == model::Severity::kWarning ? "warning" : "note");
    j.String("part", f.part);
    j.String("message", f.message);
    j.EndObject();
  }
  j.EndArray();
  j.EndObject();
  return j.str();
}

namespace {

void JsonDeviation(JsonWriter& j, const char* key, const diff::BoneDeviation& d) {
  j.BeginObject(key);
  j.Double("value", d.value);
  j.String("bone", d.bone);
  j.Bool("binding", d.binding);
  j.String("animation", d.animation);
  j.Double("time", d.time);
  j.EndObject();
}

}  // namespace

std::string SkeletonDiffJson(const std::string& a, const std::string& b,
                             const diff::SkeletonDiffReport& r) {
  JsonWriter j;
  j.BeginObject();
  j.String("a", a);
  j.String("b", b);
  j.Bool("equivalent", r.equivalent);
  j.Double("tolerance", r.tolerance);
  j.Double("orientation_tolerance", r.orientation_tolerance);
  j.Double("scale_tolerance", r.scale_tolerance);
  j.Double("extent", r.extent);
  j.UInt("samples", r.samples);
  JsonDeviation(j, "position", r.position);
  JsonDeviation(j, "orientation", r.orientation);
  JsonDeviation(j, "scale", r.scale);
  JsonStructure(j, r.structure);
  j.EndObject();
  return j.str();
}

std::string RecordsJson(const std::string& path, const model::Asset& asset,
                        const records::AssetRecords& rec) {
  JsonWriter j;
  j.BeginObject();
  j.String("file", path);
  j.BeginArray("submeshes");
  for (const records::TriangleRecordSet& set : rec.submeshes) {
    j.BeginObject();
    j.UInt("submesh", set.submesh);
    j.String("material", asset.submeshes[set.submesh].material);
    if (!set.skip_reason.empty()) j.String("skipped", set.skip_reason);
    j.UInt("records", set.records.size());
    j.UInt("group1", set.group1.size());
    j.UInt("group2", set.group2.size());
    j.UInt("regions", set.regions.size());
    j.BeginArray("region_list");
    for (std::uint32_t r = 0; r < set.regions.size(); ++r) {
      j.BeginObject();
      j.UInt("id", r);
      j.BeginArray("records");
      for (std::uint32_t t : set.regions[r]) j.UInt("", t);
      j.EndArray();
      j.BeginArray("boundary_loops");
      for (const auto& loop : records::BoundaryLoops(set, r)) {
        j.BeginArray();
        for (std::uint32_t p : loop) {
          j.BeginArray();
          for (double c : rec.positions[p]) j.Double("", c);
          j.EndArray();
        }
        j.EndArray();
      }
      j.EndArray();
      j.EndObject();
    }
    j.EndArray();
    j.EndObject();
  }
  j.EndArray();
  j.EndObject();
  return j.str();
}

}  // namespace meshpress::pipeline
