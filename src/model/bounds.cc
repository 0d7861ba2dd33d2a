// SPDX-License-Identifier: GPL-3.0-or-later
// Boxes and radii of positions.
#include "src/model/bounds.h"

#include "src/model/faces.h"
#include "src/model/vertex_format.h"

namespace meshpress::model {

PositionBox BoxOf(const Asset& asset, BoundsArithmetic arithmetic, BoundsPoints points) {
  PositionBox box(arithmetic);
  auto add = [&](const VertexData& vd, const VertexElement& pos, std::uint32_t v) {
    if (const std::uint8_t* p = vd.ElementBytes(pos, v)) {
      const std::array<double, 4> d = DecodeElement(pos.type, p);
      box.Add(d[0], d[1], d[2]);
    }
  };
  if (points == BoundsPoints::kAllVertices) {
    auto all = [&](const VertexData& vd) {
      if (const VertexElement* pos = vd.FindElement(kPosition))
        for (std::uint32_t v = 0; v < vd.vertex_count; ++v) add(vd, *pos, v);
    };
    if (asset.shared_geometry) all(*asset.shared_geometry);
    for (const SubMesh& sm : asset.submeshes)
      if (sm.geometry) all(*sm.geometry);
    return box;
  }
  for (const SubMesh& sm : asset.submeshes) {
    const VertexData* vd = asset.GeometryOf(sm);
    const VertexElement* pos = vd ? vd->FindElement(kPosition) : nullptr;
    if (pos == nullptr) continue;
    for (const std::array<std::uint32_t, 3>& face : Faces(sm, asset))
      for (std::uint32_t v : face) add(*vd, *pos, v);
  }
  return box;
}

std::optional<Bounds> ComputeBounds(const Asset& asset, BoundsArithmetic arithmetic) {
  const PositionBox box = BoxOf(asset, arithmetic);
  if (box.count() == 0) return std::nullopt;
  return box.ToBounds();
}

}  // namespace meshpress::model
