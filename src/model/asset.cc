// SPDX-License-Identifier: GPL-3.0-or-later
// Accessors and statistics of the Asset.
#include "src/model/asset.h"

#include <utility>

#include "src/model/vertex_format.h"

namespace meshpress::model {

const VertexBuffer* VertexData::FindBuffer(std::uint16_t bind_index) const {
  for (const VertexBuffer& b : buffers)
    if (b.bind_index == bind_index) return &b;
  return nullptr;
}

VertexBuffer* VertexData::FindBuffer(std::uint16_t bind_index) {
  for (VertexBuffer& b : buffers)
    if (b.bind_index == bind_index) return &b;
  return nullptr;
}

const VertexElement* VertexData::FindElement(std::uint16_t semantic, std::uint16_t index) const {
  for (const VertexElement& e : elements)
    if (e.semantic == semantic && e.index == index) return &e;
  return nullptr;
}

const std::uint8_t* VertexData::ElementBytes(const VertexElement& e, std::uint32_t v) const {
  const VertexBuffer* b = FindBuffer(e.source);
  if (b == nullptr || v >= vertex_count) return nullptr;
  std::size_t at = static_cast<std::size_t>(v) * b->vertex_size + e.offset;
  if (at + TypeInfo(e.type).size > b->data.size()) return nullptr;
  return b->data.data() + at;
}

std::uint8_t* VertexData::ElementBytes(const VertexElement& e, std::uint32_t v) {
  return const_cast<std::uint8_t*>(std::as_const(*this).ElementBytes(e, v));
}

const VertexData* Asset::TargetGeometry(std::uint16_t target) const {
  if (target == 0) return shared_geometry ? &*shared_geometry : nullptr;
  if (target > submeshes.size()) return nullptr;
  const SubMesh& sm = submeshes[target - 1u];
  return sm.geometry ? &*sm.geometry : nullptr;
}

std::uint64_t TriangleCount(const SubMesh& sm, const Asset& asset) {
  std::uint64_t n = sm.index.indices.size();
  if (n == 0) {
    const VertexData* g = asset.GeometryOf(sm);
    n = g ? g->vertex_count : 0;
  }
  switch (sm.operation_or_default()) {
    case kTriangleList:
      return n / 3;
    case kTriangleStrip:
    case kTriangleFan:
      return n >= 3 ? n - 2 : 0;
    default:
      return 0;
  }
}

AssetStats ComputeStats(const Asset& asset) {
  AssetStats s;
  if (asset.shared_geometry) s.vertices += asset.shared_geometry->vertex_count;
  for (const SubMesh& sm : asset.submeshes) {
    s.triangles += TriangleCount(sm, asset);
    if (sm.geometry) s.vertices += sm.geometry->vertex_count;
  }
  return s;
}

std::string OperationName(std::uint16_t op) {
  switch (op) {
    case kPointList:
      return "point_list";
    case kLineList:
      return "line_list";
    case kLineStrip:
      return "line_strip";
    case kTriangleList:
      return "triangle_list";
    case kTriangleStrip:
      return "triangle_strip";
    case kTriangleFan:
      return "triangle_fan";
    case 0x42:
      return "line_list_adj";
    case 0x43:
      return "line_strip_adj";
    case 0x44:
      return "triangle_list_adj";
    case 0x45:
      return "triangle_strip_adj";
    default:
      if (op >= 7 && op <= 38) return "patch_" + std::to_string(op - 6) + "_control_point";
      return "unknown(" + std::to_string(op) + ")";
  }
}

}  // namespace meshpress::model
