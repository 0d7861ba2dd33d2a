// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target for the .glb and .drc readers (Draco's decoders underneath): any input is
// rejected or read, never a crash; what is read has in-range indices.
#include <cstdint>
#include <cstdlib>

#include "formats/drc/drc.h"
#include "formats/gltf/gltf.h"

namespace {

void Check(const meshpress::Result<meshpress::model::Asset>& a) {
  if (!a.ok()) return;
  for (const meshpress::model::SubMesh& sm : a->submeshes) {
    const meshpress::model::VertexData* g = a->GeometryOf(sm);
    if (g == nullptr) std::abort();
    for (std::uint32_t i : sm.index.indices)
      if (i >= g->vertex_count) std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  meshpress::Diagnostics diag;
  // The first byte picks the reader, so one corpus feeds both.
  if (size == 0) return 0;
  if (data[0] == 'D')
    Check(meshpress::formats::drc::Read({data, size}, diag));
  else
    Check(meshpress::formats::gltf::Read({data, size}, diag));
  return 0;
}
