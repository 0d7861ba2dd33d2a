// SPDX-License-Identifier: GPL-3.0-or-later
// The diff: structure by walking both Assets, geometry by sampling both surfaces and asking a
// BVH of the other surface for the closest point (global for the Hausdorff distance, of the
// same submesh for the material and attribute checks).
#include "src/diff/diff.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <unordered_set>

#include "src/base/parallel.h"
#include "src/diff/bvh.h"
#include "src/model/faces.h"
#include "src/model/vertex_format.h"

namespace meshpress::diff {
namespace {

std::uint64_t Mix(std::uint64_t x) {  // splitmix64
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

double Unit(std::uint64_t& state) {
  state = Mix(state);
  return static_cast<double>(state >> 11) * (1.0 / 9007199254740992.0);
}

std::string Declaration(const model::VertexData* g) {
  if (g == nullptr) return "-";
  std::string s;
  for (const model::VertexElement& e : g->elements) {
    if (!s.empty()) s += ' ';
    s += std::string(model::SemanticName(e.semantic)) + ":" +
         std::string(model::TypeInfo(e.type).name);
  }
  return s;
}

void CompareStructure(const model::Asset& a, const model::Asset& b, DiffReport& r) {
  auto add = [&](bool significant, std::string what) {
    r.structure.push_back({std::move(what), significant});
  };
  auto quote = [](const std::string& s) { return "'" + s + "'"; };
  if (a.source.format != b.source.format)
    add(false, "format: " + a.source.format + " vs " + b.source.format);
  if (a.source.version != b.source.version)
    add(false, "version: " + quote(a.source.version) + " vs " + quote(b.source.version));
  if (a.submeshes.size() != b.submeshes.size())
    add(true, "submesh count: " + std::to_string(a.submeshes.size()) + " vs " +
                  std::to_string(b.submeshes.size()));
  for (std::size_t i = 0; i < std::min(a.submeshes.size(), b.submeshes.size()); ++i) {
    const model::SubMesh& x = a.submeshes[i];
    const model::SubMesh& y = b.submeshes[i];
    std::string n = "submesh " + std::to_string(i);
    if (x.material != y.material)
      add(true, "material of " + n + ": " + quote(x.material) + " vs " + quote(y.material));
    std::uint16_t ox = x.operation_or_default(), oy = y.operation_or_default();
    if (ox != oy)
      add(model::IsTriangleOperation(ox) != model::IsTriangleOperation(oy),
          "operation of " + n + ": " + model::OperationName(ox) + " vs " +
              model::OperationName(oy));
    const model::VertexData* gx = a.GeometryOf(x);
    const model::VertexData* gy = b.GeometryOf(y);
    std::uint64_t vx = gx ? gx->vertex_count : 0, vy = gy ? gy->vertex_count : 0;
    if (vx != vy)
      add(false, "vertices of " + n + ": " + std::to_string(vx) + " vs " + std::to_string(vy));
    std::uint64_t tx = model::TriangleCount(x, a), ty = model::TriangleCount(y, b);
    if (tx != ty)
      add(false, "triangles of " + n + ": " + std::to_string(tx) + " vs " + std::to_string(ty));
    if (Declaration(gx) != Declaration(gy))
      add(false, "vertex declaration of " + n + ": [" + Declaration(gx) + "] vs [" +
                     Declaration(gy) + "]");
    if (x.bone_assignments.empty() != y.bone_assignments.empty())
      add(true, "bone assignments of " + n + ": " + (x.bone_assignments.empty() ? "no" : "yes") +
                    " vs " + (y.bone_assignments.empty() ? "no" : "yes"));
  }
  auto presence = [&](bool significant, const char* what, bool x, bool y) {
    if (x != y)
      add(significant, std::string(what) + ": " + (x ? "present" : "absent") + " vs " +
                           (y ? "present" : "absent"));
  };
  presence(true, "skeleton link", a.skeleton.has_value(), b.skeleton.has_value());
  if (a.skeleton && b.skeleton && *a.skeleton != *b.skeleton)
    add(true, "skeleton: " + quote(*a.skeleton) + " vs " + quote(*b.skeleton));
  presence(true, "shared bone assignments", !a.shared_bone_assignments.empty(),
           !b.shared_bone_assignments.empty());
  std::size_t pa = a.poses ? a.poses->size() : 0, pb = b.poses ? b.poses->size() : 0;
  if (pa != pb) add(true, "poses: " + std::to_string(pa) + " vs " + std::to_string(pb));
  std::size_t na = a.animations ? a.animations->size() : 0,
              nb = b.animations ? b.animations->size() : 0;
  if (na != nb) add(true, "animations: " + std::to_string(na) + " vs " + std::to_string(nb));
  presence(false, "LOD", a.lod.has_value(), b.lod.has_value());
  presence(false, "edge lists", a.edge_lists.has_value(), b.edge_lists.has_value());
  presence(false, "bounds", a.bounds.has_value(), b.bounds.has_value());
}

struct SideStats {
  double max = 0, sum = 0;
  std::uint64_t count = 0;
  WorstPoint worst;
  std::vector<double> submesh_max;
  std::vector<std::array<double, 3>> attr;  // per submesh: uv, normal, colour
};

double Length(const Vec3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

// Component k of a per-vertex attribute at barycentric weights w of the corners v.
template <typename T>
double Interp(const std::vector<T>& values, const std::array<std::uint32_t, 3>& v,
              const double w[3], int k) {
  return w[0] * values[v[0]][k] + w[1] * values[v[1]][k] + w[2] * values[v[2]][k];
}

// Distances from points of `from` to `to`, and attribute deviations at matched points.
class SideQuery {
 public:
  SideQuery(const Surface& from, const Surface& to, char side, const DiffOptions& o, double floor)
      : from_(from), to_(to), side_(side), o_(o), floor_(floor), global_(to.triangles) {
    std::vector<std::vector<std::uint32_t>> subsets(to.submeshes.size());
    for (std::uint32_t i = 0; i < to.triangles.size(); ++i)
      subsets[to.triangles[i].submesh].push_back(i);
    // A submesh that holds every triangle uses the global BVH.
    for (auto& s : subsets) {
      if (!s.empty() && s.size() == to.triangles.size()) {
        per_submesh_.push_back(&global_);
        continue;
      }
      owned_.emplace_back(std::make_unique<Bvh>(to.triangles, std::move(s)));
      per_submesh_.push_back(owned_.back().get());
    }
    // Each vertex once: the first corner that names it.
    std::unordered_set<std::uint64_t> seen;
    seen.reserve(from.triangles.size() * 2);
    first_corner_.resize(from.triangles.size() * 3);
    for (std::size_t t = 0; t < from.triangles.size(); ++t)
      for (int k = 0; k < 3; ++k)
        first_corner_[t * 3 + k] = seen.insert((std::uint64_t{from.triangles[t].submesh} << 32) |
                                               from.triangles[t].vertex[k])
                                       .second;
    const double n = static_cast<double>(std::max<std::uint64_t>(o.samples, from.triangles.size()));
    per_area_ = from.area > 0 ? n / from.area : 0;
  }

  SideStats Run() {
    // One fixed range per thread, so the sums combine in the same order on every run.
    const std::size_t threads = ThreadCount(o_.threads, kMaxThreads);
    std::vector<SideStats> parts(threads);
    const std::size_t n = from_.triangles.size();
    ParallelFor(threads, static_cast<unsigned>(threads), [&](std::size_t t, unsigned) {
      Range(n * t / threads, n * (t + 1) / threads, parts[t]);
    });
    SideStats all;
    all.submesh_max.assign(from_.submeshes.size(), 0);
    all.attr.assign(from_.submeshes.size(), {0, 0, 0});
    for (const SideStats& p : parts) {
      all.sum += p.sum;
      all.count += p.count;
      if (p.worst.found && (!all.worst.found || p.worst.distance > all.worst.distance))
        all.worst = p.worst;
      all.max = std::max(all.max, p.max);
      for (std::size_t s = 0; s < all.submesh_max.size(); ++s) {
        all.submesh_max[s] = std::max(all.submesh_max[s], p.submesh_max[s]);
        for (int k = 0; k < 3; ++k) all.attr[s][k] = std::max(all.attr[s][k], p.attr[s][k]);
      }
    }
    return all;
  }

 private:
  void Range(std::size_t begin, std::size_t end, SideStats& st) {
    st.submesh_max.assign(from_.submeshes.size(), 0);
    st.attr.assign(from_.submeshes.size(), {0, 0, 0});
    for (std::size_t t = begin; t < end; ++t) {
      const SurfaceTriangle& tri = from_.triangles[t];
      for (int k = 0; k < 3; ++k)
        if (first_corner_[t * 3 + k]) {
          double w[3] = {k == 0 ? 1.0 : 0.0, k == 1 ? 1.0 : 0.0, k == 2 ? 1.0 : 0.0};
          Point(tri, w, false, st);
        }
      std::uint64_t rng = Mix((std::uint64_t{o_.seed} << 40) ^ (std::uint64_t(side_) << 32) ^ t);
      double expected = TriangleArea(tri) * per_area_;
      std::uint64_t count = static_cast<std::uint64_t>(expected);
      if (Unit(rng) < expected - static_cast<double>(count)) ++count;
      for (std::uint64_t i = 0; i < count; ++i) {
        double r1 = std::sqrt(Unit(rng)), r2 = Unit(rng);
        double w[3] = {1 - r1, r1 * (1 - r2), r1 * r2};
        Point(tri, w, true, st);
      }
    }
  }

  void Point(const SurfaceTriangle& tri, const double w[3], bool sample, SideStats& st) {
    Vec3 p;
    for (int k = 0; k < 3; ++k) p[k] = w[0] * tri.p[0][k] + w[1] * tri.p[1][k] + w[2] * tri.p[2][k];
    ClosestHit g = global_.Closest(p);
    double d = g.dist2 == INFINITY ? INFINITY : std::sqrt(g.dist2);
    if (d <= floor_) d = 0;
    ++st.count;
    st.sum += d;
    if (d > st.max || !st.worst.found) {
      st.max = std::max(st.max, d);
      if (!st.worst.found || d >= st.worst.distance)
        st.worst = {true, side_, tri.submesh, tri.index, p, d};
    }
    // The same submesh on the other side: is the material at this point the same, and are
    // the attributes?
    const std::uint32_t s = tri.submesh;
    if (s >= per_submesh_.size() || per_submesh_[s]->empty()) {
      st.submesh_max[s] = INFINITY;
      return;
    }
    const Bvh& own = *per_submesh_[s];
    // The global closest point is also the closest of its own submesh.
    ClosestHit h = to_.triangles[g.triangle].submesh == s ? g : own.Closest(p);
    double ds = std::sqrt(h.dist2);
    if (ds <= floor_) ds = 0;
    st.submesh_max[s] = std::max(st.submesh_max[s], ds);
    if (!sample) return;
    const SubmeshInfo& fa = from_.submeshes[s];
    const SubmeshInfo& ta = to_.submeshes[s];
    // Among the triangles as close as the closest (seams: the same point on two triangles
    // with different attributes), the one whose attributes match best.
    std::array<double, 3> best = {INFINITY, INFINITY, INFINITY};
    const double radius = ds + floor_ + 1e-12 * (1 + Length(p));
    own.ForEachWithin(p, radius, [&](const ClosestHit& c) {
      const SurfaceTriangle& o = to_.triangles[c.triangle];
      const double b[3] = {c.b0, c.b1, c.b2};
      std::array<double, 3> dev = {0, 0, 0};
      if (fa.has_uv && ta.has_uv)
        dev[0] = std::hypot(Interp(fa.uv, tri.vertex, w, 0) - Interp(ta.uv, o.vertex, b, 0),
                            Interp(fa.uv, tri.vertex, w, 1) - Interp(ta.uv, o.vertex, b, 1));
      if (fa.has_normal && ta.has_normal) {
        Vec3 dn;
        for (int k = 0; k < 3; ++k)
          dn[k] = Interp(fa.normal, tri.vertex, w, k) - Interp(ta.normal, o.vertex, b, k);
        dev[1] = Length(dn);
      }
      if (fa.has_colour && ta.has_colour)
        for (int k = 0; k < 4; ++k)
          dev[2] = std::max(dev[2], std::abs(Interp(fa.colour, tri.vertex, w, k) -
                                             Interp(ta.colour, o.vertex, b, k)));
      if (dev[0] + dev[1] + dev[2] < best[0] + best[1] + best[2]) best = dev;
    });
    if (best[0] == INFINITY) return;
    // As for distances: differences at the level of double rounding of the interpolation
    // (barycentric coordinates of two computations of the same point) are no difference.
    for (int k = 0; k < 3; ++k)
      st.attr[s][k] = std::max(st.attr[s][k], best[k] <= 1e-12 ? 0.0 : best[k]);
  }

  const Surface& from_;
  const Surface& to_;
  char side_;
  const DiffOptions& o_;
  double floor_;
  Bvh global_;
  std::vector<std::unique_ptr<Bvh>> owned_;
  std::vector<const Bvh*> per_submesh_;
  std::vector<bool> first_corner_;
  double per_area_ = 0;
};

}  // namespace

DiffReport Diff(const model::Asset& a, const model::Asset& b, const DiffOptions& o) {
  DiffReport r;
  CompareStructure(a, b, r);
  const Surface sa = BuildSurface(a);
  const Surface sb = BuildSurface(b);
  r.diagonal = sa.diagonal();
  r.tolerance = o.relative ? o.tolerance * r.diagonal : o.tolerance;
  r.area_a = sa.area;
  r.area_b = sb.area;
  r.min_a = sa.min;
  r.max_a = sa.max;
  r.min_b = sb.min;
  r.max_b = sb.max;
  if (sa.closed) r.volume_a = sa.volume;
  if (sb.closed) r.volume_b = sb.volume;
  // Distances below this are double rounding of the coordinates, not a difference.
  const double floor = 1e-12 * std::max({r.diagonal, sb.diagonal(), 1e-300});
  SideStats ab = SideQuery(sa, sb, 'A', o, floor).Run();
  SideStats ba = SideQuery(sb, sa, 'B', o, floor).Run();
  r.hausdorff_ab = sa.triangles.empty() ? 0 : ab.max;
  r.hausdorff_ba = sb.triangles.empty() ? 0 : ba.max;
  if (sa.triangles.empty() != sb.triangles.empty()) r.hausdorff_ab = r.hausdorff_ba = INFINITY;
  r.hausdorff = std::max(r.hausdorff_ab, r.hausdorff_ba);
  r.mean_ab = ab.count ? ab.sum / static_cast<double>(ab.count) : 0;
  r.mean_ba = ba.count ? ba.sum / static_cast<double>(ba.count) : 0;
  r.queries = ab.count + ba.count;
  r.worst = ab.worst.found && (!ba.worst.found || ab.worst.distance >= ba.worst.distance)
                ? ab.worst
                : ba.worst;
  const std::size_t n = std::max(sa.submeshes.size(), sb.submeshes.size());
  for (std::size_t s = 0; s < n; ++s) {
    SubmeshDiff& d = r.submeshes.emplace_back();
    if (s < sa.submeshes.size()) {
      d.material_a = sa.submeshes[s].material;
      d.area_a = sa.submeshes[s].area;
      d.triangles_a = sa.submeshes[s].triangles;
    }
    if (s < sb.submeshes.size()) {
      d.material_b = sb.submeshes[s].material;
      d.area_b = sb.submeshes[s].area;
      d.triangles_b = sb.submeshes[s].triangles;
    }
    double h = 0;
    if (s < ab.submesh_max.size() && d.triangles_a) h = std::max(h, ab.submesh_max[s]);
    if (s < ba.submesh_max.size() && d.triangles_b) h = std::max(h, ba.submesh_max[s]);
    if ((d.triangles_a == 0) != (d.triangles_b == 0)) h = INFINITY;
    d.hausdorff = h;
    for (int k = 0; k < 3; ++k) {
      double v = 0;
      if (s < ab.attr.size()) v = std::max(v, ab.attr[s][k]);
      if (s < ba.attr.size()) v = std::max(v, ba.attr[s][k]);
      (k == 0 ? d.uv : k == 1 ? d.normal : d.colour) = v;
    }
    r.uv = std::max(r.uv, d.uv);
    r.normal = std::max(r.normal, d.normal);
    r.colour = std::max(r.colour, d.colour);
  }
  bool submeshes_ok = true;
  for (const SubmeshDiff& d : r.submeshes)
    submeshes_ok = submeshes_ok && d.hausdorff <= r.tolerance;
  r.geometry_equivalent = r.hausdorff <= r.tolerance && submeshes_ok &&
                          r.uv <= o.attribute_tolerance && r.normal <= o.attribute_tolerance &&
                          r.colour <= o.attribute_tolerance;
  bool significant = false;
  for (const StructuralChange& c : r.structure) significant = significant || c.significant;
  r.equivalent = r.geometry_equivalent && !significant;
  return r;
}

std::vector<std::array<double, 3>> CornerDistances(const Surface& a, const Surface& b) {
  std::vector<std::array<double, 3>> out(a.triangles.size());
  Bvh bvh(b.triangles);
  const double floor = 1e-12 * std::max(a.diagonal(), 1e-300);
  for (std::size_t t = 0; t < a.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      double d = std::sqrt(bvh.Closest(a.triangles[t].p[k]).dist2);
      out[t][k] = d <= floor ? 0 : d;
    }
  return out;
}

}  // namespace meshpress::diff
