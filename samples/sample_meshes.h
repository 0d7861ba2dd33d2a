// SPDX-License-Identifier: GPL-3.0-or-later
// Sample meshes made by our own code, for the quickstart, the tests and the benchmarks.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "model/asset.h"

namespace meshpress::samples {

// Collects triangles with position, normal and UV per corner for one material, and turns
// them into an Ogre-style submesh (FLOAT3 position, FLOAT3 normal, FLOAT2 UV in one buffer,
// 16- or 32-bit indices as needed). Corners with identical attributes share a vertex.
class MeshBuilder {
 public:
  struct Corner {
    std::array<float, 3> position;
    std::array<float, 3> normal;
    std::array<float, 2> uv;
    bool operator==(const Corner&) const = default;
  };
  void Triangle(const Corner& a, const Corner& b, const Corner& c);
  // Appends the collected triangles as a submesh of `asset` and starts a new one.
  void Finish(model::Asset& asset, const std::string& material);

 private:
  std::vector<Corner> vertices_;
  std::vector<std::uint32_t> indices_;
};

// Fills in bounds (box and radius from the positions) and a name table entry per submesh.
void FinishAsset(model::Asset& asset);

// A box of size sx x sy x sz whose every face is cut into an n x n grid of quads, two
// triangles each, as CAD exporters tessellate: 12 n^2 triangles on 6 planar faces.
model::Asset GridBox(float sx, float sy, float sz, int n);

}  // namespace meshpress::samples
