// SPDX-License-Identifier: GPL-3.0-or-later
// Pieces shared by the Ogre binary reader and writer: chunk order and vertex byte swapping.
#pragma once

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "src/model/asset.h"

namespace meshpress::formats::ogre_binary {

// In a child_order list, where an opaque (unknown) chunk stood. Ogre never uses id 0.
inline constexpr std::uint16_t kOpaqueMarker = 0;

// The chunk ids, with repeats, of what `asset`'s M_MESH holds, in the order Ogre writes them.
std::vector<std::uint16_t> CanonicalMeshOrder(const model::Asset& asset);
std::vector<std::uint16_t> CanonicalSubmeshOrder(const model::SubMesh& sm);
std::vector<std::uint16_t> CanonicalGeometryOrder(const model::VertexData& vd);

// The order to write: `stored` (a file's order) filtered to what still exists, then what is
// left of `canonical`, in canonical order. Both are multisets of ids.
std::vector<std::uint16_t> ResolveOrder(const std::vector<std::uint16_t>& stored,
                                        const std::vector<std::uint16_t>& canonical);

// Byte-swaps every vertex of `buffer` between file order and little-endian, each element
// component by its own size (ogre-mesh-format.md 4.5). Bytes claimed by an earlier element
// are not swapped again, so the operation is its own inverse even for overlapping elements.
// `data` holds whole vertices of `stride` bytes of the buffer bound at `bind_index`.
void SwapVertexBytes(const std::vector<model::VertexElement>& elements, std::uint16_t bind_index,
                     std::uint16_t stride, std::span<std::uint8_t> data);

// What the v1.30 reader derives when edge data lack isClosed / triStart / triCount.
bool DeriveEdgeListClosed(const model::EdgeListLod& lod);
// Start and count of the triangles of `vertex_set` (Ogre groups triangles by vertex set).
std::pair<std::uint32_t, std::uint32_t> DeriveEdgeGroupRange(const model::EdgeListLod& lod,
                                                             std::uint32_t vertex_set);

}  // namespace meshpress::formats::ogre_binary
