// SPDX-License-Identifier: GPL-3.0-or-later
// Boxes and radii of positions.
#include "src/model/bounds.h"

#include "src/model/faces.h"
#include "src/model/vertex_format.h"

namespace meshpress::model {

void PositionBox::AddFloat(double x, double y, double z) {
  // (Floats held in doubles compare as they do as floats; the sum is a float's.)
  const float f[3] = {static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)};
  for (int k = 0; k < 3; ++k) {
    lo_[k] = std::min(lo_[k], static_cast<double>(f[k]));
    hi_[k] = std::max(hi_[k], static_cast<double>(f[k]));
  }
  radius2_ = std::max(radius2_, static_cast<double>(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]));
}

Bounds PositionBox::ToBounds() const {
  Bounds b;
  for (int k = 0; k < 3; ++k) {
    const bool number = lo_[k] <= hi_[k];
    b.min[k] = static_cast<float>(number ? lo_[k] : 0);
    b.max[k] = static_cast<float>(number ? hi_[k] : 0);
  }
  b.radius = arithmetic_ == BoundsArithmetic::kOgreFloat ? std::sqrt(static_cast<float>(radius2_))
                                                         : static_cast<float>(std::sqrt(radius2_));
  return b;
}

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
