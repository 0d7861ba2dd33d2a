// SPDX-License-Identifier: GPL-3.0-or-later
// Diff speed at growing size: two wavy height-field grids (A, and A with one vertex moved)
// of about 10k, 100k and 1M triangles; prints seconds per size and the growth exponent.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "src/diff/diff.h"
#include "src/model/vertex_format.h"

namespace {

meshpress::model::Asset Grid(int n) {
  using namespace meshpress::model;
  Asset a;
  SubMesh& sm = a.submeshes.emplace_back();
  sm.material = "grid";
  sm.operation = kTriangleList;
  VertexData& vd = sm.geometry.emplace();
  vd.vertex_count = static_cast<std::uint32_t>((n + 1) * (n + 1));
  vd.elements = {{0, kFloat3, kPosition, 0, 0}, {0, kFloat2, kTexCoord, 12, 0}};
  VertexBuffer& b = vd.buffers.emplace_back();
  b.vertex_size = 20;
  b.data.resize(std::size_t{vd.vertex_count} * 20);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      float u = static_cast<float>(i) / static_cast<float>(n),
            v = static_cast<float>(j) / static_cast<float>(n);
      float p[5] = {u, 0.05f * std::sin(12 * u) * std::cos(9 * v), v, u, v};
      std::memcpy(b.data.data() + (std::size_t(j) * (n + 1) + i) * 20, p, 20);
    }
  sm.index.is_32bit = true;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      std::uint32_t v0 = static_cast<std::uint32_t>(j * (n + 1) + i), v1 = v0 + 1,
                    v2 = v0 + static_cast<std::uint32_t>(n + 1), v3 = v2 + 1;
      sm.index.indices.insert(sm.index.indices.end(), {v0, v2, v1, v1, v2, v3});
    }
  return a;
}

}  // namespace

int main() {
  const int sizes[] = {71, 224, 707};  // 2 n^2 triangles: 10k, 100k, 1M
  double t_prev = 0, n_prev = 0;
  std::printf("| triangles | queries | seconds | growth exponent |\n| --- | --- | --- | --- |\n");
  for (int n : sizes) {
    meshpress::model::Asset a = Grid(n);
    meshpress::model::Asset b = a;
    auto& g = *b.submeshes[0].geometry;
    float* y = reinterpret_cast<float*>(g.buffers[0].data.data() + (g.vertex_count / 2) * 20 + 4);
    *y += 0.01f;
    meshpress::diff::DiffOptions o;
    auto t0 = std::chrono::steady_clock::now();
    meshpress::diff::DiffReport r = meshpress::diff::Diff(a, b, o);
    double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    double tris = 2.0 * n * n;
    if (n_prev > 0) {
      std::printf("| %.0f | %llu | %.3f | %.2f |\n", tris,
                  static_cast<unsigned long long>(r.queries), t,
                  std::log(t / t_prev) / std::log(tris / n_prev));
    } else {
      std::printf("| %.0f | %llu | %.3f | - |\n", tris, static_cast<unsigned long long>(r.queries),
                  t);
    }
    if (r.equivalent) std::fprintf(stderr, "the moved vertex was not found\n");
    t_prev = t;
    n_prev = tris;
  }
  return 0;
}
