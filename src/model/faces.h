// SPDX-License-Identifier: GPL-3.0-or-later
// The triangles of a submesh, whatever its render operation: the one answer to "which faces".
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "src/model/asset.h"

namespace meshpress::model {

// Whether operation code `op` draws triangles (a list, a strip or a fan).
bool IsTriangleOperation(std::uint16_t op);

// The faces of `sm` as vertex triples of the geometry it addresses, in draw order: face k of
// a list is indices 3k..3k+2, of a strip k..k+2 with every odd face's first two swapped (so
// that all keep the strip's winding), of a fan 0, k+1, k+2. Without an index buffer the
// vertices are drawn in order. Empty for points, lines and unknown operations. A strip's
// stitching faces (two equal indices, zero area) and triples beyond the vertex count are
// returned as stored: callers that cannot use them filter them. Cost O(indices).
std::vector<std::array<std::uint32_t, 3>> Faces(const SubMesh& sm, const Asset& asset);

}  // namespace meshpress::model
