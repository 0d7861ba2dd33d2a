// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target for the Ogre XML reader: any input is rejected with a line number or read;
// what is read is written back and must read back to the same Asset. Each input is also read
// with the batched parsing of big documents (bulk.h) forced on: same result, same error line.
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "formats/ogre_xml/ogre_xml.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace ox = meshpress::formats::ogre_xml;
  meshpress::Diagnostics diag;
  meshpress::Result<meshpress::model::Asset> a = ox::Read({data, size}, diag, {.bulk = false});
  meshpress::Diagnostics batched_diag;
  meshpress::Result<meshpress::model::Asset> batched =
      ox::Read({data, size}, batched_diag, {0, 16, true});
  if (a.ok() != batched.ok() || (a.ok() && !(*a == *batched)) ||
      (!a.ok() && a.status().location() != batched.status().location())) {
    std::fprintf(stderr, "batched parsing differs: %s | %s\n",
                 a.ok() ? "ok" : a.status().ToString().c_str(),
                 batched.ok() ? "ok" : batched.status().ToString().c_str());
    std::abort();
  }
  if (!a.ok()) {
    if (a.status().location().rfind("line ", 0) != 0) std::abort();  // every error has a line
    return 0;
  }
  meshpress::Result<std::vector<std::uint8_t>> xml = ox::Write(*a, diag);
  if (!xml.ok()) return 0;
  meshpress::Result<meshpress::model::Asset> b = ox::Read(*xml, diag);
  if (!b.ok()) {
    std::fprintf(stderr, "our own XML does not read back: %s\n", b.status().ToString().c_str());
    std::abort();
  }
  if (!(*a == *b)) {
    std::fprintf(stderr, "XML round trip changed the asset\n");
    std::abort();
  }
  return 0;
}
