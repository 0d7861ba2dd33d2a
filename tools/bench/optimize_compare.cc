// SPDX-License-Identifier: GPL-3.0-or-later
// meshpress optimize against meshopt_simplify (target error 1e-6) on the same meshes, in the
// same process: triangles after, in-process seconds, and the largest distance each result is
// from its input, measured the same way for both (meshpress diff's symmetric Hausdorff
// distance, relative to the diagonal). Optionally writes each input as OBJ for Blender
// (tools/bench/blender_dissolve.py). Markdown on stdout.
//   optimize_compare [--obj DIR] [--runs N] [--ours-only] MESH...
// In-process milliseconds: median of N runs, default 5, the tools alternating; meshpress with
// one thread per core and with one. --ours-only: meshpress alone (one thread per core), for
// profilers and counters.
#include <meshoptimizer.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "formats/registry.h"
#include "src/base/file_io.h"
#include "src/diff/diff.h"
#include "src/merge/merge.h"
#include "src/model/vertex_format.h"

namespace {

using namespace meshpress;
using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// meshopt_simplify on every triangle-list submesh; positions of the submesh's geometry.
double SimplifyAll(model::Asset& a, std::uint64_t& triangles_after) {
  double total = 0;
  triangles_after = 0;
  for (model::SubMesh& sm : a.submeshes) {
    const model::VertexData* g = a.GeometryOf(sm);
    if (g == nullptr || sm.operation_or_default() != model::kTriangleList ||
        sm.index.indices.empty()) {
      triangles_after += model::TriangleCount(sm, a);
      continue;
    }
    const model::VertexElement* pos = g->FindElement(model::kPosition);
    std::vector<float> p(std::size_t{g->vertex_count} * 3);
    for (std::uint32_t v = 0; v < g->vertex_count; ++v) {
      auto d = model::DecodeElement(pos->type, g->ElementBytes(*pos, v));
      for (int k = 0; k < 3; ++k) p[3 * v + k] = static_cast<float>(d[k]);
    }
    std::vector<unsigned int> out(sm.index.indices.size());
    auto t0 = Clock::now();
    float error = 0;
    std::size_t n = meshopt_simplify(out.data(), sm.index.indices.data(), sm.index.indices.size(),
                                     p.data(), g->vertex_count, 12, 0, 1e-6f, 0, &error);
    total += Seconds(t0);
    out.resize(n);
    sm.index.indices.assign(out.begin(), out.end());
    triangles_after += n / 3;
  }
  return total;
}

void WriteObj(const model::Asset& a, const std::string& path) {
  std::ofstream o(path);
  std::size_t base = 1;
  for (const model::SubMesh& sm : a.submeshes) {
    const model::VertexData* g = a.GeometryOf(sm);
    if (g == nullptr || sm.operation_or_default() != model::kTriangleList) continue;
    const model::VertexElement* pos = g->FindElement(model::kPosition);
    for (std::uint32_t v = 0; v < g->vertex_count; ++v) {
      auto d = model::DecodeElement(pos->type, g->ElementBytes(*pos, v));
      char buf[128];
      std::snprintf(buf, sizeof buf, "v %.9g %.9g %.9g\n", d[0], d[1], d[2]);
      o << buf;
    }
    for (std::size_t i = 0; i + 2 < sm.index.indices.size(); i += 3)
      o << "f " << base + sm.index.indices[i] << ' ' << base + sm.index.indices[i + 1] << ' '
        << base + sm.index.indices[i + 2] << '\n';
    base += g->vertex_count;
  }
}

// Positions and faces of an OBJ (fan-triangulated polygons) as a one-submesh asset.
model::Asset ReadObj(const std::string& path) {
  model::Asset a;
  model::SubMesh& sm = a.submeshes.emplace_back();
  sm.material = "obj";
  sm.operation = model::kTriangleList;
  sm.index.is_32bit = true;
  model::VertexData& g = sm.geometry.emplace();
  g.elements = {{0, model::kFloat3, model::kPosition, 0, 0}};
  model::VertexBuffer& b = g.buffers.emplace_back();
  b.vertex_size = 12;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("v ", 0) == 0) {
      float p[3] = {0, 0, 0};
      std::sscanf(line.c_str() + 2, "%f %f %f", &p[0], &p[1], &p[2]);
      b.data.insert(b.data.end(), reinterpret_cast<std::uint8_t*>(p),
                    reinterpret_cast<std::uint8_t*>(p) + 12);
    } else if (line.rfind("f ", 0) == 0) {
      std::vector<std::uint32_t> f;
      const char* s = line.c_str() + 2;
      while (*s) {
        while (*s == ' ') ++s;
        if (!*s) break;
        f.push_back(static_cast<std::uint32_t>(std::strtoul(s, nullptr, 10) - 1));
        while (*s && *s != ' ') ++s;
      }
      for (std::size_t i = 1; i + 1 < f.size(); ++i)
        sm.index.indices.insert(sm.index.indices.end(), {f[0], f[i], f[i + 1]});
    }
  }
  g.vertex_count = static_cast<std::uint32_t>(b.data.size() / 12);
  return a;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 4 && std::strcmp(argv[1], "--obj-distance") == 0) {
    model::Asset a = ReadObj(argv[2]), b = ReadObj(argv[3]);
    diff::DiffReport d = diff::Diff(a, b, {});
    std::printf("%.3g\n", d.hausdorff / d.diagonal);
    return 0;
  }
  std::string obj_dir;
  int runs = 5;
  bool ours_only = false;  // meshpress alone, one thread per core (for profilers and counters)
  std::vector<std::string> inputs;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--obj") == 0 && i + 1 < argc) {
      obj_dir = argv[++i];
    } else if (std::strcmp(argv[i], "--ours-only") == 0) {
      ours_only = true;
    } else if (std::strcmp(argv[i], "--runs") == 0 && i + 1 < argc) {
      runs = std::max(1, std::atoi(argv[++i]));
    } else {
      inputs.push_back(argv[i]);
    }
  }
  std::printf(
      "| mesh | triangles | meshpress after | meshpress ms | meshpress ms, 1 thread | "
      "meshpress distance | "
      "meshopt after | meshopt ms | meshopt distance |\n| --- | --- | --- | --- | --- | --- | --- "
      "| "
      "--- | --- |\n");
  for (const std::string& path : inputs) {
    auto file = FileBytes::Open(path);
    if (!file.ok()) return 2;
    Diagnostics diag;
    auto asset = formats::ReadAsset(path, file->bytes(), diag);
    if (!asset.ok()) {
      std::fprintf(stderr, "%s: %s\n", path.c_str(), asset.status().ToString().c_str());
      return 2;
    }
    if (!obj_dir.empty()) {
      std::string name = path.substr(path.find_last_of('/') + 1);
      WriteObj(*asset, obj_dir + "/" + name + ".obj");
    }
    // Alternating runs on fresh copies (copying not timed); the median of each.
    model::Asset ours, theirs;
    std::vector<double> ours_s, ours1_s, theirs_s;
    Result<merge::MergeReport> report = merge::MergeReport{};
    std::uint64_t theirs_after = 0;
    for (int k = 0; k < runs; ++k) {
      ours = *asset;
      auto t0 = Clock::now();
      report = merge::Optimize(ours, {}, diag);
      ours_s.push_back(Seconds(t0));
      if (!report.ok()) return 3;
      if (ours_only) continue;
      model::Asset one = *asset;
      t0 = Clock::now();
      if (!merge::Optimize(one, {.threads = 1}, diag).ok()) return 3;
      ours1_s.push_back(Seconds(t0));
      theirs = *asset;
      theirs_s.push_back(SimplifyAll(theirs, theirs_after));
    }
    if (ours_only) {
      std::printf("| %s | %llu | %llu | %.4f | | | | | |\n",
                  path.substr(path.find_last_of('/') + 1).c_str(),
                  static_cast<unsigned long long>(report->triangles_before),
                  static_cast<unsigned long long>(report->triangles_after), 1e3 * Median(ours_s));
      continue;
    }
    diff::DiffOptions o;
    diff::DiffReport d_ours = diff::Diff(*asset, ours, o);
    diff::DiffReport d_theirs = diff::Diff(*asset, theirs, o);
    std::printf("| %s | %llu | %llu | %.4f | %.4f | %.2g | %llu | %.4f | %.2g |\n",
                path.substr(path.find_last_of('/') + 1).c_str(),
                static_cast<unsigned long long>(report->triangles_before),
                static_cast<unsigned long long>(report->triangles_after), 1e3 * Median(ours_s),
                1e3 * Median(ours1_s), d_ours.hausdorff / d_ours.diagonal,
                static_cast<unsigned long long>(theirs_after), 1e3 * Median(theirs_s),
                d_theirs.hausdorff / d_theirs.diagonal);
  }
  return 0;
}
