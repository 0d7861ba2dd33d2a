// SPDX-License-Identifier: GPL-3.0-or-later
// Removing vertices from a geometry, with every reference to them remapped.
#pragma once

#include <cstdint>
#include <span>

#include "src/model/asset.h"

namespace meshpress::model {

// What RemoveVertices changed beyond the geometry and the references it remapped.
struct RemovedVertices {
  std::uint32_t removed = 0;
  // Derived data that could not follow and is gone: generated LOD levels (one used a removed
  // vertex) and edge lists (their vertex numbers describe the old geometry).
  bool lod_dropped = false;
  bool edge_lists_dropped = false;
};

// Removes the vertices of geometry `geometry` whose `keep` entry is 0 (the others keep their
// order) and remaps every reference to that geometry's vertices: the indices of the submeshes
// that address it, its bone assignments, pose offsets and morph keyframes (those of a removed
// vertex go), and the generated LOD index lists. A LOD list that uses a removed vertex drops
// the whole LOD, and edge lists (vertex numbers of the old geometry) are dropped: both are
// reported. Bytes of a vertex buffer beyond its vertices follow them as stored;
// references beyond the vertex count are kept as they are; extremes are points, not vertices,
// and are unchanged. Nothing changes when `keep` keeps every vertex.
// Preconditions: the geometry exists, its buffers hold every vertex, keep.size() is its
// vertex count, and no face uses a removed vertex. Cost O(vertices + references).
RemovedVertices RemoveVertices(Asset& asset, GeometryId geometry,
                               std::span<const std::uint8_t> keep);

}  // namespace meshpress::model
