// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target for the Ogre binary reader: any input is rejected cleanly or read; what is
// read is written back and must read back to the same Asset.
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "formats/ogre_binary/ogre_binary.h"
#include "formats/ogre_binary/versions.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace ob = meshpress::formats::ogre_binary;
  meshpress::Diagnostics diag;
  meshpress::Result<meshpress::model::Asset> a = ob::Read({data, size}, diag);
  if (!a.ok()) {
    if (a.status().location().empty()) std::abort();  // every error must say where
    return 0;
  }
  const ob::VersionTraits* v = ob::FindVersionByHeader(a->source.version);
  if (v == nullptr || !v->writable) return 0;
  meshpress::Result<std::vector<std::uint8_t>> bytes = ob::Write(*a, {}, diag);
  if (!bytes.ok()) return 0;  // inconsistent but readable input (e.g. a name ending in CR)
  meshpress::Result<meshpress::model::Asset> b = ob::Read(*bytes, diag);
  if (!b.ok()) {
    std::fprintf(stderr, "our own output does not read back: %s\n", b.status().ToString().c_str());
    std::abort();
  }
  if (!(*a == *b)) {
    std::fprintf(stderr, "round trip changed the asset\n");
    std::abort();
  }
  return 0;
}
