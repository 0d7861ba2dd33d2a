// SPDX-License-Identifier: GPL-3.0-or-later
// Vertex removal: the buffers are compacted in place, then each kind of reference is remapped.
#include "src/model/compact.h"

#include <cstring>
#include <utility>
#include <vector>

namespace meshpress::model {
namespace {

constexpr std::uint32_t kRemoved = 0xFFFFFFFFu;

// Moves the kept vertices of every buffer down to their new numbers (remap[v] <= v).
void CompactBuffers(VertexData& vd, const std::vector<std::uint32_t>& remap, std::uint32_t kept) {
  for (VertexBuffer& b : vd.buffers) {
    std::uint8_t* data = b.data.data();
    const std::size_t size = b.vertex_size;
    // Runs of kept vertices move together.
    for (std::uint32_t v = 0; v < vd.vertex_count;) {
      if (remap[v] == kRemoved || remap[v] == v) {
        ++v;
        continue;
      }
      std::uint32_t end = v + 1;
      while (end < vd.vertex_count && remap[end] == remap[end - 1] + 1) ++end;
      std::memmove(data + std::size_t{remap[v]} * size, data + std::size_t{v} * size,
                   std::size_t{end - v} * size);
      v = end;
    }
    const std::size_t tail = b.data.size() - std::size_t{vd.vertex_count} * size;
    std::memmove(data + std::size_t{kept} * size, data + std::size_t{vd.vertex_count} * size, tail);
    b.data.resize(std::size_t{kept} * size + tail);
  }
}

// Renumbers the vertex field of each item, dropping the items of removed vertices.
template <class T, class Map>
void RemapOrErase(std::vector<T>& items, std::uint32_t T::*vertex, const Map& map) {
  std::size_t n = 0;
  for (T& item : items) {
    const std::uint32_t v = map(item.*vertex);
    if (v == kRemoved) continue;
    item.*vertex = v;
    items[n++] = std::move(item);
  }
  items.resize(n);
}

}  // namespace

RemovedVertices RemoveVertices(Asset& asset, GeometryId geometry,
                               std::span<const std::uint8_t> keep) {
  RemovedVertices out;
  VertexData& vd = *asset.Geometry(geometry);
  const std::uint32_t old_count = vd.vertex_count;
  std::vector<std::uint32_t> remap(old_count);
  std::uint32_t kept = 0;
  for (std::uint32_t v = 0; v < old_count; ++v) {  // (without a branch: keep is irregular)
    remap[v] = keep[v] ? kept : kRemoved;
    kept += keep[v] != 0;
  }
  if (kept == old_count) return out;
  out.removed = old_count - kept;
  CompactBuffers(vd, remap, kept);
  vd.vertex_count = kept;
  auto map = [&](std::uint32_t v) { return v < old_count ? remap[v] : v; };
  auto addresses = [&](std::size_t s) {
    return GeometryId::AddressedBy(asset.submeshes[s], s) == geometry;
  };

  for (std::size_t s = 0; s < asset.submeshes.size(); ++s)
    if (addresses(s))
      for (std::uint32_t& v : asset.submeshes[s].index.indices) v = map(v);
  std::vector<BoneAssignment>& bas = geometry.shared()
                                         ? asset.shared_bone_assignments
                                         : asset.submeshes[geometry.submesh()].bone_assignments;
  RemapOrErase(bas, &BoneAssignment::vertex, map);
  if (asset.poses)
    for (Pose& pose : *asset.poses)
      if (pose.geometry() == geometry) RemapOrErase(pose.vertices, &PoseVertex::index, map);
  if (asset.animations)
    for (Animation& anim : *asset.animations)
      for (AnimationTrack& track : anim.tracks) {
        if (track.geometry() != geometry || track.type != kMorphTrack) continue;
        for (Keyframe& kf : track.keyframes) {
          if (kf.kind != kMorphKeyframeChunk) continue;
          const std::size_t stride = kf.includes_normals.value_or(false) ? 6 : 3;
          if (kf.morph.size() != stride * old_count) continue;  // malformed: left as read
          std::vector<Float32> m;
          m.reserve(stride * kept);
          for (std::uint32_t v = 0; v < old_count; ++v)
            if (remap[v] != kRemoved)
              m.insert(m.end(), kf.morph.begin() + static_cast<std::ptrdiff_t>(stride * v),
                       kf.morph.begin() + static_cast<std::ptrdiff_t>(stride * (v + 1)));
          kf.morph = std::move(m);
        }
      }
  if (asset.lod) {
    for (LodLevel& level : asset.lod->levels) {
      if (level.manual) continue;
      for (std::size_t s = 0; s < level.submeshes.size() && s < asset.submeshes.size(); ++s) {
        if (!addresses(s)) continue;
        for (std::uint32_t& v : level.submeshes[s].buffer.indices) {
          v = map(v);
          out.lod_dropped = out.lod_dropped || v == kRemoved;
        }
      }
    }
    if (out.lod_dropped) asset.lod.reset();
  }
  if (asset.edge_lists) {
    asset.edge_lists.reset();
    out.edge_lists_dropped = true;
  }
  return out;
}

}  // namespace meshpress::model
