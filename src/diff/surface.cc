// SPDX-License-Identifier: GPL-3.0-or-later
// Extraction of comparable triangles from an Asset, through the vertex format decoders.
#include "diff/surface.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include "model/vertex_format.h"

namespace meshpress::diff {
namespace {

Vec3 Sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 Cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

}  // namespace

double Surface::diagonal() const {
  Vec3 d = Sub(max, min);
  return std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
}

double TriangleArea(const SurfaceTriangle& t) {
  Vec3 c = Cross(Sub(t.p[1], t.p[0]), Sub(t.p[2], t.p[0]));
  return 0.5 * std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
}

Surface BuildSurface(const model::Asset& asset) {
  Surface s;
  s.min = {INFINITY, INFINITY, INFINITY};
  s.max = {-INFINITY, -INFINITY, -INFINITY};
  for (std::size_t si = 0; si < asset.submeshes.size(); ++si) {
    const model::SubMesh& sm = asset.submeshes[si];
    SubmeshInfo& info = s.submeshes.emplace_back();
    info.material = sm.material;
    const model::VertexData* g = asset.GeometryOf(sm);
    const std::uint16_t op = sm.operation_or_default();
    if (g == nullptr ||
        (op != model::kTriangleList && op != model::kTriangleStrip && op != model::kTriangleFan))
      continue;
    const model::VertexElement* pos = g->FindElement(model::kPosition);
    if (pos == nullptr) continue;
    const model::VertexElement* uv = g->FindElement(model::kTexCoord, 0);
    const model::VertexElement* nrm = g->FindElement(model::kNormal);
    const model::VertexElement* col = g->FindElement(model::kDiffuse);
    info.has_uv = uv != nullptr;
    info.has_normal = nrm != nullptr;
    info.has_colour = col != nullptr;
    std::vector<std::uint32_t> corners;
    if (sm.index.indices.empty()) {
      corners.resize(g->vertex_count);
      for (std::uint32_t i = 0; i < g->vertex_count; ++i) corners[i] = i;
    }
    const std::vector<std::uint32_t>& idx = sm.index.indices.empty() ? corners : sm.index.indices;
    auto emit = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t number) {
      if (a >= g->vertex_count || b >= g->vertex_count || c >= g->vertex_count) return;
      SurfaceTriangle t;
      t.submesh = static_cast<std::uint32_t>(si);
      t.index = number;
      t.vertex = {a, b, c};
      std::uint32_t v[3] = {a, b, c};
      for (int k = 0; k < 3; ++k) {
        auto d = model::DecodeElement(pos->type, g->ElementBytes(*pos, v[k]));
        t.p[k] = {d[0], d[1], d[2]};
        if (uv) {
          auto u = model::DecodeElement(uv->type, g->ElementBytes(*uv, v[k]));
          t.uv[k] = {u[0], u[1]};
        }
        if (nrm) {
          auto n = model::DecodeElement(nrm->type, g->ElementBytes(*nrm, v[k]));
          t.normal[k] = {n[0], n[1], n[2]};
        }
        if (col) t.colour[k] = model::DecodeElement(col->type, g->ElementBytes(*col, v[k]));
        for (int j = 0; j < 3; ++j) {
          s.min[j] = std::min(s.min[j], t.p[k][j]);
          s.max[j] = std::max(s.max[j], t.p[k][j]);
        }
      }
      double area = TriangleArea(t);
      info.area += area;
      s.area += area;
      ++info.triangles;
      s.triangles.push_back(t);
    };
    if (op == model::kTriangleList) {
      for (std::size_t i = 0; i + 2 < idx.size(); i += 3)
        emit(idx[i], idx[i + 1], idx[i + 2], static_cast<std::uint32_t>(i / 3));
    } else if (op == model::kTriangleStrip) {
      for (std::size_t i = 0; i + 2 < idx.size(); ++i) {
        if (i % 2 == 0) {
          emit(idx[i], idx[i + 1], idx[i + 2], static_cast<std::uint32_t>(i));
        } else {
          emit(idx[i + 1], idx[i], idx[i + 2], static_cast<std::uint32_t>(i));
        }
      }
    } else {
      for (std::size_t i = 1; i + 1 < idx.size(); ++i)
        emit(idx[0], idx[i], idx[i + 1], static_cast<std::uint32_t>(i - 1));
    }
  }
  if (s.triangles.empty()) {
    s.min = s.max = {0, 0, 0};
    return s;
  }
  // Closedness on exact positions: every directed edge must meet its reverse exactly once.
  // Edges as sorted arrays of bit patterns (a hash map of 3 million doubles would be slower).
  using Key = std::array<std::uint64_t, 6>;
  auto bits = [](const Vec3& a, const Vec3& b) {
    Key k;
    for (int j = 0; j < 3; ++j) {
      k[j] = std::bit_cast<std::uint64_t>(a[j] == 0 ? 0.0 : a[j]);
      k[3 + j] = std::bit_cast<std::uint64_t>(b[j] == 0 ? 0.0 : b[j]);
    }
    return k;
  };
  std::vector<Key> directed;
  directed.reserve(s.triangles.size() * 3);
  for (const SurfaceTriangle& t : s.triangles)
    for (int k = 0; k < 3; ++k) directed.push_back(bits(t.p[k], t.p[(k + 1) % 3]));
  std::sort(directed.begin(), directed.end());
  auto count_of = [&](const Key& k) {
    auto [lo, hi] = std::equal_range(directed.begin(), directed.end(), k);
    return hi - lo;
  };
  bool closed = true;
  for (std::size_t i = 0; i < directed.size(); ++i) {
    const Key& e = directed[i];
    Key reverse = {e[3], e[4], e[5], e[0], e[1], e[2]};
    auto n_reverse = count_of(reverse);
    if (n_reverse == 0) ++s.open_edges;
    bool single =
        (i == 0 || directed[i - 1] != e) && (i + 1 == directed.size() || directed[i + 1] != e);
    closed = closed && single && n_reverse == 1;
  }
  s.closed = closed;
  if (closed) {
    double v = 0;
    for (const SurfaceTriangle& t : s.triangles) {
      Vec3 c = Cross(t.p[1], t.p[2]);
      v += t.p[0][0] * c[0] + t.p[0][1] * c[1] + t.p[0][2] * c[2];
    }
    s.volume = v / 6.0;
  }
  return s;
}

}  // namespace meshpress::diff
