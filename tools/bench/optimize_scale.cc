// SPDX-License-Identifier: GPL-3.0-or-later
// One point of the optimizer's scale curve: builds the bogie-like sample at a scale, optimizes
// it in-process, prints "triangles seconds peak_rss_mb" (peak of the whole process, sample
// generation included). Run by optimize_scale.sh, one process per size.
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "samples/sample_meshes.h"
#include "src/merge/merge.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: optimize_scale SCALE\n");
    return 1;
  }
  meshpress::model::Asset a = meshpress::samples::BogiePart(std::atoi(argv[1]));
  meshpress::Diagnostics diag;
  auto t0 = std::chrono::steady_clock::now();
  auto r = meshpress::merge::Optimize(a, {}, diag);
  double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!r.ok()) return 3;
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  std::printf("%llu %llu %.3f %.0f\n", static_cast<unsigned long long>(r->triangles_before),
              static_cast<unsigned long long>(r->triangles_after), s,
              static_cast<double>(ru.ru_maxrss) / 1024.0);
  return 0;
}
