// SPDX-License-Identifier: GPL-3.0-or-later
// Measures tinyxml2 alone on a document: the parse into its DOM, its time and peak memory,
// to show what share of `meshpress convert X.mesh.xml Y.mesh` the DOM takes.
#include <sys/resource.h>
#include <tinyxml2.h>

#include <chrono>
#include <cstdio>

#include "src/base/file_io.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: xml_parse_only FILE.xml\n");
    return 1;
  }
  auto file = meshpress::FileBytes::Open(argv[1]);
  if (!file.ok()) return 2;
  auto t0 = std::chrono::steady_clock::now();
  tinyxml2::XMLDocument doc(true, tinyxml2::PRESERVE_WHITESPACE);
  doc.Parse(reinterpret_cast<const char*>(file->bytes().data()), file->bytes().size());
  auto t1 = std::chrono::steady_clock::now();
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  std::printf("%.3f %ld\n", std::chrono::duration<double>(t1 - t0).count(), ru.ru_maxrss);
  return doc.ErrorID() == tinyxml2::XML_SUCCESS ? 0 : 3;
}
