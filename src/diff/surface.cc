// SPDX-License-Identifier: GPL-3.0-or-later
// Extraction of comparable triangles from an Asset, through the vertex format decoders.
#include "src/diff/surface.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <unordered_map>

#include "src/model/faces.h"
#include "src/model/vertex_format.h"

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
  std::size_t expected = 0;
  for (const model::SubMesh& sm : asset.submeshes) expected += sm.index.indices.size() / 3;
  s.triangles.reserve(expected);
  for (std::size_t si = 0; si < asset.submeshes.size(); ++si) {
    const model::SubMesh& sm = asset.submeshes[si];
    SubmeshInfo& info = s.submeshes.emplace_back();
    info.material = sm.material;
    const model::VertexData* g = asset.GeometryOf(sm);
    if (g == nullptr || !model::IsTriangleOperation(sm.operation_or_default())) continue;
    const model::VertexElement* pos = g->FindElement(model::kPosition);
    if (pos == nullptr) continue;
    const model::VertexElement* uv = g->FindElement(model::kTexCoord, 0);
    const model::VertexElement* nrm = g->FindElement(model::kNormal);
    const model::VertexElement* col = g->FindElement(model::kDiffuse);
    info.has_uv = uv != nullptr;
    info.has_normal = nrm != nullptr;
    info.has_colour = col != nullptr;
    for (std::uint32_t v = 0; v < g->vertex_count; ++v) {
      if (uv) {
        auto u = model::DecodeElement(uv->type, g->ElementBytes(*uv, v));
        info.uv.push_back({u[0], u[1]});
      }
      if (nrm) {
        auto n = model::DecodeElement(nrm->type, g->ElementBytes(*nrm, v));
        info.normal.push_back({n[0], n[1], n[2]});
      }
      if (col) info.colour.push_back(model::DecodeElement(col->type, g->ElementBytes(*col, v)));
    }
    const std::vector<std::array<std::uint32_t, 3>> faces = model::Faces(sm, asset);
    for (std::size_t f = 0; f < faces.size(); ++f) {
      const std::array<std::uint32_t, 3>& v = faces[f];
      if (v[0] >= g->vertex_count || v[1] >= g->vertex_count || v[2] >= g->vertex_count) continue;
      SurfaceTriangle t;
      t.submesh = static_cast<std::uint32_t>(si);
      t.index = static_cast<std::uint32_t>(f);
      t.vertex = v;
      for (int k = 0; k < 3; ++k) {
        auto d = model::DecodeElement(pos->type, g->ElementBytes(*pos, v[k]));
        t.p[k] = {d[0], d[1], d[2]};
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
    }
  }
  if (s.triangles.empty()) {
    s.min = s.max = {0, 0, 0};
    return s;
  }
  // Closedness on exact positions: every directed edge must meet its reverse exactly once.
  // Positions get integer ids (bit patterns, -0 as +0), edges become 64-bit keys to sort.
  struct PosHash {
    std::size_t operator()(const std::array<std::uint64_t, 3>& k) const {
      std::uint64_t h = k[0] * 0x9E3779B97F4A7C15ull;
      h = (h ^ (h >> 29) ^ k[1]) * 0xBF58476D1CE4E5B9ull;
      h = (h ^ (h >> 32) ^ k[2]) * 0x94D049BB133111EBull;
      return static_cast<std::size_t>(h ^ (h >> 31));
    }
  };
  std::unordered_map<std::array<std::uint64_t, 3>, std::uint32_t, PosHash> ids;
  ids.reserve(s.triangles.size());
  auto id_of = [&](const Vec3& p) {
    std::array<std::uint64_t, 3> k;
    for (int j = 0; j < 3; ++j) k[j] = std::bit_cast<std::uint64_t>(p[j] == 0 ? 0.0 : p[j]);
    return ids.try_emplace(k, static_cast<std::uint32_t>(ids.size())).first->second;
  };
  // Undirected edges (low id, high id) with the direction in the lowest bit: a closed,
  // consistently oriented surface has every edge exactly twice, once each way.
  std::vector<std::uint64_t> edges;
  edges.reserve(s.triangles.size() * 3);
  for (const SurfaceTriangle& t : s.triangles) {
    std::uint64_t v[3] = {id_of(t.p[0]), id_of(t.p[1]), id_of(t.p[2])};
    for (int k = 0; k < 3; ++k) {
      std::uint64_t a = v[k], b = v[(k + 1) % 3];
      edges.push_back(a < b ? (a << 33 | b << 1) : (b << 33 | a << 1 | 1));
    }
  }
  std::sort(edges.begin(), edges.end());
  bool closed = true;
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && (edges[j] >> 1) == (edges[i] >> 1)) ++j;
    bool pair = j - i == 2 && (edges[i] & 1) != (edges[i + 1] & 1);
    if (j - i == 1) ++s.open_edges;
    closed = closed && pair;
    i = j;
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
