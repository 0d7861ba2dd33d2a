// SPDX-License-Identifier: GPL-3.0-or-later
// The triangles of an Asset as plain geometry for comparison: positions in double and the
// attributes a viewer interpolates (first UV set, normal, diffuse colour) per corner.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "src/model/asset.h"

namespace meshpress::diff {

using Vec3 = std::array<double, 3>;

struct SurfaceTriangle {
  std::array<Vec3, 3> p;
  std::uint32_t submesh = 0;
  std::uint32_t index = 0;                // triangle number within its submesh
  std::array<std::uint32_t, 3> vertex{};  // vertex indices in the submesh's geometry
};

struct SubmeshInfo {
  std::string material;
  bool has_uv = false, has_normal = false, has_colour = false;
  // Decoded attributes per vertex of the submesh's geometry (empty when absent); triangles
  // refer to them through SurfaceTriangle::vertex.
  std::vector<std::array<double, 2>> uv;
  std::vector<Vec3> normal;
  std::vector<std::array<double, 4>> colour;
  double area = 0;
  std::uint64_t triangles = 0;
};

struct Surface {
  std::vector<SurfaceTriangle> triangles;  // every triangle of every triangle list/strip/fan
  std::vector<SubmeshInfo> submeshes;      // one per submesh of the asset, in order
  Vec3 min{}, max{};                       // box of the triangles' corners
  double area = 0;
  // Signed volume when every edge (on exact positions) has exactly two triangles that use
  // it in opposite directions; otherwise absent.
  bool closed = false;
  double volume = 0;
  std::uint64_t open_edges = 0;  // edges with one triangle
  double diagonal() const;
};

// Builds the surface. Degenerate index references (beyond the vertex count) are skipped;
// point and line submeshes contribute no triangles.
Surface BuildSurface(const model::Asset& asset);

double TriangleArea(const SurfaceTriangle& t);

}  // namespace meshpress::diff
