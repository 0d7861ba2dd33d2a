// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target for the material script reader: any input is rejected with a location or
// read into materials; imports of "self.material" open the input itself (a cycle, which must
// be an error) and of any other name a fixed small script. What is read is written back, and
// that script must read back and write again to the same text (the writer's fixed point).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "formats/ogre_material/ogre_material.h"

namespace {

namespace om = meshpress::formats::ogre_material;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::uint8_t> input(data, data + size);
  om::ScriptReadOptions options;
  options.open = [&](const std::string& name) -> meshpress::Result<std::vector<std::uint8_t>> {
    if (name == "self.material") return input;
    const std::string other =
        "abstract material Base { technique { pass { diffuse 1 0 0 texture_unit T { texture "
        "t.png scale 2 2 } } } }\nmaterial Other : Base {}\n";
    return std::vector<std::uint8_t>(other.begin(), other.end());
  };
  meshpress::Diagnostics diag;
  meshpress::Result<std::vector<meshpress::model::Material>> read =
      om::ReadScript(input, "self.material", diag, options);
  if (!read.ok()) {
    if (read.status().location().empty()) std::abort();  // every error must say where
    return 0;
  }
  meshpress::Result<std::string> text = om::WriteScript(*read);
  if (!text.ok()) return 0;  // a name the script language cannot hold (a quote...)
  const std::vector<std::uint8_t> bytes(text->begin(), text->end());
  meshpress::Diagnostics again;
  meshpress::Result<std::vector<meshpress::model::Material>> reread =
      om::ReadScript(bytes, "written.material", again);
  if (!reread.ok()) {
    std::fprintf(stderr, "our own script does not read: %s\n%s\n",
                 reread.status().ToString().c_str(), text->c_str());
    std::abort();
  }
  meshpress::Result<std::string> text2 = om::WriteScript(*reread);
  if (!text2.ok() || *text2 != *text) {
    std::fprintf(stderr, "written twice differently:\n%s\n----\n%s\n", text->c_str(),
                 text2.ok() ? text2->c_str() : text2.status().ToString().c_str());
    std::abort();
  }
  return 0;
}
