// SPDX-License-Identifier: GPL-3.0-or-later
// Writes the sample meshes into a folder: `make_samples OUTDIR [--big]`; --big adds the
// bogie part at about 100k, 1M and 10M triangles for the scale benchmark.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "formats/ogre_binary/ogre_binary.h"
#include "samples/sample_meshes.h"
#include "src/base/file_io.h"

int main(int argc, char** argv) {
  bool big = argc == 3 && std::string(argv[2]) == "--big";
  if (argc != 2 && !big) {
    std::fprintf(stderr, "usage: make_samples OUTDIR [--big]\n");
    return 1;
  }
  std::filesystem::path dir = argv[1];
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  struct Sample {
    const char* file;
    meshpress::model::Asset asset;
  };
  namespace samples = meshpress::samples;
  std::vector<Sample> list;
  list.push_back({"grid_box.mesh", samples::GridBox(2, 1, 0.5f, 8)});
  list.push_back({"pyramid.mesh", samples::Pyramid()});
  list.push_back({"horseshoe.mesh", samples::Horseshoe()});
  list.push_back({"bogie.mesh", samples::BogiePart(1)});
  if (big) {
    list.push_back({"bogie_100k.mesh", samples::BogiePart(4)});
    list.push_back({"bogie_1m.mesh", samples::BogiePart(13)});
    list.push_back({"bogie_10m.mesh", samples::BogiePart(39)});
  }
  for (Sample& s : list) {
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
