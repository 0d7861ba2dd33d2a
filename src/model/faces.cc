// SPDX-License-Identifier: GPL-3.0-or-later
// Faces of lists, strips and fans.
#include "src/model/faces.h"

#include <numeric>

namespace meshpress::model {

bool IsTriangleOperation(std::uint16_t op) {
  return op == kTriangleList || op == kTriangleStrip || op == kTriangleFan;
}

std::vector<std::array<std::uint32_t, 3>> Faces(const SubMesh& sm, const Asset& asset) {
  std::vector<std::array<std::uint32_t, 3>> out;
  const std::uint16_t op = sm.operation_or_default();
  if (!IsTriangleOperation(op)) return out;
  std::vector<std::uint32_t> drawn;  // the vertices in order, when there is no index buffer
  if (sm.index.indices.empty()) {
    if (const VertexData* vd = asset.GeometryOf(sm)) {
      drawn.resize(vd->vertex_count);
      std::iota(drawn.begin(), drawn.end(), 0u);
    }
  }
  const std::vector<std::uint32_t>& seq = sm.index.indices.empty() ? drawn : sm.index.indices;
  switch (op) {
    case kTriangleList:
      out.reserve(seq.size() / 3);
      for (std::size_t i = 0; i + 2 < seq.size(); i += 3)
        out.push_back({seq[i], seq[i + 1], seq[i + 2]});
      break;
    case kTriangleStrip:
      if (seq.size() > 2) out.reserve(seq.size() - 2);
      for (std::size_t i = 0; i + 2 < seq.size(); ++i) {
        if (i % 2 == 0)
          out.push_back({seq[i], seq[i + 1], seq[i + 2]});
        else
          out.push_back({seq[i + 1], seq[i], seq[i + 2]});
      }
      break;
    default:  // kTriangleFan
      if (seq.size() > 2) out.reserve(seq.size() - 2);
      for (std::size_t i = 1; i + 1 < seq.size(); ++i) out.push_back({seq[0], seq[i], seq[i + 1]});
      break;
  }
  return out;
}

}  // namespace meshpress::model
