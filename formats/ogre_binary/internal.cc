// SPDX-License-Identifier: GPL-3.0-or-later
// Chunk order and vertex byte swapping shared by reader and writer.
#include "formats/ogre_binary/internal.h"

#include <map>

#include "formats/ogre_binary/chunk_ids.h"
#include "src/base/byte_io.h"
#include "src/model/vertex_format.h"

namespace meshpress::formats::ogre_binary {

std::vector<std::uint16_t> CanonicalMeshOrder(const model::Asset& a) {
  std::vector<std::uint16_t> order;
  if (a.shared_geometry) order.push_back(M_GEOMETRY);
  order.insert(order.end(), a.submeshes.size(), M_SUBMESH);
  if (a.skeleton) order.push_back(M_MESH_SKELETON_LINK);
  order.insert(order.end(), a.shared_bone_assignments.size(), M_MESH_BONE_ASSIGNMENT);
  if (a.lod) order.push_back(M_MESH_LOD_LEVEL);
  if (a.bounds) order.push_back(M_MESH_BOUNDS);
  if (a.submesh_names) order.push_back(M_SUBMESH_NAME_TABLE);
  if (a.edge_lists) order.push_back(M_EDGE_LISTS);
  if (a.poses) order.push_back(M_POSES);
  if (a.animations) order.push_back(M_ANIMATIONS);
  order.insert(order.end(), a.extremes.size(), M_TABLE_EXTREMES);
  order.insert(order.end(), a.opaque_chunks.size(), kOpaqueMarker);
  return order;
}

std::vector<std::uint16_t> CanonicalSubmeshOrder(const model::SubMesh& sm) {
  std::vector<std::uint16_t> order(sm.texture_aliases.size(), M_SUBMESH_TEXTURE_ALIAS);
  if (sm.operation) order.push_back(M_SUBMESH_OPERATION);
  order.insert(order.end(), sm.bone_assignments.size(), M_SUBMESH_BONE_ASSIGNMENT);
  return order;
}

std::vector<std::uint16_t> CanonicalGeometryOrder(const model::VertexData& vd) {
  // Ogre writes the declaration first; a geometry without elements may have none at all, and
  // then writing an empty one would add a chunk the file did not have.
  std::vector<std::uint16_t> order;
  if (!vd.elements.empty()) order.push_back(M_GEOMETRY_VERTEX_DECLARATION);
  order.insert(order.end(), vd.buffers.size(), M_GEOMETRY_VERTEX_BUFFER);
  return order;
}

std::vector<std::uint16_t> ResolveOrder(const std::vector<std::uint16_t>& stored,
                                        const std::vector<std::uint16_t>& canonical) {
  std::map<std::uint16_t, std::size_t> left;
  for (std::uint16_t id : canonical) ++left[id];
  std::vector<std::uint16_t> out;
  out.reserve(canonical.size());
  for (std::uint16_t id : stored) {
    auto it = left.find(id);
    if (it == left.end() || it->second == 0) continue;
    --it->second;
    out.push_back(id);
  }
  // What the stored order did not place goes after it, in canonical order: the last ones of
  // each kind are the ones not placed.
  std::map<std::uint16_t, std::size_t> seen;
  std::map<std::uint16_t, std::size_t> total;
  for (std::uint16_t id : canonical) ++total[id];
  for (std::uint16_t id : canonical) {
    std::size_t k = seen[id]++;
    if (k >= total[id] - left[id]) out.push_back(id);
  }
  return out;
}

void SwapVertexBytes(const std::vector<model::VertexElement>& elements, std::uint16_t bind_index,
                     std::uint16_t stride, std::span<std::uint8_t> data) {
  if (stride == 0) return;
  struct Piece {
    std::uint16_t offset;
    std::uint8_t unit;
  };
  std::vector<Piece> plan;
  std::vector<bool> claimed(stride, false);
  for (const model::VertexElement& e : elements) {
    if (e.source != bind_index) continue;
    const model::VertexTypeInfo& info = model::TypeInfo(e.type);
    if (info.swap_unit < 2) continue;
    for (std::size_t off = e.offset; off + info.swap_unit <= std::size_t{e.offset} + info.size;
         off += info.swap_unit) {
      if (off + info.swap_unit > stride) break;
      bool free = true;
      for (std::size_t i = off; i < off + info.swap_unit; ++i) free = free && !claimed[i];
      if (!free) continue;
      for (std::size_t i = off; i < off + info.swap_unit; ++i) claimed[i] = true;
      plan.push_back({static_cast<std::uint16_t>(off), info.swap_unit});
    }
  }
  if (plan.empty()) return;
  const std::size_t count = data.size() / stride;
  std::uint8_t* p = data.data();
  for (std::size_t v = 0; v < count; ++v, p += stride)
    for (const Piece& piece : plan) ReverseBytes(p + piece.offset, piece.unit);
}

bool DeriveEdgeListClosed(const model::EdgeListLod& lod) {
  for (const model::EdgeGroup& g : lod.groups)
    for (const model::Edge& e : g.edges)
      if (e.degenerate) return false;
  return true;
}

std::pair<std::uint32_t, std::uint32_t> DeriveEdgeGroupRange(const model::EdgeListLod& lod,
                                                             std::uint32_t vertex_set) {
  // Ogre's v1.30 reader sorts triangles by vertex set; files written by Ogre already are.
  std::uint32_t start = 0;
  std::uint32_t count = 0;
  bool found = false;
  for (std::uint32_t i = 0; i < lod.triangles.size(); ++i) {
    if (lod.triangles[i].vertex_set == vertex_set) {
      if (!found) start = i;
      found = true;
      ++count;
    }
  }
  return {start, count};
}

}  // namespace meshpress::formats::ogre_binary
