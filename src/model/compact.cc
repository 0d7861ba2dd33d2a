// SPDX-License-Identifier: GPL-3.0-or-later
// Vertex removal: the buffers are compacted in place, then each kind of reference is remapped.
#include "src/model/compact.h"

#include <cstring>
#include <utility>
#include <vector>

namespace meshpress::model {
namespace {

constexpr std::uint32_t kRemoved = 0xFFFFFFFFu;

// Moves the runs of kept vertices between the removed ones (ascending) down over them, in
// every buffer; the bytes after the last vertex follow the last run.
void CompactBuffers(VertexData& vd, const std::vector<std::uint32_t>& removed) {
  for (VertexBuffer& b : vd.buffers) {
    std::uint8_t* data = b.data.data();
    const std::size_t size = b.vertex_size;
    std::size_t to = removed[0] * size;
    for (std::size_t i = 0; i < removed.size(); ++i) {
      const std::size_t from = (std::size_t{removed[i]} + 1) * size;
      const std::size_t end = i + 1 < removed.size() ? removed[i + 1] * size : b.data.size();
      if (end > from) std::memmove(data + to, data + from, end - from);
      to += end - from;
    }
    b.data.resize(to);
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
  // New numbers, eight vertices at a time while all eight stay (most do; one at a time, this
  // pass made the optimizer of tudorhouse 1.5% slower).
  constexpr std::uint64_t kEightKept = 0x0101010101010101ull;
  std::vector<std::uint32_t> remap(old_count), removed;
  std::uint32_t kept = 0;
  for (std::uint32_t v = 0; v < old_count;) {
    std::uint64_t eight = 0;
    if (old_count - v >= 8) std::memcpy(&eight, keep.data() + v, 8);
    if (eight == kEightKept) {
      for (int k = 0; k < 8; ++k) remap[v++] = kept++;
    } else if (keep[v]) {
      remap[v++] = kept++;
    } else {
      remap[v] = kRemoved;
      removed.push_back(v++);
    }
  }
  if (removed.empty()) return out;
  out.removed = static_cast<std::uint32_t>(removed.size());
  CompactBuffers(vd, removed);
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
