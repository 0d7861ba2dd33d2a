// SPDX-License-Identifier: GPL-3.0-or-later
// The bone assignments of a mesh against its skeleton.
#include "src/model/bone_link.h"

#include <algorithm>
#include <unordered_set>

namespace meshpress::model {
namespace {

// One geometry's assignments: counts per vertex, handles not in `handles`.
void CheckGeometry(const std::vector<BoneAssignment>& assignments, const VertexData* geometry,
                   const std::unordered_set<std::uint16_t>& handles,
                   std::unordered_set<std::uint16_t>& unknown, BoneLinkCheck& out) {
  if (assignments.empty()) return;
  const std::uint32_t vertices = geometry ? geometry->vertex_count : 0;
  std::vector<std::uint32_t> per_vertex(vertices, 0);
  for (const BoneAssignment& a : assignments) {
    ++out.assignments;
    if (!handles.contains(a.bone)) {
      ++out.unknown_assignments;
      unknown.insert(a.bone);
    }
    if (a.vertex >= vertices) {
      ++out.assignments_past_vertices;
      continue;
    }
    ++per_vertex[a.vertex];
  }
  for (std::uint32_t n : per_vertex) {
    out.max_per_vertex = std::max<std::size_t>(out.max_per_vertex, n);
    out.vertices_over_four += n > 4;
    out.vertices_unassigned += n == 0;
  }
}

}  // namespace

BoneLinkCheck CheckBoneLink(const Asset& mesh, const Skeleton& skeleton) {
  std::unordered_set<std::uint16_t> handles;
  for (const Bone& b : skeleton.bones) handles.insert(b.handle);
  std::unordered_set<std::uint16_t> unknown;
  BoneLinkCheck out;
  CheckGeometry(mesh.shared_bone_assignments,
                mesh.shared_geometry ? &*mesh.shared_geometry : nullptr, handles, unknown, out);
  for (const SubMesh& sm : mesh.submeshes)
    if (!sm.use_shared_vertices)
      CheckGeometry(sm.bone_assignments, sm.geometry ? &*sm.geometry : nullptr, handles, unknown,
                    out);
  out.unknown_bones.assign(unknown.begin(), unknown.end());
  std::sort(out.unknown_bones.begin(), out.unknown_bones.end());
  return out;
}

}  // namespace meshpress::model
