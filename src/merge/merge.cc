// SPDX-License-Identifier: GPL-3.0-or-later
// The record-merging optimizer. Method (architecture.md steps 1-8, after the paper's records,
// groups, shared-edge deletion and re-triangulation): regions come from src/records; per
// region the boundary edges (edges without a partner in the region) are collected, interior
// and collinear-through vertices are removed when every triangle touching the position, in
// any submesh, is in a region that drops it too; attributes must be an affine function of the
// projected position; the remaining vertices and boundary edges go to a constrained Delaunay
// triangulation; the result is validated exactly (same directed boundary, same orientation,
// no degenerate triangle, equal area, n + 2h - 2 triangles) or the region keeps its triangles.
// A failed region pins its vertices, so neighbours are redone until nothing changes.
#include "src/merge/merge.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <unordered_set>

#include "src/base/parallel.h"
#include "src/base/scratch.h"
#include "src/geometry/triangulate.h"
#include "src/model/bounds.h"
#include "src/model/compact.h"
#include "src/model/faces.h"
#include "src/model/vertex_format.h"
#include "src/records/triangle_records.h"

namespace meshpress::merge {

using geometry::Orient2D;
using geometry::Point2;
using geometry::Project;
using geometry::TriangulatePolygon;
using geometry::TriangulationResult;
namespace {

using Vec3 = std::array<double, 3>;
using records::TriangleRecord;
using records::TriangleRecordSet;

double Area2(const Point2& a, const Point2& b, const Point2& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// Below this many triangles or regions to re-triangulate, one thread does it: a few big
// regions do not balance, and a second thread costs its start and a fresh malloc arena
// (page faults), more than small work gains (the bogie sample's 6,700 triangles lose).
constexpr std::size_t kParallelRecords = 20000, kParallelRegions = 32;

struct BoundaryInfo {
  std::uint32_t in_count = 0, out_count = 0;
  std::uint32_t from = 0, to = 0;  // pool indices of the last in-neighbour / out-neighbour
  bool through = false;            // straight between its two boundary neighbours (Through)
};

// Per region: its distinct positions (sorted), the vertex at each and the boundary edges'
// ends there, as ranges of the optimizer's pools (no container per region).
struct RegionWork {
  std::uint32_t submesh = 0, region = 0;
  std::span<const std::uint32_t> records;
  int axis = 2;
  int sign = 1;                      // orientation of the region's triangles in the projection
  std::size_t first = 0, count = 0;  // positions in the pools
  std::size_t first_boundary = 0, boundary_count = 0;  // directed boundary edges
  // V - E + F of the region's triangles: 1 - h for a region with h holes. A triangulation of
  // V vertices, B of them on the boundary (as many as boundary edges), has 2V - B - 2(1 - h)
  // triangles (3F = 2E - B), that is n + 2h - 2 with every vertex on the boundary (LowerBound).
  std::int64_t euler_characteristic = 0;
  double deviation = 0;
  bool failed = false;
  std::string reason;
  std::uint64_t lower_bound = 0;
  std::uint64_t removal_signature = 0;
  bool has_result = false;
  std::vector<std::array<std::uint32_t, 3>> result;  // vertex indices
};

// The optimizer's per-position tables and per-region pools: a ThreadScratch (a dozen
// allocations fewer per call).
struct Tables {
  std::vector<std::uint32_t> incident_total, incident_active;
  std::vector<std::uint8_t> blocked, removable;
  std::vector<std::uint8_t> pinned;  // corners of the regions PinIfMinimalPair settled
  // Pools of every region's positions, vertices, boundary ends and boundary edges.
  std::vector<std::uint32_t> positions, vertices;
  std::vector<BoundaryInfo> info;
  // Each region's directed boundary edges: welded positions while Prepare collects them, the
  // pool indices of those positions once it has sorted them (a region that failed before
  // keeps positions, and is not read again).
  std::vector<std::pair<std::uint32_t, std::uint32_t>> boundary;
  // Scratch reused from region to region.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> distinct;  // (position, vertex)
  std::vector<std::uint64_t> keys;
  // By welded position: the region (Optimizer::stamp_) that last saw it and its index in
  // distinct.
  std::vector<std::uint32_t> stamp_of, slot_of;
  std::vector<double> values;
  std::vector<std::array<double, 3>> barycentric;
  std::size_t Bytes() const {
    return CapacityBytes(incident_total, incident_active, positions, vertices, stamp_of, slot_of,
                         blocked, removable, pinned, info, boundary, distinct, keys, values,
                         barycentric);
  }
};

// Per region's triangulation, reused from region to region by one worker (a WorkerScratch).
struct TriangulateScratch {
  std::vector<std::uint32_t> local, global;
  std::vector<Point2> points;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> segments;
  std::vector<std::uint64_t> want, got, directed;
  TriangulationResult tri;
  std::size_t Bytes() const {
    return CapacityBytes(local, global, points, segments, want, got, directed, tri.triangles) +
           tri.error.capacity();
  }
};

class Optimizer {
 public:
  // On `rec`, the records of `asset`. The thread's kept tables are taken here, once the
  // records are built: taken before them, they raised the 10M sample's peak memory
  // (docs/benchmarks.md, optimizer).
  Optimizer(model::Asset& asset, records::AssetRecords rec, const MergeOptions& options,
            Diagnostics& diag)
      : asset_(asset), options_(options), diag_(diag), rec_(std::move(rec)) {}
  Optimizer(const Optimizer&) = delete;
  Optimizer& operator=(const Optimizer&) = delete;

  // `start`: when the call began (its records included); `before`: the asset's statistics
  // then.
  Result<MergeReport> Run(std::chrono::steady_clock::time_point start,
                          const model::AssetStats& before);

 private:
  void Prepare(RegionWork& w);
  // Empty when every attribute is affine over the plane; else the name of one that is not.
  std::string_view CheckAffine(RegionWork& w);
  // A region of two triangles that cannot lose a vertex: pins its corners (they stay, as
  // every region's boundary corners do) and returns true; it needs no further work.
  bool PinIfMinimalPair(const TriangleRecordSet& set, std::span<const std::uint32_t> region);
  void ComputeRemovable();
  // Whether boundary position `i` (pool index) of `w` lies straight between its two
  // boundary neighbours.
  bool Through(const RegionWork& w, std::size_t i) const;
  void Triangulate(RegionWork& w, TriangulateScratch& s);
  std::uint64_t LowerBound(const RegionWork& w, std::uint64_t* signature) const;
  void Apply();
  void Compact();
  void Fail(RegionWork& w, std::string reason) {
    w.failed = true;
    w.reason = std::move(reason);
  }
  std::span<const std::uint32_t> Positions(const RegionWork& w) const {
    return {tables_->positions.data() + w.first, w.count};
  }
  // The region's boundary edges, as pool indices (after Prepare).
  std::span<const std::pair<std::uint32_t, std::uint32_t>> Boundary(const RegionWork& w) const {
    return {tables_->boundary.data() + w.first_boundary, w.boundary_count};
  }
  // Index of position `p` of region `w` in the pools (p must be one of its positions).
  std::size_t At(const RegionWork& w, std::uint32_t p) const {
    auto span = Positions(w);
    return w.first +
           static_cast<std::size_t>(std::lower_bound(span.begin(), span.end(), p) - span.begin());
  }

  model::Asset& asset_;
  MergeOptions options_;
  Diagnostics& diag_;
  records::AssetRecords rec_;
  std::vector<RegionWork> work_;
  ThreadScratch<Tables> tables_;  // per position and per region
  // Per submesh: its indices before Apply replaced them (empty: not replaced).
  std::vector<std::vector<std::uint32_t>> original_indices_;
  std::uint32_t stamp_ = 0;  // the current region's, for Tables::stamp_of
  MergeReport report_;
};

void Optimizer::Prepare(RegionWork& w) {
  const TriangleRecordSet& set = rec_.submeshes[w.submesh];
  const records::GeometryRecords& g = rec_.geometries[set.target];
  const auto& welded = rec_.positions;
  // Projection from the largest triangle (best conditioned), orientation from it exactly.
  double best = -1;
  std::uint32_t seed = w.records[0];
  for (std::uint32_t r : w.records) {
    const TriangleRecord& t = set.records[r];
    Vec3 n = geometry::TriangleNormal(welded[t.position[0]], welded[t.position[1]],
                                      welded[t.position[2]]);
    double l = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
    if (l > best) {
      best = l;
      seed = r;
    }
  }
  {
    const TriangleRecord& t = set.records[seed];  // (the records found its projection)
    w.axis = t.axis;
    w.sign = t.orientation;
    if (options_.exact()) {
      w.deviation = 0;
    } else {
      Vec3 n = geometry::TriangleNormal(welded[t.position[0]], welded[t.position[1]],
                                        welded[t.position[2]]);
      double len = std::sqrt(best);
      const Vec3& a = welded[t.position[0]];
      for (std::uint32_t r : w.records)
        for (std::uint32_t p : set.records[r].position) {
          const Vec3& q = welded[p];
          double d =
              std::fabs((q[0] - a[0]) * n[0] + (q[1] - a[1]) * n[1] + (q[2] - a[2]) * n[2]) / len;
          w.deviation = std::max(w.deviation, 2 * d);
        }
    }
  }
  if (w.sign == 0) return Fail(w, "degenerate seed triangle");
  // Distinct positions by stamp (no sort of all corners): one vertex per position, the
  // lowest, and every other one there must have its attributes.
  ++stamp_;
  tables_->distinct.clear();
  tables_->keys.clear();
  bool seam = false;
  std::size_t interior = 0;  // record edges with their neighbour in the region (two per edge)
  w.first_boundary = tables_->boundary.size();
  const std::vector<std::uint32_t>& idx = asset_.submeshes[w.submesh].index.indices;
  // Folds: in exact mode there are none. A region's triangles are non-degenerate and
  // joined by exactly coplanar pairs whose third corners lie on opposite sides of the shared
  // edge, so all lie in one plane with one orientation, and any projection in which the seed
  // is not degenerate keeps it for all (records/triangle_records.cc). With tolerances they
  // are tested.
  const bool folds = !options_.exact();
  for (std::uint32_t r : w.records) {
    const TriangleRecord& t = set.records[r];
    if (folds && (t.axis == w.axis ? t.orientation
                                   : Orient2D(Project(welded[t.position[0]], w.axis),
                                              Project(welded[t.position[1]], w.axis),
                                              Project(welded[t.position[2]], w.axis))) != w.sign)
      return Fail(w, "a triangle is folded or degenerate in the region's projection");
    for (std::uint32_t k = 0; k < 3; ++k) {
      const std::uint32_t p = t.position[k], v = idx[3 * r + k];
      if (tables_->stamp_of[p] != stamp_) {
        tables_->stamp_of[p] = stamp_;
        tables_->slot_of[p] = static_cast<std::uint32_t>(tables_->distinct.size());
        tables_->distinct.push_back({p, v});
      } else if (std::uint32_t& first = tables_->distinct[tables_->slot_of[p]].second; first != v) {
        seam = seam || !g.SameAttributes(first, v);
        first = std::min(first, v);
      }
      if (t.has_neighbour(static_cast<int>(k)) &&
          set.records[t.neighbour[k] / 3].region == t.region) {
        ++interior;
        continue;
      }
      const std::uint32_t q = t.position[(k + 1) % 3];
      tables_->boundary.push_back({p, q});
      tables_->keys.push_back(std::uint64_t{std::min(p, q)} << 32 | std::max(p, q));
    }
  }
  if (seam) return Fail(w, "attribute seam inside the region (one position, two attribute sets)");
  w.boundary_count = tables_->boundary.size() - w.first_boundary;
  std::sort(tables_->distinct.begin(), tables_->distinct.end());
  w.first = tables_->positions.size();
  for (std::size_t i = 0; i < tables_->distinct.size(); ++i) {
    tables_->slot_of[tables_->distinct[i].first] = static_cast<std::uint32_t>(i);
    tables_->positions.push_back(tables_->distinct[i].first);
    tables_->vertices.push_back(tables_->distinct[i].second);
    tables_->info.emplace_back();
  }
  w.count = tables_->positions.size() - w.first;
  // (The region's boundary edges become pool indices here.)
  for (std::size_t k = w.first_boundary; k < w.first_boundary + w.boundary_count; ++k) {
    auto& [a, b] = tables_->boundary[k];
    a = static_cast<std::uint32_t>(w.first + tables_->slot_of[a]);
    b = static_cast<std::uint32_t>(w.first + tables_->slot_of[b]);
    BoundaryInfo& out = tables_->info[a];
    ++out.out_count;
    out.to = b;
    BoundaryInfo& in = tables_->info[b];
    ++in.in_count;
    in.from = a;
  }
  // Distinct edges: the interior ones (each shared by exactly two records: their edge lists
  // had no third entry) and the distinct boundary ones (non-manifold input repeats some).
  std::sort(tables_->keys.begin(), tables_->keys.end());
  const std::size_t edges =
      interior / 2 +
      static_cast<std::size_t>(std::unique(tables_->keys.begin(), tables_->keys.end()) -
                               tables_->keys.begin());
  w.euler_characteristic = static_cast<std::int64_t>(w.count) - static_cast<std::int64_t>(edges) +
                           static_cast<std::int64_t>(w.records.size());
  // The affine-attribute check, for regions with a vertex that could go (inside, or straight
  // on the boundary): the others are at their lower bound already (every vertex a corner of
  // the boundary), and whether they fail changes nothing for their neighbours, whose shared
  // vertices such a region pins anyway.
  // (Through is kept for ComputeRemovable, which asks it of every boundary vertex in every
  // round.)
  bool candidate = false;
  for (std::size_t i = w.first; i < w.first + w.count; ++i) {
    tables_->info[i].through = Through(w, i);
    candidate = candidate || (tables_->info[i].in_count == 0 && tables_->info[i].out_count == 0) ||
                tables_->info[i].through;
  }
  if (!candidate) return;
  if (const std::string_view attribute = CheckAffine(w); !attribute.empty()) {
    constexpr std::string_view kNotAffine = " is not an affine function of position over the plane";
    std::string reason;
    reason.reserve(attribute.size() + kNotAffine.size());
    return Fail(w, reason.append(attribute).append(kNotAffine));
  }
}

std::string_view Optimizer::CheckAffine(RegionWork& w) {
  const TriangleRecordSet& set = rec_.submeshes[w.submesh];
  const model::VertexData* vd = asset_.TargetGeometry(set.target);
  const model::VertexElement* pos = vd->FindElement(model::kPosition);
  const auto& welded = rec_.positions;
  // A well-spread base triangle keeps the barycentric coordinates small.
  const std::span<const std::uint32_t> positions = Positions(w);
  std::uint32_t a = positions[0], b = a;
  for (std::uint32_t p : positions) {
    Point2 q = Project(welded[p], w.axis), qa = Project(welded[a], w.axis),
           qb = Project(welded[b], w.axis);
    if (q.x < qa.x || (q.x == qa.x && q.y < qa.y)) a = p;
    if (q.x > qb.x || (q.x == qb.x && q.y > qb.y)) b = p;
  }
  std::uint32_t c = a;
  double best = 0;
  for (std::uint32_t p : positions) {
    double ar = std::fabs(
        Area2(Project(welded[a], w.axis), Project(welded[b], w.axis), Project(welded[p], w.axis)));
    if (ar > best) {
      best = ar;
      c = p;
    }
  }
  if (best <= 0) return "POSITION";
  Point2 A = Project(welded[a], w.axis), B = Project(welded[b], w.axis),
         C = Project(welded[c], w.axis);
  double det = Area2(A, B, C);
  std::uint32_t va = tables_->vertices[At(w, a)], vb = tables_->vertices[At(w, b)],
                vc = tables_->vertices[At(w, c)];
  // Each position's barycentric coordinates in A, B, C (the same for every element), when
  // an element is not the same everywhere.
  tables_->barycentric.clear();
  auto barycentric = [&]() {
    if (!tables_->barycentric.empty()) return;
    for (std::size_t i = 0; i < w.count; ++i) {
      Point2 q = Project(welded[positions[i]], w.axis);
      tables_->barycentric.push_back(
          {Area2(q, B, C) / det, Area2(A, q, C) / det, Area2(A, B, q) / det});
    }
  };
  // The records' columns: every element but the position, in the order of vd->elements.
  const std::vector<records::GeometryRecords::Column>& columns = rec_.geometries[set.target].others;
  std::size_t column = 0;
  for (const model::VertexElement& e : vd->elements) {
    if (&e == pos) continue;
    const records::GeometryRecords::Column& col = columns[column++];
    // The same bytes at every vertex (a flat region's normal): affine, nothing to decode.
    const std::uint8_t* first = col.at(tables_->vertices[w.first]);
    std::size_t same = 1;
    while (same < w.count && records::GeometryRecords::SameBytes(
                                 col.at(tables_->vertices[w.first + same]), first, col.size))
      ++same;
    if (same == w.count) continue;
    barycentric();
    const int comps = model::TypeInfo(e.type).components;
    const bool f32 = e.type <= model::kFloat4;  // floats decoded here, the rest by the model
    // Component k of vertex v into out[k] (written in place: no array copied per vertex).
    auto decode = [&](std::uint32_t v, double* out) {
      const std::uint8_t* bytes = col.at(v);
      if (f32) {
        for (int k = 0; k < comps; ++k) {
          float f;
          std::memcpy(&f, bytes + 4 * k, sizeof f);
          out[k] = f;
        }
      } else {
        const std::array<double, 4> d = model::DecodeElement(e.type, bytes);
        std::copy_n(d.begin(), comps, out);
      }
    };
    bool constant = e.semantic == model::kBlendIndices || e.semantic == model::kBlendWeights;
    double fa[4], fb[4], fc[4];
    decode(va, fa);
    decode(vb, fb);
    decode(vc, fc);
    std::vector<double>& values = tables_->values;  // comps per position
    values.resize(w.count * static_cast<std::size_t>(comps));
    for (std::size_t i = 0; i < w.count; ++i)
      decode(tables_->vertices[w.first + i], &values[i * comps]);
    double maxabs = 1;
    for (double f : values) maxabs = std::max(maxabs, std::fabs(f));
    const double tol = 4.0 * std::numeric_limits<float>::epsilon() * maxabs;
    for (std::size_t i = 0; i < w.count; ++i) {
      const auto [la, lb, lc] = tables_->barycentric[i];
      for (int k = 0; k < comps; ++k) {
        double f = values[i * comps + k];
        if (constant) {
          if (std::memcmp(&f, &fa[k], sizeof f) != 0) return model::SemanticName(e.semantic);
          continue;
        }
        double pred = la * fa[k] + lb * fb[k] + lc * fc[k];
        if (!(std::fabs(pred - f) <= tol)) {
          return model::SemanticName(e.semantic);
        }
      }
    }
  }
  return {};
}

bool Optimizer::Through(const RegionWork& w, std::size_t i) const {
  const BoundaryInfo& info = tables_->info[i];
  if (info.in_count != 1 || info.out_count != 1) return false;
  const auto& welded = rec_.positions;
  Point2 u = Project(welded[tables_->positions[info.from]], w.axis),
         m = Project(welded[tables_->positions[i]], w.axis),
         v = Project(welded[tables_->positions[info.to]], w.axis);
  return Orient2D(u, m, v) == 0 && (((u.x < m.x && m.x < v.x) || (v.x < m.x && m.x < u.x)) ||
                                    ((u.y < m.y && m.y < v.y) || (v.y < m.y && m.y < u.y)));
}

bool Optimizer::PinIfMinimalPair(const TriangleRecordSet& set,
                                 std::span<const std::uint32_t> region) {
  // Exact mode only: with tolerances the pair is not coplanar, and the full analysis decides.
  if (region.size() != 2 || !options_.exact()) return false;
  // Two triangles x = (p, q, c) and y = (q, p, d) share the edge p-q (one edge only: two
  // would make them one triangle reversed, which does not face the same way), so the region
  // is the quad p-d-q-c with four distinct corners, at its lower bound of two triangles
  // unless p or q lies straight between c and d. Its seam, fold and attribute checks cannot
  // fail (the shared edge's ends have identical attributes, the pair faces one way).
  const TriangleRecord& x = set.records[region[0]];
  int e = 0;
  while (e < 3 && !(x.mergeable[e] && x.neighbour[e] / 3 == region[1])) ++e;
  if (e == 3) return false;
  const TriangleRecord& y = set.records[region[1]];
  const auto& welded = rec_.positions;
  const std::uint32_t p = x.position[e], q = x.position[(e + 1) % 3], c = x.position[(e + 2) % 3],
                      d = y.position[(x.neighbour[e] % 3 + 2) % 3];
  // x's own projection axis: x is not degenerate there, so neither is the plane.
  const int axis = x.axis;
  const Point2 pc = Project(welded[c], axis), pd = Project(welded[d], axis);
  for (std::uint32_t m : {p, q}) {
    const Point2 pm = Project(welded[m], axis);
    if (Orient2D(pc, pm, pd) == 0) return false;  // straight (or worse): the full analysis
  }
  for (std::uint32_t m : {p, q, c, d}) tables_->pinned[m] = 1;
  return true;
}

void Optimizer::ComputeRemovable() {
  std::fill(tables_->incident_active.begin(), tables_->incident_active.end(), 0);
  tables_->blocked = tables_->pinned;
  for (const RegionWork& w : work_) {
    if (w.failed) continue;
    const TriangleRecordSet& set = rec_.submeshes[w.submesh];
    for (std::uint32_t r : w.records)
      for (std::uint32_t p : set.records[r].position) ++tables_->incident_active[p];
    for (std::size_t i = w.first; i < w.first + w.count; ++i) {
      const BoundaryInfo& info = tables_->info[i];
      if (info.in_count == 0 && info.out_count == 0) continue;
      const std::uint32_t p = tables_->positions[i];
      if (!info.through) tables_->blocked[p] = 1;
    }
  }
  for (std::size_t p = 0; p < tables_->removable.size(); ++p)
    tables_->removable[p] = !tables_->blocked[p] && tables_->incident_total[p] > 0 &&
                            tables_->incident_total[p] == tables_->incident_active[p];
}

std::uint64_t Optimizer::LowerBound(const RegionWork& w, std::uint64_t* signature) const {
  // The signature: the removed positions (ascending) hashed as FNV-1a hashes bytes, with its
  // prime, from an arbitrary seed (not FNV's offset basis: any would do). 0 stands for none
  // removed, so a set that hashes to 0 (position 0x12345 alone, say) counts as none: its
  // region keeps its triangles.
  std::uint64_t removed = 0, removed_boundary = 0, hash = 0x12345;
  for (std::size_t i = w.first; i < w.first + w.count; ++i) {
    const std::uint32_t p = tables_->positions[i];
    if (tables_->removable[p]) {
      ++removed;
      if (tables_->info[i].in_count != 0 || tables_->info[i].out_count != 0) ++removed_boundary;
      hash = (hash ^ p) * 0x100000001B3ull;
    }
  }
  if (signature) *signature = removed ? hash : 0;
  // Removing vertices keeps the region's topology, so its Euler characteristic: the V
  // vertices and B boundary edges that stay need 2V - B - 2(V - E + F) triangles.
  std::int64_t v = static_cast<std::int64_t>(w.count - removed);
  std::int64_t b = static_cast<std::int64_t>(w.boundary_count - removed_boundary);
  return static_cast<std::uint64_t>(2 * v - b - 2 * w.euler_characteristic);
}

void Optimizer::Triangulate(RegionWork& w, TriangulateScratch& s) {
  const TriangleRecordSet& set = rec_.submeshes[w.submesh];
  const auto& welded = rec_.positions;
  std::vector<std::uint32_t>& local = s.local;  // by index in the region
  local.assign(w.count, 0xFFFFFFFFu);
  std::vector<Point2>& points = s.points;
  std::vector<std::uint32_t>& global = s.global;  // pool index of each point
  points.clear();
  global.clear();
  // Room for the region's largest case at once (no growth step by step).
  points.reserve(w.count);
  global.reserve(w.count);
  s.segments.reserve(w.boundary_count);
  s.want.reserve(w.boundary_count);
  s.got.reserve(w.boundary_count);
  s.directed.reserve(3 * w.lower_bound);
  s.tri.triangles.reserve(w.lower_bound);
  for (std::size_t i = 0; i < w.count; ++i) {
    const std::uint32_t p = tables_->positions[w.first + i];
    if (tables_->removable[p]) continue;
    local[i] = static_cast<std::uint32_t>(points.size());
    points.push_back(Project(welded[p], w.axis));
    global.push_back(static_cast<std::uint32_t>(w.first + i));
  }
  std::vector<std::pair<std::uint32_t, std::uint32_t>>& segments = s.segments;
  segments.clear();
  for (auto [a, b] : Boundary(w)) {  // pool indices
    if (tables_->removable[tables_->positions[a]]) continue;
    std::size_t guard = 0;
    while (tables_->removable[tables_->positions[b]] && guard++ <= w.boundary_count)
      b = tables_->info[b].to;
    if (tables_->removable[tables_->positions[b]])
      return Fail(w, "a boundary loop lost all its vertices");
    segments.push_back({local[a - w.first], local[b - w.first]});
  }
  w.has_result = false;
  TriangulationResult& tri = s.tri;
  TriangulatePolygon(points, segments, tri);
  if (!tri.ok) return Fail(w, tri.error);
  if (tri.triangles.size() != w.lower_bound)
    return Fail(w, "triangulation has " + std::to_string(tri.triangles.size()) +
                       " triangles, expected n + 2h - 2 = " + std::to_string(w.lower_bound));
  if (tri.triangles.size() >= w.records.size()) return Fail(w, "no fewer triangles than the input");
  // Orientation, degeneracy, directed boundary and area.
  std::vector<std::uint64_t>&want = s.want, &got = s.got, &directed = s.directed;
  want.clear();
  got.clear();
  directed.clear();
  for (auto [a, b] : segments) want.push_back(std::uint64_t{a} << 32 | b);
  double area_new = 0, area_old = 0;
  for (auto& t : tri.triangles) {
    if (w.sign < 0) std::swap(t[1], t[2]);
    if (Orient2D(points[t[0]], points[t[1]], points[t[2]]) != w.sign)
      return Fail(w, "a new triangle is degenerate or flipped");
    area_new += std::fabs(Area2(points[t[0]], points[t[1]], points[t[2]]));
    for (int k = 0; k < 3; ++k) directed.push_back(std::uint64_t{t[k]} << 32 | t[(k + 1) % 3]);
  }
  std::sort(directed.begin(), directed.end());
  directed.erase(std::unique(directed.begin(), directed.end()), directed.end());
  for (std::uint64_t e : directed)
    if (!std::binary_search(directed.begin(), directed.end(), (e << 32) | (e >> 32)))
      got.push_back(e);
  std::sort(want.begin(), want.end());
  if (want != got) return Fail(w, "the new triangles do not have the region's boundary");
  for (std::uint32_t r : w.records) {
    const TriangleRecord& t = set.records[r];
    area_old += std::fabs(Area2(Project(welded[t.position[0]], w.axis),
                                Project(welded[t.position[1]], w.axis),
                                Project(welded[t.position[2]], w.axis)));
  }
  if (std::fabs(area_new - area_old) > 1e-9 * area_old)
    return Fail(w, "area differs (overlapping triangles in the region)");
  w.result.clear();
  w.result.reserve(tri.triangles.size());
  for (const auto& t : tri.triangles)
    w.result.push_back({tables_->vertices[global[t[0]]], tables_->vertices[global[t[1]]],
                        tables_->vertices[global[t[2]]]});
  w.has_result = true;
}

Result<MergeReport> Optimizer::Run(std::chrono::steady_clock::time_point start,
                                   const model::AssetStats& before) {
  report_.triangles_before = before.triangles;
  report_.vertices_before = before.vertices;
  // The tables hold what the thread's last call left: each is assigned or emptied here.
  const std::size_t positions = rec_.positions.size();
  tables_->incident_total.assign(positions, 0);
  tables_->incident_active.assign(positions, 0);
  tables_->blocked.assign(positions, 0);
  tables_->removable.assign(positions, 0);
  tables_->pinned.assign(positions, 0);
  tables_->stamp_of.assign(positions, 0);
  tables_->slot_of.resize(positions);
  tables_->positions.clear();
  tables_->vertices.clear();
  tables_->info.clear();
  tables_->boundary.clear();
  tables_->distinct.clear();
  tables_->keys.clear();
  tables_->barycentric.clear();
  // Reserved, not touched: no page is faulted in beyond what is written.
  std::size_t regions = 0, region_records = 0, largest = 0;
  for (const TriangleRecordSet& set : rec_.submeshes) {
    regions += set.regions.size();
    region_records += set.group2.size();
    for (std::size_t k = 0; k < set.regions.size(); ++k)
      largest = std::max(largest, set.regions[k].size());
  }
  work_.reserve(regions);
  // The per-region scratch, for the largest region's corners.
  tables_->distinct.reserve(3 * largest);
  tables_->keys.reserve(3 * largest);
  tables_->barycentric.reserve(3 * largest);
  tables_->values.reserve(4 * 3 * largest);
  tables_->positions.reserve(3 * region_records);
  tables_->vertices.reserve(3 * region_records);
  tables_->info.reserve(3 * region_records);
  tables_->boundary.reserve(3 * region_records);
  // Every triangle of every submesh counts, whatever its operation.
  for (std::uint32_t s = 0; s < asset_.submeshes.size(); ++s) {
    const model::SubMesh& sm = asset_.submeshes[s];
    const TriangleRecordSet& set = rec_.submeshes[s];
    if (!set.skip_reason.empty()) {
      std::uint16_t op = sm.operation_or_default();
      if (op != model::kPointList && op != model::kLineList && op != model::kLineStrip)
        report_.submeshes_skipped.push_back({s, set.skip_reason});
      const records::GeometryRecords& g = rec_.geometries[set.target];
      if (!g.present) continue;
      for (const auto& t : model::Faces(sm, asset_))
        for (std::uint32_t v : t)
          if (v < g.position.size()) ++tables_->incident_total[g.position[v]];
      continue;
    }
    for (const TriangleRecord& r : set.records)
      for (std::uint32_t p : r.position)
        if (p < positions) ++tables_->incident_total[p];
    for (std::uint32_t k = 0; k < set.regions.size(); ++k) {
      ++report_.regions;
      if (PinIfMinimalPair(set, set.regions[k])) {
        ++report_.regions_unchanged;
        continue;
      }
      RegionWork& w = work_.emplace_back();
      w.submesh = s;
      w.region = k;
      w.records = set.regions[k];
    }
  }
  for (RegionWork& w : work_) Prepare(w);
  for (int iteration = 0;; ++iteration) {
    ComputeRemovable();
    bool new_failure = false;
    std::vector<RegionWork*> todo;
    std::size_t todo_records = 0;
    for (RegionWork& w : work_) {
      if (w.failed) continue;
      std::uint64_t signature = 0;
      w.lower_bound = LowerBound(w, &signature);
      if (signature == 0) {
        w.has_result = false;
        w.removal_signature = 0;
        continue;
      }
      if (w.has_result && signature == w.removal_signature) continue;
      w.removal_signature = signature;
      todo.push_back(&w);
      todo_records += w.records.size();
    }
    // Each region's triangulation reads the shared tables and writes only its own work.
    const unsigned threads = todo_records < kParallelRecords || todo.size() < kParallelRegions
                                 ? 1
                                 : ThreadCount(options_.threads, todo.size());
    WorkerScratch<TriangulateScratch> scratch(threads);
    ParallelFor(todo.size(), threads,
                [&](std::size_t i, unsigned worker) { Triangulate(*todo[i], scratch[worker]); });
    for (const RegionWork* w : todo) new_failure = new_failure || w->failed;
    if (!new_failure) break;
  }
  // Report.
  // The triangles in regions, and the least they can become.
  std::uint64_t in_regions = 0, regions_bound = 0;
  for (RegionWork& w : work_) {
    in_regions += w.records.size();
    if (w.failed) {
      report_.regions_skipped.push_back({w.submesh, w.region,
                                         static_cast<std::uint32_t>(w.records.size()),
                                         std::move(w.reason)});  // (not read again)
      regions_bound += w.lower_bound ? w.lower_bound : w.records.size();
    } else if (w.has_result) {
      ++report_.regions_merged;
      regions_bound += w.result.size();
      report_.max_deviation = std::max(report_.max_deviation, w.deviation);
    } else {
      ++report_.regions_unchanged;
      regions_bound += w.records.size();
    }
  }
  report_.lower_bound_triangles = before.triangles - in_regions + regions_bound;
  if (report_.regions_merged > 0) {
    Apply();
    Compact();
  }
  model::AssetStats after = model::ComputeStats(asset_);
  report_.triangles_after = after.triangles;
  report_.vertices_after = after.vertices;
  report_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report_;
}

void Optimizer::Apply() {
  original_indices_.resize(asset_.submeshes.size());
  std::vector<std::vector<const RegionWork*>> by_submesh(asset_.submeshes.size());
  for (const RegionWork& w : work_) {
    if (by_submesh[w.submesh].empty())
      by_submesh[w.submesh].resize(rec_.submeshes[w.submesh].regions.size(), nullptr);
    if (w.has_result && !w.failed) by_submesh[w.submesh][w.region] = &w;
  }
  for (std::uint32_t s = 0; s < asset_.submeshes.size(); ++s) {
    const auto& merged = by_submesh[s];
    bool any = false;
    for (const RegionWork* w : merged) any = any || w != nullptr;
    if (!any) continue;
    const TriangleRecordSet& set = rec_.submeshes[s];
    model::SubMesh& sm = asset_.submeshes[s];
    std::vector<std::uint32_t> out;
    std::vector<std::uint8_t> emitted(merged.size(), 0);
    const std::vector<std::uint32_t>& idx = sm.index.indices;
    out.reserve(idx.size());  // the merge never adds triangles
    // Per-face data of .3ds sources follow their triangles: a new triangle takes its
    // region's smoothing mask (one per region, see records) and shows only the edges on the
    // region's boundary, as 3ds Max does for a polygon (face flags bits 0-2: C-A, B-C, A-B).
    const bool groups = !sm.smoothing_groups.empty(), flags = !sm.face_flags.empty();
    std::vector<std::uint32_t> out_groups;
    std::vector<std::uint16_t> out_flags;
    for (std::size_t r = 0; r < set.records.size(); ++r) {
      std::int32_t region = set.records[r].region;
      if (region >= 0 && merged[region]) {
        if (!emitted[region]) {
          emitted[region] = 1;
          const auto& result = merged[region]->result;
          std::unordered_set<std::uint64_t> directed;
          if (flags)
            for (const auto& t : result)
              for (int k = 0; k < 3; ++k)
                directed.insert(std::uint64_t{t[k]} << 32 | t[(k + 1) % 3]);
          for (const auto& t : result) {
            out.insert(out.end(), t.begin(), t.end());
            if (groups) out_groups.push_back(sm.smoothing_groups[r]);
            if (flags) {
              auto boundary = [&](int a, int b) {
                return !directed.count(std::uint64_t{t[b]} << 32 | t[a]);
              };
              std::uint16_t f = static_cast<std::uint16_t>(sm.face_flags[r] & ~0x7u);
              if (boundary(2, 0)) f |= 0x1;
              if (boundary(1, 2)) f |= 0x2;
              if (boundary(0, 1)) f |= 0x4;
              out_flags.push_back(f);
            }
          }
        }
        continue;
      }
      out.push_back(idx[3 * r]);
      out.push_back(idx[3 * r + 1]);
      out.push_back(idx[3 * r + 2]);
      if (groups) out_groups.push_back(sm.smoothing_groups[r]);
      if (flags) out_flags.push_back(sm.face_flags[r]);
    }
    if (groups) sm.smoothing_groups = std::move(out_groups);
    if (flags) sm.face_flags = std::move(out_flags);
    // A trailing partial triangle (malformed input) is kept as stored.
    out.insert(out.end(), idx.begin() + static_cast<std::ptrdiff_t>(3 * set.records.size()),
               idx.end());
    original_indices_[s].swap(sm.index.indices);
    sm.index.indices = std::move(out);
  }
  if (asset_.edge_lists) {
    asset_.edge_lists.reset();
    diag_.Warn("edge_lists",
               "edge lists dropped: the optimizer changed the triangles "
               "(Ogre rebuilds them with Mesh::buildEdgeList)");
  }
}

// Removes the vertices the merge left unused (those unused before stay), with every reference
// to them (model::RemoveVertices), and recomputes the bounds when that shrank them.
void Optimizer::Compact() {
  // Welded positions that some vertex still has (every position of a geometry the records
  // cover is one of them), and those of removed vertices.
  std::vector<std::uint8_t> alive(rec_.positions.size(), 0);
  std::vector<std::uint32_t> gone;
  bool lod_dropped = false;
  for (std::size_t t = 0; t <= asset_.submeshes.size(); ++t) {
    const model::GeometryId geometry(static_cast<std::uint16_t>(t));
    const model::VertexData* vd = asset_.Geometry(geometry);
    // (A submesh's own geometry is not what its indices address when it uses the shared one.)
    if (!vd || !rec_.geometries[t].present ||
        (!geometry.shared() && asset_.submeshes[geometry.submesh()].use_shared_vertices))
      continue;
    // A vertex goes when it lost every use: it was a corner of a triangle Apply replaced (of
    // a merged region; every other triangle is kept as it was) and no triangle uses it now.
    std::vector<std::uint8_t> keep(vd->vertex_count, 1);
    for (const RegionWork& w : work_) {
      if (!w.has_result || w.failed || rec_.submeshes[w.submesh].target != t) continue;
      const std::vector<std::uint32_t>& before = original_indices_[w.submesh];
      for (std::uint32_t r : w.records)
        for (std::size_t i = 3 * std::size_t{r}; i < 3 * std::size_t{r} + 3; ++i)
          if (before[i] < vd->vertex_count) keep[before[i]] = 0;
    }
    for (std::size_t s = 0; s < asset_.submeshes.size(); ++s) {
      const model::SubMesh& sm = asset_.submeshes[s];
      if (model::GeometryId::AddressedBy(sm, s) != geometry) continue;
      for (std::uint32_t v : sm.index.indices)
        if (v < vd->vertex_count) keep[v] = 1;
    }
    gone.reserve(gone.size() + vd->vertex_count);  // (reserved pages are not touched)
    const std::vector<std::uint32_t>& position = rec_.geometries[t].position;
    for (std::uint32_t v = 0; v < vd->vertex_count; ++v) {
      if (keep[v])
        alive[position[v]] = 1;
      else
        gone.push_back(position[v]);
    }
    lod_dropped = model::RemoveVertices(asset_, geometry, keep).lod_dropped || lod_dropped;
  }
  if (lod_dropped)
    diag_.Warn("lod", "generated LOD levels dropped: they used vertices the optimizer removed");
  // Only a position no vertex keeps can shrink the bounds, and only one that attains them
  // (every other position is kept by some vertex). Usually there is none: the merge keeps
  // every region's corners. (The records computed the box of all positions.)
  std::erase_if(gone, [&](std::uint32_t p) { return alive[p] != 0; });
  bool shrinks = false;
  for (std::uint32_t p : gone) {
    const Vec3& q = rec_.positions[p];
    for (int k = 0; k < 3; ++k) shrinks = shrinks || q[k] == rec_.lo[k] || q[k] == rec_.hi[k];
    shrinks = shrinks || q[0] * q[0] + q[1] * q[1] + q[2] * q[2] == rec_.radius2;
  }
  if (!shrinks || !asset_.bounds) return;
  // (Of the welded positions, which hold +0 for -0: a box of the asset's vertices could
  // differ from the records' in the sign of a zero.)
  model::PositionBox box(model::BoundsArithmetic::kDouble);
  for (std::size_t i = 0; i < rec_.positions.size(); ++i)
    if (alive[i]) box.Add(rec_.positions[i][0], rec_.positions[i][1], rec_.positions[i][2]);
  bool same = std::sqrt(rec_.radius2) == std::sqrt(box.radius2());
  for (int k = 0; k < 3; ++k) same = same && rec_.lo[k] == box.lo()[k] && rec_.hi[k] == box.hi()[k];
  if (same) return;
  asset_.bounds = box.ToBounds();
  diag_.Note("bounds", "bounds recomputed from the optimized vertices");
}

}  // namespace

Result<MergeReport> Optimize(model::Asset& asset, const MergeOptions& options, Diagnostics& diag) {
  const auto start = std::chrono::steady_clock::now();
  const model::AssetStats before = model::ComputeStats(asset);
  records::RecordOptions ro;
  ro.angle_degrees = options.angle_degrees;
  ro.distance = options.distance;
  ro.threads = options.threads;
  ASSIGN_OR_RETURN(records::AssetRecords rec, records::BuildRecords(asset, ro));
  Optimizer opt(asset, std::move(rec), options, diag);
  return opt.Run(start, before);
}

}  // namespace meshpress::merge
