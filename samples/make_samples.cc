// SPDX-License-Identifier: GPL-3.0-or-later
// Writes the sample meshes into a folder: `make_samples OUTDIR`.
#include <cstdio>
#include <filesystem>
#include <string>

#include "base/file_io.h"
#include "formats/ogre_binary/ogre_binary.h"
#include "sample_meshes.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_samples OUTDIR\n");
    return 1;
  }
  std::filesystem::path dir = argv[1];
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  struct Sample {
    const char* file;
    meshpress::model::Asset asset;
  };
  Sample samples[] = {{"grid_box.mesh", meshpress::samples::GridBox(2, 1, 0.5f, 8)}};
  for (Sample& s : samples) {
    meshpress::Diagnostics diag;
    auto bytes = meshpress::formats::ogre_binary::Write(s.asset, {}, diag);
    meshpress::Status st =
        bytes.ok() ? meshpress::WriteFileAtomic((dir / s.file).string(), *bytes) : bytes.status();
    if (!st.ok()) {
      std::fprintf(stderr, "make_samples: %s: %s\n", s.file, st.ToString().c_str());
      return 4;
    }
    std::printf("%s\n", (dir / s.file).c_str());
  }
  return 0;
}
