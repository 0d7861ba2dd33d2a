// SPDX-License-Identifier: GPL-3.0-or-later
// Implementation of the Asset test helpers.
#include "tests/asset_testing.h"

namespace meshpress::testing {

namespace {

template <typename T>
std::string VectorDifference(const std::string& name, const std::vector<T>& a,
                             const std::vector<T>& b) {
  if (a.size() != b.size())
    return name + " count " + std::to_string(a.size()) + " vs " + std::to_string(b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!(a[i] == b[i])) return name + "[" + std::to_string(i) + "]";
  return "";
}

std::string GeometryDifference(const std::string& name, const model::VertexData& a,
                               const model::VertexData& b) {
  if (a.vertex_count != b.vertex_count) return name + ".vertex_count";
  std::string d = VectorDifference(name + ".elements", a.elements, b.elements);
  if (!d.empty()) return d;
  d = VectorDifference(name + ".buffers", a.buffers, b.buffers);
  if (!d.empty()) return d;
  if (a.child_order != b.child_order) return name + ".child_order";
  return "";
}

}  // namespace

std::string AssetDifference(const model::Asset& a, const model::Asset& b) {
  if (a == b) return "";
  if (!(a.source == b.source))
    return "source (" + a.source.version + " vs " + b.source.version + ")";
  if (a.skeletally_animated != b.skeletally_animated) return "skeletally_animated";
  if (a.shared_geometry.has_value() != b.shared_geometry.has_value())
    return "shared_geometry presence";
  if (a.shared_geometry) {
    std::string d = GeometryDifference("shared_geometry", *a.shared_geometry, *b.shared_geometry);
    if (!d.empty()) return d;
  }
  if (a.submeshes.size() != b.submeshes.size()) return "submesh count";
  for (std::size_t i = 0; i < a.submeshes.size(); ++i) {
    const model::SubMesh& x = a.submeshes[i];
    const model::SubMesh& y = b.submeshes[i];
    std::string n = "submeshes[" + std::to_string(i) + "]";
    if (x.material != y.material) return n + ".material";
    if (x.use_shared_vertices != y.use_shared_vertices) return n + ".use_shared_vertices";
    if (!(x.index == y.index)) return n + ".index";
    if (x.geometry.has_value() != y.geometry.has_value()) return n + ".geometry presence";
    if (x.geometry) {
      std::string d = GeometryDifference(n + ".geometry", *x.geometry, *y.geometry);
      if (!d.empty()) return d;
    }
    if (x.operation != y.operation) return n + ".operation";
    std::string d =
        VectorDifference(n + ".bone_assignments", x.bone_assignments, y.bone_assignments);
    if (!d.empty()) return d;
    if (!(x.texture_aliases == y.texture_aliases)) return n + ".texture_aliases";
    if (x.child_order != y.child_order) return n + ".child_order";
  }
  if (a.skeleton != b.skeleton) return "skeleton";
  if (!(a.shared_bone_assignments == b.shared_bone_assignments)) return "shared_bone_assignments";
  if (!(a.lod == b.lod)) return "lod";
  if (!(a.bounds == b.bounds)) return "bounds";
  if (!(a.submesh_names == b.submesh_names)) return "submesh_names";
  if (!(a.edge_lists == b.edge_lists)) {
    if (!a.edge_lists || !b.edge_lists) return "edge_lists presence";
    return VectorDifference("edge_lists", *a.edge_lists, *b.edge_lists);
  }
  if (!(a.poses == b.poses)) {
    if (!a.poses || !b.poses) return "poses presence";
    return VectorDifference("poses", *a.poses, *b.poses);
  }
  if (!(a.animations == b.animations)) return "animations";
  if (!(a.extremes == b.extremes)) return "extremes";
  if (!(a.opaque_chunks == b.opaque_chunks)) return "opaque_chunks";
  if (a.trailing_bytes != b.trailing_bytes) return "trailing_bytes";
  if (a.child_order != b.child_order) return "child_order";
  return "other fields";
}

std::set<std::string> NamedParts(const Diagnostics& diag) {
  std::set<std::string> parts;
  for (const Warning& w : diag.warnings())
    if (w.loss) parts.insert(w.part);
  return parts;
}

void ForgetNamedParts(const std::set<std::string>& parts, model::Asset& a, model::Asset& b) {
  a.source = b.source;
  auto named = [&](const char* p) { return parts.count(p) > 0; };
  if (named("lod")) a.lod.reset();
  if (a.lod && b.lod) {
    if (named("lod_strategy")) a.lod->strategy = b.lod->strategy;
    if (named("lod_values"))
      for (std::size_t i = 0; i < a.lod->levels.size() && i < b.lod->levels.size(); ++i)
        a.lod->levels[i].value = b.lod->levels[i].value;
  }
  if (named("pose_normals") && a.poses) {
    for (model::Pose& p : *a.poses) {
      if (!p.includes_normals.value_or(false)) continue;
      p.includes_normals = false;
      for (model::PoseVertex& v : p.vertices) v.normal[0] = v.normal[1] = v.normal[2] = 0.0f;
    }
  }
  if (named("morph_normals") && a.animations) {
    for (model::Animation& anim : *a.animations)
      for (model::AnimationTrack& t : anim.tracks)
        for (model::Keyframe& k : t.keyframes) {
          if (!k.includes_normals.value_or(false)) continue;
          std::vector<Float32> positions;
          for (std::size_t i = 0; i + 5 < k.morph.size(); i += 6)
            positions.insert(positions.end(), k.morph.begin() + static_cast<long>(i),
                             k.morph.begin() + static_cast<long>(i + 3));
          k.morph = std::move(positions);
          k.includes_normals = false;
        }
  }
  if (named("edge_lists") && a.edge_lists && b.edge_lists &&
      a.edge_lists->size() == b.edge_lists->size()) {
    for (std::size_t i = 0; i < a.edge_lists->size(); ++i) {
      model::EdgeListLod& x = (*a.edge_lists)[i];
      const model::EdgeListLod& y = (*b.edge_lists)[i];
      x.is_closed = y.is_closed;
      for (std::size_t g = 0; g < x.groups.size() && g < y.groups.size(); ++g) {
        x.groups[g].tri_start = y.groups[g].tri_start;
        x.groups[g].tri_count = y.groups[g].tri_count;
      }
    }
  }
}

}  // namespace meshpress::testing
