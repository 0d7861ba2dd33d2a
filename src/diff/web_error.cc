// SPDX-License-Identifier: GPL-3.0-or-later
// The web-error measures: corners, a k-d tree for exact nearest corners, vertex and attribute
// deviation.
#include "src/diff/web_error.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "src/model/vertex_format.h"

namespace meshpress::diff {
namespace {

double Dist2(const Vec3& a, const Vec3& b) {
  double x = a[0] - b[0], y = a[1] - b[1], z = a[2] - b[2];
  return x * x + y * y + z * z;
}

// The distinct corner positions of a surface's triangles or of a corner list.
std::vector<Vec3> Distinct(std::vector<Vec3> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

std::vector<Vec3> CornerPositions(const Surface& s) {
  std::vector<Vec3> v;
  v.reserve(s.triangles.size() * 3);
  for (const SurfaceTriangle& t : s.triangles)
    for (const Vec3& p : t.p) v.push_back(p);
  return Distinct(std::move(v));
}

double SymmetricNearest(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  if (a.empty() && b.empty()) return 0;
  if (a.empty() || b.empty()) return INFINITY;
  return std::max(LargestNearestDistance(a, b), LargestNearestDistance(b, a));
}

}  // namespace

void Corners::Finish() {
  if (p.empty()) has_n = has_uv = has_c = false;
  if (!has_n) n.clear();
  if (!has_uv) uv.clear();
  if (!has_c) c.clear();
}

Vec3 Normalized(const Vec3& v) {
  double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return l > 0 ? Vec3{v[0] / l, v[1] / l, v[2] / l} : v;
}

Corners CornersOf(const Surface& surface) {
  Corners s;
  for (const SubmeshInfo& info : surface.submeshes) {
    if (info.triangles == 0) continue;
    s.has_n = s.has_n && info.has_normal;
    s.has_uv = s.has_uv && info.has_uv;
    s.has_c = s.has_c && info.has_colour;
  }
  for (const SurfaceTriangle& t : surface.triangles) {
    const SubmeshInfo& info = surface.submeshes[t.submesh];
    for (int k = 0; k < 3; ++k) {
      s.p.push_back(t.p[k]);
      if (s.has_n) s.n.push_back(Normalized(info.normal[t.vertex[k]]));
      if (s.has_uv) s.uv.push_back(info.uv[t.vertex[k]]);
      if (s.has_c) s.c.push_back(info.colour[t.vertex[k]]);
    }
  }
  s.Finish();
  return s;
}

model::Asset FlatAsset(const Corners& s) {
  model::Asset a;
  model::SubMesh& sm = a.submeshes.emplace_back();
  sm.material = "flat";
  sm.operation = model::kTriangleList;
  sm.index.is_32bit = true;
  model::VertexData& g = sm.geometry.emplace();
  g.elements = {{0, model::kDouble3, model::kPosition, 0, 0}};
  model::VertexBuffer& b = g.buffers.emplace_back();
  b.vertex_size = 24;
  g.vertex_count = static_cast<std::uint32_t>(s.p.size());
  b.data.resize(24 * s.p.size());
  std::memcpy(b.data.data(), s.p.data(), b.data.size());
  sm.index.indices.resize(s.p.size());
  for (std::size_t i = 0; i < s.p.size(); ++i) sm.index.indices[i] = static_cast<std::uint32_t>(i);
  return a;
}

PointTree::PointTree(const std::vector<Vec3>& p) : p_(p), order_(p.size()) {
  for (std::uint32_t i = 0; i < order_.size(); ++i) order_[i] = i;
  Build(0, order_.size(), 0);
}

double PointTree::Nearest2(const Vec3& q) const {
  double best = INFINITY;
  Search(0, order_.size(), 0, q, best);
  return best;
}

void PointTree::Within(const Vec3& q, double r2, std::vector<std::uint32_t>& out) const {
  Collect(0, order_.size(), 0, q, r2, out);
}

void PointTree::Build(std::size_t lo, std::size_t hi, int axis) {
  if (hi - lo <= 1) return;
  std::size_t mid = lo + (hi - lo) / 2;
  std::nth_element(order_.begin() + static_cast<std::ptrdiff_t>(lo),
                   order_.begin() + static_cast<std::ptrdiff_t>(mid),
                   order_.begin() + static_cast<std::ptrdiff_t>(hi),
                   [&](std::uint32_t a, std::uint32_t b) { return p_[a][axis] < p_[b][axis]; });
  Build(lo, mid, (axis + 1) % 3);
  Build(mid + 1, hi, (axis + 1) % 3);
}

// Exact in floating point too: a point beyond the splitting plane differs from q by at least
// |d| on that axis as computed (subtraction is monotonic), so its computed squared distance is
// at least d * d, and skipping that side when d * d > best loses nothing.
void PointTree::Search(std::size_t lo, std::size_t hi, int axis, const Vec3& q,
                       double& best) const {
  if (lo >= hi) return;
  std::size_t mid = lo + (hi - lo) / 2;
  const Vec3& m = p_[order_[mid]];
  best = std::min(best, Dist2(q, m));
  const double d = q[axis] - m[axis];
  const int next = (axis + 1) % 3;
  if (d < 0) {
    Search(lo, mid, next, q, best);
    if (d * d <= best) Search(mid + 1, hi, next, q, best);
  } else {
    Search(mid + 1, hi, next, q, best);
    if (d * d <= best) Search(lo, mid, next, q, best);
  }
}

void PointTree::Collect(std::size_t lo, std::size_t hi, int axis, const Vec3& q, double r2,
                        std::vector<std::uint32_t>& out) const {
  if (lo >= hi) return;
  std::size_t mid = lo + (hi - lo) / 2;
  const Vec3& m = p_[order_[mid]];
  if (Dist2(q, m) <= r2) out.push_back(order_[mid]);
  const double d = q[axis] - m[axis];
  const int next = (axis + 1) % 3;
  if (d <= 0 || d * d <= r2) Collect(lo, mid, next, q, r2, out);
  if (d >= 0 || d * d <= r2) Collect(mid + 1, hi, next, q, r2, out);
}

double LargestNearestDistance(const std::vector<Vec3>& from, const std::vector<Vec3>& to) {
  if (from.empty()) return 0;
  if (to.empty()) return INFINITY;
  const PointTree tree(to);
  double worst2 = 0;
  for (const Vec3& p : from) worst2 = std::max(worst2, tree.Nearest2(p));
  return std::sqrt(worst2);
}

double VertexDeviation(const model::Asset& a, const model::Asset& b) {
  return SymmetricNearest(CornerPositions(BuildSurface(a)), CornerPositions(BuildSurface(b)));
}

double VertexDeviation(const Corners& a, const Corners& b) {
  return SymmetricNearest(Distinct(a.p), Distinct(b.p));
}

Deviation AttributeDeviation(const Corners& original, const Corners& output, bool n, bool uv,
                             bool c, double diagonal) {
  Deviation r;
  if (original.p.empty() || output.p.empty()) return r;
  const PointTree tree(original.p);
  std::vector<double> nearest(output.p.size());
  for (std::size_t i = 0; i < output.p.size(); ++i) {
    nearest[i] = std::sqrt(tree.Nearest2(output.p[i]));
    r.position_max = std::max(r.position_max, nearest[i]);
  }
  // D, bounded so that a foreign output cannot make every corner a counterpart of every other.
  const double reach = std::min(r.position_max, 1e-3 * diagonal);
  double n_sum = 0, uv_sum = 0;
  std::uint64_t n_count = 0;
  std::vector<std::uint32_t> near;
  for (std::size_t i = 0; i < output.p.size(); ++i) {
    const double limit = std::max(nearest[i], reach) * (1 + 1e-9) + 1e-12 * diagonal;
    near.clear();
    tree.Within(output.p[i], limit * limit, near);
    double dn = INFINITY, du = INFINITY, dc = INFINITY;
    bool zero_normal = false;
    for (std::uint32_t o : near) {
      if (n) {
        const Vec3& on = original.n[o];
        zero_normal = zero_normal || (on[0] == 0 && on[1] == 0 && on[2] == 0);
        dn = std::min(dn, std::sqrt(Dist2(output.n[i], on)));
      }
      if (uv)
        du = std::min(du, std::hypot(output.uv[i][0] - original.uv[o][0],
                                     output.uv[i][1] - original.uv[o][1]));
      if (c) {
        double m = 0;
        for (int k = 0; k < 4; ++k) m = std::max(m, std::abs(output.c[i][k] - original.c[o][k]));
        dc = std::min(dc, m);
      }
    }
    if (n && !zero_normal) r.normal_max = std::max(r.normal_max, dn), n_sum += dn, ++n_count;
    if (uv) r.uv_max = std::max(r.uv_max, du), uv_sum += du;
    if (c) r.colour_max = std::max(r.colour_max, dc);
  }
  r.normal_mean = n_count ? n_sum / static_cast<double>(n_count) : 0;
  r.uv_mean = uv_sum / static_cast<double>(output.p.size());
  return r;
}

WebError MeasureWebError(const Corners& original, const Corners& output,
                         const DiffOptions& options) {
  WebError e;
  e.normals = original.has_n && output.has_n;
  e.uvs = original.has_uv && output.has_uv;
  e.colours = original.has_c && output.has_c;
  const model::Asset a = FlatAsset(original);
  const model::Asset b = FlatAsset(output);
  e.surface = Diff(a, b, options);
  const Surface sa = BuildSurface(a), sb = BuildSurface(b);
  for (const auto& t : CornerDistances(sb, sa))
    for (double v : t) e.vertex_max = std::max(e.vertex_max, v);
  e.vertex_deviation = VertexDeviation(original, output);
  const double diagonal = e.surface.diagonal > 0 ? e.surface.diagonal : 1;
  e.attributes = AttributeDeviation(original, output, e.normals, e.uvs, e.colours, diagonal);
  return e;
}

}  // namespace meshpress::diff
