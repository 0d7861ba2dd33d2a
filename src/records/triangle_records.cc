// SPDX-License-Identifier: GPL-3.0-or-later
// Records, groups and regions. Method: weld positions by their exact decoded values, match
// edges by sorting (position pair, record edge) keys, test each matched pair for the merge
// conditions, and flood-fill (union-find in exact mode; seed-plane growth with tolerances).
#include "src/records/triangle_records.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <map>
#include <numbers>
#include <numeric>
#include <unordered_map>

#include "src/base/parallel.h"
#include "src/merge/triangulate.h"
#include "src/model/vertex_format.h"

namespace meshpress::records {
namespace {

using Vec3 = std::array<double, 3>;
using merge::DominantAxis;
using merge::Project;

std::uint64_t Mix(std::uint64_t h) {
  h ^= h >> 33;
  h *= 0xFF51AFD7ED558CCDull;
  h ^= h >> 33;
  h *= 0xC4CEB9FE1A85EC53ull;
  return h ^ (h >> 33);
}

// Below this many indices in all, the records are built on one thread.
constexpr std::size_t kParallelIndices = 60000;

// Open addressing over dense ids (no node per entry): the caller gives each key's hash and
// says whether a stored id has the key.
class IdTable {
 public:
  explicit IdTable(std::size_t n) {
    std::size_t cap = 16;
    while (cap < n + n / 2) cap <<= 1;  // load at most 2/3
    slots_.assign(cap, kEmpty);
    mask_ = cap - 1;
  }
  // The id stored for the key, or `id` after storing it.
  template <class Equal>
  std::uint32_t FindOrInsert(std::uint64_t hash, std::uint32_t id, Equal equal) {
    for (std::size_t i = Mix(hash) & mask_;; i = (i + 1) & mask_) {
      if (slots_[i] == kEmpty) {
        slots_[i] = id;
        return id;
      }
      if (equal(slots_[i])) return slots_[i];
    }
  }

 private:
  static constexpr std::uint32_t kEmpty = 0xFFFFFFFFu;
  std::vector<std::uint32_t> slots_;
  std::size_t mask_ = 0;
};

// Positions weld by value: x + 0 is x but for -0, which becomes +0, and a signalling NaN,
// which becomes quiet (as the conversion of a float to double makes it); then equal values
// have equal bits, and so do NaNs that the conversion to double makes equal. (IEEE
// arithmetic: not under -ffast-math, which would drop the addition.)
template <class T>
T Canonical(T x) {
  return x + T{0};
}

// Which corners of `target` move in a pose or a morph keyframe.
void MarkMoving(const model::Asset& asset, std::uint16_t target, const model::VertexData& vd,
                const model::VertexElement& pos, std::vector<std::uint8_t>& moves) {
  auto mark = [&](std::uint32_t v) {
    if (moves.empty()) moves.assign(vd.vertex_count, 0);
    moves[v] = 1;
  };
  if (asset.poses)
    for (const model::Pose& pose : *asset.poses) {
      if (pose.target != target) continue;
      for (const model::PoseVertex& pv : pose.vertices)
        if (pv.index < vd.vertex_count) mark(pv.index);
    }
  if (!asset.animations) return;
  const model::VertexElement* normal = vd.FindElement(model::kNormal);
  for (const model::Animation& anim : *asset.animations)
    for (const model::AnimationTrack& track : anim.tracks) {
      if (track.target != target || track.type != 1) continue;
      for (const model::Keyframe& kf : track.keyframes) {
        if (kf.kind != model::kMorphKeyframeChunk) continue;
        std::size_t stride = kf.includes_normals.value_or(false) ? 6 : 3;
        if (kf.morph.size() != stride * vd.vertex_count) {
          moves.assign(vd.vertex_count, 1);  // cannot tell: freeze all
          return;
        }
        for (std::uint32_t v = 0; v < vd.vertex_count; ++v) {
          const Float32* m = &kf.morph[stride * v];
          bool moved = false;
          const std::array<double, 4> base =
              model::DecodeElement(pos.type, vd.ElementBytes(pos, v));
          for (int k = 0; k < 3; ++k) moved = moved || static_cast<double>(m[k].value) != base[k];
          if (stride == 6) {
            std::array<double, 4> n{};
            if (normal) n = model::DecodeElement(normal->type, vd.ElementBytes(*normal, v));
            for (int k = 0; k < 3; ++k)
              moved = moved || static_cast<double>(m[3 + k].value) != n[k];
          }
          if (moved) mark(v);
        }
      }
    }
}

struct UnionFind {
  std::vector<std::uint32_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  std::uint32_t Find(std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void Unite(std::uint32_t a, std::uint32_t b) {
    a = Find(a);
    b = Find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

// Scratch of the edge matching, reused from submesh to submesh.
struct EdgeScratch {
  std::vector<std::uint32_t> table, partner, pairs;  // hashed
  std::vector<std::uint64_t> keys;
  std::vector<std::uint32_t> local, seen, corner, start;  // sorted (local: all kNone between)
  std::vector<std::uint64_t> edges;
  std::size_t Bytes() const {
    return CapacityBytes(table, partner, pairs, keys, local, seen, corner, start, edges);
  }
};
// The calling thread keeps its scratch for the next call while it is at most this big.
constexpr std::size_t kKeptScratchBytes = std::size_t{1} << 18;

constexpr std::uint32_t kNone = 0xFFFFFFFFu;

// The two edge matchings below give the same result: they call link(x, y) once for every
// pair of record edges x < y (as record * 3 + edge) that are the only two eligible records'
// edges between their two welded ends, in some order.

// In a hash table keyed by the two ends, each slot holding the first edge with its key,
// which is paired with the second. Fewer passes than the lists and fewer mispredicted
// branches: faster while the table is small (see RecordOptions).
template <class Link>
void MatchEdgesHashed(std::vector<TriangleRecord>& records, EdgeScratch& s, Link link) {
  const std::size_t n = records.size();
  // Sparse: at most 3n distinct edges (unconnected triangles), so the load stays below 3/8,
  // and a closed surface's 1.5n below 3/16 (measured: 4n slots 5% slower on 1,000 triangles).
  const int bits = static_cast<int>(std::bit_width(std::max<std::size_t>(16, 8 * n) - 1));
  s.table.assign(std::size_t{1} << bits, 0);
  const std::size_t mask = s.table.size() - 1;
  // Edges are numbered from 1 here (0: none). Per edge: its key (lower end, upper end) and,
  // for the first on a key, the second (itself once a third came). Whether an edge is the
  // first or the second on its key is a coin toss for a branch predictor, so neither
  // decision branches: none's key is set to the one sought (a probe stops at an empty slot
  // or the key's), and none's partner is scratch.
  s.keys.resize(3 * n + 1);
  s.partner.assign(3 * n + 1, 0);
  s.pairs.resize(3 * n / 2 + 1);
  std::size_t pairs = 0;
  auto key_of = [](std::uint32_t a, std::uint32_t b) {  // (min, max) without a branch
    const std::uint32_t swap = (a ^ b) & (0u - static_cast<std::uint32_t>(b < a));
    return std::uint64_t{a ^ swap} << 32 | (b ^ swap);
  };
  for (std::uint32_t r = 0; r < n; ++r) {
    const TriangleRecord& rec = records[r];
    if (!rec.eligible) continue;
    const std::array<std::uint32_t, 3>& q = rec.position;
    const std::uint64_t keys[3] = {key_of(q[0], q[1]), key_of(q[1], q[2]), key_of(q[2], q[0])};
    for (std::uint32_t e = 0; e < 3; ++e) {
      const std::uint64_t key = keys[e];
      const std::uint32_t x = 3 * r + e + 1;
      s.keys[x] = s.keys[0] = key;
      std::size_t i = (key * 0x9E3779B97F4A7C15ull) >> (64 - bits);
      while (s.keys[s.table[i]] != key) i = (i + 1) & mask;
      const std::uint32_t first = s.table[i];  // 0: x is the first
      s.table[i] = first != 0 ? first : x;
      const std::uint32_t old = s.partner[first];
      const std::uint32_t second = 0u - static_cast<std::uint32_t>(old == 0);  // (a mask)
      s.partner[first] = first ^ ((x ^ first) & second);
      s.pairs[pairs] = first - 1;
      pairs += (first != 0) & (old == 0);
    }
  }
  for (std::size_t k = 0; k < pairs; ++k) {
    const std::uint32_t x = s.pairs[k] + 1, y = s.partner[x];
    if (y != x) link(x - 1, y - 1);
  }
}

// Each record edge listed under its lower end (a counting sort), then within each list the
// edges with the same other end (sorted). The lists follow the positions' order, usually the
// surface's, so their accesses are mostly sequential where a hash table's are random.
// Positions get dense ids local to the submesh (`corner`, per record corner), so the lists
// cost the submesh's size, not the asset's; unless the asset has no more positions than the
// submesh has corners (one submesh, say): then the positions themselves serve.
template <class Link>
void MatchEdgesSorted(std::vector<TriangleRecord>& records, std::size_t positions, EdgeScratch& s,
                      Link link) {
  const std::uint32_t n = static_cast<std::uint32_t>(records.size());
  std::vector<std::uint32_t>& corner = s.corner;
  corner.assign(3 * std::size_t{n}, 0);
  std::uint32_t locals = 0;
  if (positions <= 3 * std::size_t{n}) {
    locals = static_cast<std::uint32_t>(positions);
    for (std::uint32_t r = 0; r < n; ++r)
      if (records[r].eligible)
        for (std::uint32_t k = 0; k < 3; ++k) corner[3 * r + k] = records[r].position[k];
  } else {
    if (s.local.size() < positions) s.local.assign(positions, kNone);
    for (std::uint32_t r = 0; r < n; ++r)
      if (records[r].eligible)
        for (std::uint32_t k = 0; k < 3; ++k) {
          std::uint32_t& l = s.local[records[r].position[k]];
          if (l == kNone) {
            l = locals++;
            s.seen.push_back(records[r].position[k]);
          }
          corner[3 * r + k] = l;
        }
    for (std::uint32_t p : s.seen) s.local[p] = kNone;
    s.seen.clear();
  }
  auto lower = [&](std::uint32_t r, std::uint32_t e) {
    return std::min(corner[3 * r + e], corner[3 * r + (e + 1) % 3]);
  };
  // (start[p] ends as the first entry of position p's list, start[p + 1] one past its last.)
  std::vector<std::uint32_t>& start = s.start;
  start.assign(std::size_t{locals} + 1, 0);
  for (std::uint32_t r = 0; r < n; ++r)
    if (records[r].eligible)
      for (std::uint32_t e = 0; e < 3; ++e) ++start[lower(r, e)];
  for (std::size_t i = 1; i + 1 < start.size(); ++i) start[i] += start[i - 1];
  if (start.size() > 1) start.back() = start[start.size() - 2];
  // Each entry: the edge's other end (high half) and the edge (low half), so that a list is
  // grouped by sorting it, without looking anything up.
  s.edges.resize(start.back());
  for (std::uint32_t r = n; r-- > 0;)
    if (records[r].eligible)
      for (std::uint32_t e = 3; e-- > 0;) {
        const std::uint64_t upper = std::max(corner[3 * r + e], corner[3 * r + (e + 1) % 3]);
        s.edges[--start[lower(r, e)]] = upper << 32 | (3 * r + e);
      }
  for (std::size_t p = 0; p + 1 < start.size(); ++p) {
    std::uint64_t* const b = s.edges.data() + start[p];
    const std::size_t count = start[p + 1] - start[p];
    if (count < 2) continue;
    if (count <= 16) {  // insertion sort, shifting (swaps of neighbours stall on stores)
      for (std::size_t i = 1; i < count; ++i) {
        const std::uint64_t v = b[i];
        std::size_t j = i;
        for (; j > 0 && v < b[j - 1]; --j) b[j] = b[j - 1];
        b[j] = v;
      }
    } else {
      std::sort(b, b + count);
    }
    for (std::size_t i = 0; i < count;) {
      std::size_t j = i + 1;
      while (j < count && b[j] >> 32 == b[i] >> 32) ++j;
      if (j - i == 2) link(static_cast<std::uint32_t>(b[i]), static_cast<std::uint32_t>(b[i + 1]));
      i = j;
    }
  }
}

}  // namespace

std::vector<std::array<std::uint32_t, 3>> SubmeshTriangles(const model::SubMesh& sm,
                                                           const model::Asset& asset) {
  std::vector<std::array<std::uint32_t, 3>> out;
  const model::VertexData* vd = asset.GeometryOf(sm);
  std::vector<std::uint32_t> seq = sm.index.indices;
  if (seq.empty() && vd) {
    seq.resize(vd->vertex_count);
    std::iota(seq.begin(), seq.end(), 0u);
  }
  switch (sm.operation_or_default()) {
    case model::kTriangleList:
      for (std::size_t i = 0; i + 2 < seq.size(); i += 3)
        out.push_back({seq[i], seq[i + 1], seq[i + 2]});
      break;
    case model::kTriangleStrip:
      for (std::size_t i = 0; i + 2 < seq.size(); ++i) {
        if (i % 2 == 0)
          out.push_back({seq[i], seq[i + 1], seq[i + 2]});
        else
          out.push_back({seq[i + 1], seq[i], seq[i + 2]});
      }
      break;
    case model::kTriangleFan:
      for (std::size_t i = 1; i + 1 < seq.size(); ++i) out.push_back({seq[0], seq[i], seq[i + 1]});
      break;
    default:
      break;
  }
  return out;
}

Result<AssetRecords> BuildRecords(const model::Asset& asset, const RecordOptions& requested) {
  const RecordOptions options = requested.Resolved();
  AssetRecords out;
  std::size_t all_vertices = 0;
  for (std::size_t t = 0; t <= asset.submeshes.size(); ++t)
    if (const model::VertexData* vd = asset.TargetGeometry(static_cast<std::uint16_t>(t)))
      all_vertices += vd->vertex_count;
  IdTable welded(all_vertices);
  out.positions.reserve(all_vertices);  // reserved pages cost nothing until written
  std::map<std::vector<std::pair<std::uint16_t, std::uint32_t>>, std::uint32_t> skins;
  out.geometries.resize(asset.submeshes.size() + 1);
  for (std::size_t t = 0; t < out.geometries.size(); ++t) {
    const model::VertexData* vd = asset.TargetGeometry(static_cast<std::uint16_t>(t));
    if (vd == nullptr) continue;
    const model::VertexElement* pos = vd->FindElement(model::kPosition);
    if (pos == nullptr) continue;
    bool complete = true;
    for (const model::VertexElement& e : vd->elements) {
      const model::VertexBuffer* b = vd->FindBuffer(e.source);
      if (!model::TypeInfo(e.type).known() || b == nullptr ||
          b->data.size() < std::size_t{b->vertex_size} * vd->vertex_count ||
          e.offset + model::TypeInfo(e.type).size > b->vertex_size)
        complete = false;
    }
    if (!complete) continue;
    GeometryRecords& g = out.geometries[t];
    g.present = true;
    g.position.resize(vd->vertex_count);
    // Skins: sorted (bone, weight bits) per vertex.
    const std::vector<model::BoneAssignment>& bas =
        t == 0 ? asset.shared_bone_assignments : asset.submeshes[t - 1].bone_assignments;
    if (!bas.empty()) {
      g.skin.assign(vd->vertex_count, 0);
      std::vector<std::vector<std::pair<std::uint16_t, std::uint32_t>>> per(vd->vertex_count);
      for (const model::BoneAssignment& ba : bas)
        if (ba.vertex < vd->vertex_count) per[ba.vertex].push_back({ba.bone, ba.weight.bits()});
      for (std::uint32_t v = 0; v < vd->vertex_count; ++v) {
        if (per[v].empty()) continue;
        std::sort(per[v].begin(), per[v].end());
        auto [it, added] = skins.emplace(per[v], static_cast<std::uint32_t>(skins.size() + 1));
        g.skin[v] = it->second;
      }
    }
    // Direct access to each element (the buffers were checked complete above).
    using Column = GeometryRecords::Column;
    auto column = [&](const model::VertexElement& e) {
      const model::VertexBuffer* b = vd->FindBuffer(e.source);
      return Column{b->data.data() + e.offset, b->vertex_size, model::TypeInfo(e.type).size};
    };
    const Column pc = column(*pos);
    // (In locals: the positions' stores would keep the members in memory.)
    double lo[3] = {out.lo[0], out.lo[1], out.lo[2]}, hi[3] = {out.hi[0], out.hi[1], out.hi[2]},
           radius2 = out.radius2;
    for (std::uint32_t v = 0; v < vd->vertex_count; ++v) {
      std::array<double, 3> p;  // canonical: equal values, equal bits
      std::uint64_t hash;       // (the table mixes it)
      if (pos->type == model::kFloat3) {
        float f[3];
        std::memcpy(f, pc.at(v), sizeof f);
        std::uint32_t u[3];  // (the float bits: without the conversion on the hash's path)
        for (int k = 0; k < 3; ++k) {
          f[k] = Canonical(f[k]);
          u[k] = std::bit_cast<std::uint32_t>(f[k]);
        }
        p = {f[0], f[1], f[2]};
        hash = (std::uint64_t{u[0]} << 32 | u[1]) ^ (std::uint64_t{u[2]} * 0x9E3779B97F4A7C15ull);
      } else {
        const std::array<double, 4> d = model::DecodeElement(pos->type, pc.at(v));
        p = {Canonical(d[0]), Canonical(d[1]), Canonical(d[2])};
        auto bits = [](double x) { return std::bit_cast<std::uint64_t>(x); };
        hash = bits(p[0]) ^ std::rotl(bits(p[1]), 21) ^ std::rotl(bits(p[2]), 42);
      }
      const std::uint32_t id = welded.FindOrInsert(
          hash, static_cast<std::uint32_t>(out.positions.size()), [&](std::uint32_t other) {
            return std::memcmp(&out.positions[other], &p, sizeof p) == 0;
          });
      if (id == out.positions.size()) {
        out.positions.push_back({p[0], p[1], p[2]});
        for (int k = 0; k < 3; ++k) {
          lo[k] = std::min(lo[k], p[k]);
          hi[k] = std::max(hi[k], p[k]);
        }
        radius2 = std::max(radius2, p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
      }
      g.position[v] = id;
    }
    out.lo = {lo[0], lo[1], lo[2]};
    out.hi = {hi[0], hi[1], hi[2]};
    out.radius2 = radius2;
    for (const model::VertexElement& e : vd->elements)
      if (&e != pos) g.others.push_back(column(e));
    MarkMoving(asset, static_cast<std::uint16_t>(t), *vd, *pos, g.moves);
  }

  const double cos_limit = std::cos(options.angle_degrees * std::numbers::pi / 180.0);
  const bool exact = options.exact();
  // Per submesh, independently (in parallel for big meshes): records, neighbours, regions.
  out.submeshes.resize(asset.submeshes.size());
  auto build = [&](std::uint32_t s, EdgeScratch& scratch) {
    const model::SubMesh& sm = asset.submeshes[s];
    TriangleRecordSet& set = out.submeshes[s];
    set.submesh = s;
    set.target = sm.use_shared_vertices ? 0 : static_cast<std::uint16_t>(s + 1);
    const GeometryRecords& g = out.geometries[set.target];
    if (sm.operation_or_default() != model::kTriangleList)
      set.skip_reason = "operation " + model::OperationName(sm.operation_or_default()) +
                        " is not a triangle list";
    else if (!g.present)
      set.skip_reason = "geometry without a readable position element";
    else if (sm.index.indices.empty())
      set.skip_reason = "no index buffer";
    else if ((!sm.smoothing_groups.empty() &&
              sm.smoothing_groups.size() != sm.index.indices.size() / 3) ||
             (!sm.face_flags.empty() && sm.face_flags.size() != sm.index.indices.size() / 3))
      set.skip_reason = "per-face 3DS smoothing groups / flags do not match the triangles";
    if (!set.skip_reason.empty()) return;
    const std::vector<std::uint32_t>& idx = sm.index.indices;
    const std::size_t n = idx.size() / 3;
    set.records.resize(n);
    for (std::size_t r = 0; r < n; ++r) {
      TriangleRecord& rec = set.records[r];
      bool valid = true;
      const std::uint32_t* v = &idx[3 * r];
      for (int k = 0; k < 3; ++k) {
        if (v[k] >= g.position.size()) {
          valid = false;
          rec.position[k] = 0xFFFFFFFFu;
        } else {
          rec.position[k] = g.position[v[k]];
          if (g.Moves(v[k])) valid = false;
        }
      }
      if (valid) {
        const Vec3 &a = out.positions[rec.position[0]], &b = out.positions[rec.position[1]],
                   &c = out.positions[rec.position[2]];
        Vec3 nrm = TriangleNormal(a, b, c);
        const int axis = DominantAxis(nrm);
        rec.axis = static_cast<std::uint8_t>(axis);
        // Orient2D of the projection, its filter first on the products the normal's
        // component along the axis is made of (relative to a: shared with the normal's).
        const int i = merge::kOtherAxes[axis][0], j = merge::kOtherAxes[axis][1];
        int sign =
            merge::Orient2DFilter((b[i] - a[i]) * (c[j] - a[j]), (b[j] - a[j]) * (c[i] - a[i]));
        if (sign == 0) sign = merge::Orient2D(Project(a, axis), Project(b, axis), Project(c, axis));
        rec.orientation = static_cast<std::int8_t>(sign);
        valid = rec.orientation != 0;
        valid = valid && g.SkinOf(v[0]) == g.SkinOf(v[1]) && g.SkinOf(v[0]) == g.SkinOf(v[2]);
      }
      rec.eligible = valid;
    }
    // The merge conditions of neighbours x, edge e of record r (the lower), and y, edge f of
    // record t: attributes continuous (the same attributes and skin at both ends: x's corner
    // e sits where y's f+1; a record's corners share one skin), one 3DS smoothing mask (a
    // region keeps one), the same plane and the same facing.
    static constexpr std::uint32_t kNext[3] = {1, 2, 0}, kLast[3] = {2, 0, 1};
    auto mergeable = [&](std::uint32_t r, std::uint32_t e, std::uint32_t t, std::uint32_t f) {
      if (!g.SameAttributes(idx[3 * r + e], idx[3 * t + kNext[f]]) ||
          !g.SameAttributes(idx[3 * r + kNext[e]], idx[3 * t + f]) ||
          (!sm.smoothing_groups.empty() && sm.smoothing_groups[r] != sm.smoothing_groups[t]))
        return false;
      const TriangleRecord &rx = set.records[r], &ry = set.records[t];
      const Vec3& p = out.positions[rx.position[e]];
      const Vec3& q = out.positions[rx.position[kNext[e]]];
      const Vec3& c = out.positions[rx.position[kLast[e]]];
      const Vec3& d = out.positions[ry.position[kLast[f]]];
      // A projection in which x is not degenerate: exactly coplanar, y is not either.
      int axis = rx.axis;
      if (exact) {
        if (merge::Orient3D(p, q, c, d) != 0) return false;
      } else {
        Vec3 nx = TriangleNormal(p, q, c);
        axis = DominantAxis(nx);
        Vec3 ny = TriangleNormal(q, p, d);
        double lx = std::sqrt(nx[0] * nx[0] + nx[1] * nx[1] + nx[2] * nx[2]);
        double ly = std::sqrt(ny[0] * ny[0] + ny[1] * ny[1] + ny[2] * ny[2]);
        double cosang = (nx[0] * ny[0] + nx[1] * ny[1] + nx[2] * ny[2]) / (lx * ly);
        if (!(cosang >= cos_limit - 1e-15)) return false;
      }
      // Same facing: c and d on opposite sides of P->Q in the plane. In a record's own
      // projection the sides are its orientation: (p, q, c) is x's corners rotated, (q, p, d)
      // y's.
      const int side_c =
          axis == rx.axis ? rx.orientation
                          : merge::Orient2D(Project(p, axis), Project(q, axis), Project(c, axis));
      const int side_d =
          axis == ry.axis ? -ry.orientation
                          : merge::Orient2D(Project(p, axis), Project(q, axis), Project(d, axis));
      return side_c * side_d < 0;
    };
    // Edge matching: neighbours are pairs of edges, the only two between their ends, in
    // opposite directions (they start at different ends), of two records. Exact mode:
    // regions are the classes of mergeable pairs, united as they are found (a class's root
    // is its lowest record whatever the order).
    UnionFind uf(exact ? n : 0);
    auto link = [&](std::uint32_t x, std::uint32_t y) __attribute__((always_inline)) {
      const std::uint32_t r = x / 3, e = x - 3 * r, t = y / 3, f = y - 3 * t;
      TriangleRecord &rx = set.records[r], &ry = set.records[t];
      if (r == t || rx.position[e] == ry.position[f]) return;
      rx.neighbour[e] = y;
      ry.neighbour[f] = x;
      const bool m = mergeable(r, e, t, f);
      rx.mergeable[e] = ry.mergeable[f] = m;
      if (m && exact) uf.Unite(r, t);
    };
    if (n <= options.hashed_edge_records)
      MatchEdgesHashed(set.records, scratch, link);
    else
      MatchEdgesSorted(set.records, out.positions.size(), scratch, link);
    // Regions.
    std::vector<std::uint32_t> root;
    if (exact) {
      for (std::uint32_t r = 0; r < n; ++r) uf.parent[r] = uf.Find(r);
      root = std::move(uf.parent);
    } else {
      // Grow from seeds against the seed's plane so that deviations cannot accumulate.
      root.assign(n, kNone);
      std::vector<std::uint32_t> stack;
      for (std::uint32_t seed = 0; seed < n; ++seed) {
        if (root[seed] != kNone) continue;
        root[seed] = seed;
        const TriangleRecord& sr = set.records[seed];
        if (!sr.eligible) continue;
        const Vec3& a = out.positions[sr.position[0]];
        Vec3 nn = TriangleNormal(a, out.positions[sr.position[1]], out.positions[sr.position[2]]);
        double len = std::sqrt(nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]);
        for (double& c : nn) c /= len;
        stack.assign(1, seed);
        while (!stack.empty()) {
          std::uint32_t r = stack.back();
          stack.pop_back();
          for (std::uint32_t e = 0; e < 3; ++e) {
            if (!set.records[r].mergeable[e]) continue;
            std::uint32_t y = set.records[r].neighbour[e] / 3;
            if (root[y] != kNone) continue;
            const TriangleRecord& ry = set.records[y];
            Vec3 ny = TriangleNormal(out.positions[ry.position[0]], out.positions[ry.position[1]],
                                     out.positions[ry.position[2]]);
            double ly = std::sqrt(ny[0] * ny[0] + ny[1] * ny[1] + ny[2] * ny[2]);
            bool ok = (nn[0] * ny[0] + nn[1] * ny[1] + nn[2] * ny[2]) / ly >= cos_limit - 1e-15;
            for (int k = 0; k < 3 && ok; ++k) {
              const Vec3& p = out.positions[ry.position[k]];
              double dist =
                  std::fabs((p[0] - a[0]) * nn[0] + (p[1] - a[1]) * nn[1] + (p[2] - a[2]) * nn[2]);
              ok = dist <= options.distance;
            }
            if (!ok) continue;
            root[y] = seed;
            stack.push_back(y);
          }
        }
      }
    }
    std::vector<std::uint32_t> size(n, 0);
    for (std::uint32_t r = 0; r < n; ++r) ++size[root[r]];
    {
      std::size_t in_regions = 0;
      for (std::uint32_t r = 0; r < n; ++r) in_regions += size[root[r]] >= 2;
      set.group1.reserve(n - in_regions);
      set.group2.reserve(in_regions);
    }
    std::vector<std::int32_t> region_of_root(n, -1);
    std::uint32_t regions = 0;
    for (std::uint32_t r = 0; r < n; ++r) {
      std::uint32_t rt = root[r];
      if (size[rt] < 2) {
        set.group1.push_back(r);
        continue;
      }
      if (region_of_root[rt] < 0) region_of_root[rt] = static_cast<std::int32_t>(regions++);
      set.records[r].region = region_of_root[rt];
      set.group2.push_back(r);
    }
    set.regions.Assign(set.records, regions);
    // In tolerance mode a neighbour may be mergeable yet in another region: not an interior
    // edge then. (In exact mode mergeable neighbours are united.)
    if (!exact)
      for (TriangleRecord& rec : set.records)
        for (std::uint32_t e = 0; e < 3; ++e)
          if (rec.mergeable[e] && set.records[rec.neighbour[e] / 3].region != rec.region)
            rec.mergeable[e] = false;
  };
  // Biggest submeshes first, taken by whichever thread is free: the result does not depend
  // on the schedule. Threads only where they pay for their start.
  std::vector<std::uint32_t> order(asset.submeshes.size());
  std::iota(order.begin(), order.end(), 0u);
  auto size_of = [&](std::uint32_t s) { return asset.submeshes[s].index.indices.size(); };
  std::stable_sort(order.begin(), order.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return size_of(a) > size_of(b); });
  std::size_t indices = 0;
  for (const model::SubMesh& sm : asset.submeshes) indices += sm.index.indices.size();
  const unsigned threads =
      indices < kParallelIndices ? 1 : ThreadCount(options.threads, order.size());
  thread_local EdgeScratch kept;  // the calling thread's, from call to call while small
  std::vector<EdgeScratch> scratch(threads - 1);
  try {
    ParallelFor(order.size(), threads, [&](std::size_t k, unsigned worker) {
      build(order[k], worker == 0 ? kept : scratch[worker - 1]);
    });
  } catch (...) {
    kept = EdgeScratch{};  // (`local` may be left marked)
    throw;
  }
  if (kept.Bytes() > kKeptScratchBytes) kept = EdgeScratch{};
  return out;
}

void RegionList::Assign(const std::vector<TriangleRecord>& records, std::uint32_t regions) {
  start_.assign(std::size_t{regions} + 1, 0);
  for (const TriangleRecord& rec : records)
    if (rec.region >= 0) ++start_[static_cast<std::size_t>(rec.region) + 1];
  for (std::size_t k = 1; k < start_.size(); ++k) start_[k] += start_[k - 1];
  records_.resize(start_.back());
  std::vector<std::uint32_t> next(start_.begin(), start_.end() - 1);
  for (std::uint32_t r = 0; r < records.size(); ++r)
    if (records[r].region >= 0) records_[next[static_cast<std::size_t>(records[r].region)]++] = r;
}

std::vector<std::vector<std::uint32_t>> BoundaryLoops(const TriangleRecordSet& set,
                                                      std::uint32_t region) {
  std::unordered_multimap<std::uint32_t, std::uint32_t> next;
  for (std::uint32_t r : set.regions[region]) {
    const TriangleRecord& rec = set.records[r];
    for (std::uint32_t e = 0; e < 3; ++e) {
      if (rec.has_neighbour(static_cast<int>(e)) &&
          set.records[rec.neighbour[e] / 3].region == rec.region)
        continue;
      next.emplace(rec.position[e], rec.position[(e + 1) % 3]);
    }
  }
  std::vector<std::vector<std::uint32_t>> loops;
  while (!next.empty()) {
    auto it = next.begin();
    std::uint32_t start = it->first;
    std::vector<std::uint32_t> loop{start};
    std::uint32_t cur = it->second;
    next.erase(it);
    while (cur != start) {
      loop.push_back(cur);
      auto nit = next.find(cur);
      if (nit == next.end()) break;  // open chain (cannot happen for a closed region)
      cur = nit->second;
      next.erase(nit);
    }
    loops.push_back(std::move(loop));
  }
  std::sort(loops.begin(), loops.end(),
            [](const auto& a, const auto& b) { return a.size() > b.size(); });
  return loops;
}

}  // namespace meshpress::records
