// SPDX-License-Identifier: GPL-3.0-or-later
// Sample meshes made by our own code, for the quickstart, the tests and the benchmarks.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "src/model/asset.h"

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
  // Adds a triangle; O(1) expected per corner (a hash map finds equal corners).
  void Triangle(const Corner& a, const Corner& b, const Corner& c);
  // Adds the quad a b c d (counter-clockwise seen from the front) as two triangles.
  void Quad(const Corner& a, const Corner& b, const Corner& c, const Corner& d);
  // Appends the collected triangles as a submesh of `asset` and starts a new one.
  void Finish(model::Asset& asset, const std::string& material);

 private:
  struct CornerHash {
    std::size_t operator()(const Corner& c) const;
  };
  std::vector<Corner> vertices_;
  std::vector<std::uint32_t> indices_;
  std::unordered_map<Corner, std::uint32_t, CornerHash> index_of_;
};

// Fills in bounds (box and radius from the positions) and a name table entry per submesh.
void FinishAsset(model::Asset& asset);

// A box of size sx x sy x sz whose every face is cut into an n x n grid of quads, two
// triangles each, as CAD exporters tessellate: 12 n^2 triangles on 6 planar faces.
model::Asset GridBox(float sx, float sy, float sz, int n);

// The paper's rectangular pyramid: a 2 x 1 base and four sides, each face subdivided into
// n x n (base) or n^2 (sides) triangles on a dyadic lattice, planar UVs: 5 planar faces.
model::Asset Pyramid(int n = 4);

// Two separate horseshoe (U-shaped, concave) faces on one plane, each made of grid cells:
// the minimum is 6 triangles per face.
model::Asset Horseshoe();

// A CAD part in the spirit of the paper's bogie part: three steel plates with octagonal bolt
// holes, every face grid-subdivided as CAD exporters tessellate (hole rings fan into the
// grid, hole walls smooth-shaded). scale 1 gives about 6,600 triangles; the triangle count
// grows with scale^2 (scale 4: ~100k, 13: ~1M, 39: ~10M).
model::Asset BogiePart(int scale = 1);

}  // namespace meshpress::samples
