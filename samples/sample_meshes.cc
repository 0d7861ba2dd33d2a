// SPDX-License-Identifier: GPL-3.0-or-later
// Builders of the sample meshes.
#include "sample_meshes.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>

#include "model/vertex_format.h"

namespace meshpress::samples {

void MeshBuilder::Triangle(const Corner& a, const Corner& b, const Corner& c) {
  for (const Corner* corner : {&a, &b, &c}) {
    auto it = std::find(vertices_.begin(), vertices_.end(), *corner);
    if (it == vertices_.end()) {
      indices_.push_back(static_cast<std::uint32_t>(vertices_.size()));
      vertices_.push_back(*corner);
    } else {
      indices_.push_back(static_cast<std::uint32_t>(it - vertices_.begin()));
    }
  }
}

void MeshBuilder::Finish(model::Asset& asset, const std::string& material) {
  model::SubMesh& sm = asset.submeshes.emplace_back();
  sm.material = material;
  sm.operation = model::kTriangleList;
  sm.index.is_32bit = vertices_.size() > 0xFFFF;
  sm.index.indices = std::move(indices_);
  model::VertexData& vd = sm.geometry.emplace();
  vd.vertex_count = static_cast<std::uint32_t>(vertices_.size());
  vd.elements = {{0, model::kFloat3, model::kPosition, 0, 0},
                 {0, model::kFloat3, model::kNormal, 12, 0},
                 {0, model::kFloat2, model::kTexCoord, 24, 0}};
  model::VertexBuffer& b = vd.buffers.emplace_back();
  b.bind_index = 0;
  b.vertex_size = 32;
  b.data.resize(vertices_.size() * 32);
  for (std::size_t i = 0; i < vertices_.size(); ++i) {
    std::uint8_t* p = b.data.data() + i * 32;
    std::memcpy(p, vertices_[i].position.data(), 12);
    std::memcpy(p + 12, vertices_[i].normal.data(), 12);
    std::memcpy(p + 24, vertices_[i].uv.data(), 8);
  }
  vertices_.clear();
  indices_.clear();
}

void FinishAsset(model::Asset& asset) {
  float lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  double radius = 0;
  for (const model::SubMesh& sm : asset.submeshes) {
    const model::VertexData* vd = asset.GeometryOf(sm);
    const model::VertexElement* pos = vd ? vd->FindElement(model::kPosition) : nullptr;
    if (pos == nullptr) continue;
    for (std::uint32_t v = 0; v < vd->vertex_count; ++v) {
      std::array<double, 4> p = model::DecodeElement(pos->type, vd->ElementBytes(*pos, v));
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], static_cast<float>(p[k]));
        hi[k] = std::max(hi[k], static_cast<float>(p[k]));
      }
      radius = std::max(radius, std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]));
    }
  }
  model::Bounds& b = asset.bounds.emplace();
  for (int k = 0; k < 3; ++k) {
    b.min[k] = lo[k];
    b.max[k] = hi[k];
  }
  b.radius = static_cast<float>(radius);
  auto& names = asset.submesh_names.emplace();
  for (std::size_t i = 0; i < asset.submeshes.size(); ++i)
    names.push_back({static_cast<std::uint16_t>(i), "part" + std::to_string(i)});
}

model::Asset GridBox(float sx, float sy, float sz, int n) {
  model::Asset asset;
  MeshBuilder mb;
  const float half[3] = {sx / 2, sy / 2, sz / 2};
  // Each face: normal axis, sign, and the two in-plane axes (u, v) ordered so that u x v
  // points along the outward normal.
  struct Face {
    int axis;
    float sign;
    int u, v;
  };
  const Face faces[6] = {{0, 1, 1, 2},  {0, -1, 2, 1}, {1, 1, 2, 0},
                         {1, -1, 0, 2}, {2, 1, 0, 1},  {2, -1, 1, 0}};
  for (const Face& f : faces) {
    auto corner = [&](int i, int j) {
      MeshBuilder::Corner c{};
      float s = static_cast<float>(i) / static_cast<float>(n);
      float t = static_cast<float>(j) / static_cast<float>(n);
      c.position[f.axis] = f.sign * half[f.axis];
      c.position[f.u] = -half[f.u] + s * 2 * half[f.u];
      c.position[f.v] = -half[f.v] + t * 2 * half[f.v];
      c.normal[f.axis] = f.sign;
      c.uv = {s, 1 - t};
      return c;
    };
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        mb.Triangle(corner(i, j), corner(i + 1, j), corner(i + 1, j + 1));
        mb.Triangle(corner(i, j), corner(i + 1, j + 1), corner(i, j + 1));
      }
  }
  mb.Finish(asset, "GridBox/Grey");
  FinishAsset(asset);
  return asset;
}

}  // namespace meshpress::samples
