// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target for the .3ds reader (default and salvage mode): any input is rejected with
// a location or read into a valid Asset; what is read is written back as .3ds, and that file
// must read back with the same triangles and no damage.
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "formats/max3ds/max3ds.h"

namespace {

namespace m3 = meshpress::formats::max3ds;

std::uint64_t Triangles(const meshpress::model::Asset& a) {
  return meshpress::model::ComputeStats(a).triangles;
}

void Check(const std::uint8_t* data, std::size_t size, bool salvage) {
  meshpress::Diagnostics diag;
  m3::ReadOptions o;
  o.salvage = salvage;
  meshpress::Result<meshpress::model::Asset> a = m3::Read({data, size}, diag, o);
  if (!a.ok()) {
    if (a.status().location().empty()) std::abort();  // every error must say where
    return;
  }
  for (const meshpress::model::SubMesh& sm : a->submeshes) {
    const meshpress::model::VertexData& vd = *sm.geometry;
    for (std::uint32_t i : sm.index.indices)
      if (i >= vd.vertex_count) std::abort();
    if (sm.smoothing_groups.size() * 3 != sm.index.indices.size()) std::abort();
  }
  if (salvage) return;  // the write check runs once, on the default read
  meshpress::Result<std::vector<std::uint8_t>> bytes = m3::Write(*a, {}, diag);
  if (!bytes.ok()) {
    if (Triangles(*a) != 0) {
      std::fprintf(stderr, "readable triangles not written: %s\n",
                   bytes.status().ToString().c_str());
      std::abort();
    }
    return;
  }
  meshpress::Diagnostics rdiag;
  meshpress::Result<meshpress::model::Asset> b = m3::Read(*bytes, rdiag);
  if (!b.ok()) {
    std::fprintf(stderr, "our own output does not read back: %s\n", b.status().ToString().c_str());
    std::abort();
  }
  if (Triangles(*b) != Triangles(*a) || rdiag.HasLoss()) {
    std::fprintf(stderr, "round trip changed the triangles or lost something\n");
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Check(data, size, false);
  Check(data, size, true);
  return 0;
}
