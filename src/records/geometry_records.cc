// SPDX-License-Identifier: GPL-3.0-or-later
// The records' per-vertex tables. Method: positions weld by their exact decoded values (as
// canonical bits, in an open-addressing table of dense ids), bone-assignment sets by their
// sorted (bone, weight bits) lists, and every other element is read in place.
#include "src/records/geometry_records.h"

#include <algorithm>
#include <bit>
#include <cstring>
#include <map>
#include <span>
#include <utility>
#include <vector>

#include "src/model/vertex_format.h"

namespace meshpress::records {
namespace {

using Vec3 = std::array<double, 3>;
// A vertex's bone assignments as sorted (bone, weight bits), and its id (from 1), asset-wide.
using SkinSets = std::map<std::vector<std::pair<std::uint16_t, std::uint32_t>>, std::uint32_t>;

std::uint64_t Mix(std::uint64_t h) {
  h ^= h >> 33;
  h *= 0xFF51AFD7ED558CCDull;
  h ^= h >> 33;
  h *= 0xC4CEB9FE1A85EC53ull;
  return h ^ (h >> 33);
}

// Open addressing over dense ids (no node per entry): the caller gives each key's hash (mixed
// here, so it need not be) and says whether a stored id has the key.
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

// Every element of a known type and inside a buffer that holds every vertex: the columns can
// then be read without a check.
bool Complete(const model::VertexData& vd) {
  for (const model::VertexElement& e : vd.elements) {
    const model::VertexBuffer* b = vd.FindBuffer(e.source);
    if (!model::TypeInfo(e.type).known() || b == nullptr ||
        b->data.size() < std::size_t{b->vertex_size} * vd.vertex_count ||
        e.offset + model::TypeInfo(e.type).size > b->vertex_size)
      return false;
  }
  return true;
}

// Direct access to element `e` of a complete geometry.
GeometryRecords::Column ColumnOf(const model::VertexData& vd, const model::VertexElement& e) {
  const model::VertexBuffer* b = vd.FindBuffer(e.source);
  return {b->data.data() + e.offset, b->vertex_size, model::TypeInfo(e.type).size};
}

// Per vertex of the geometry the id of its bone-assignment set in `sets` (added when new);
// `skin` stays empty when the geometry has no assignment.
void AssignSkins(const std::vector<model::BoneAssignment>& assignments, std::uint32_t vertices,
                 SkinSets& sets, std::vector<std::uint32_t>& skin) {
  if (assignments.empty()) return;
  skin.assign(vertices, 0);
  std::vector<std::vector<std::pair<std::uint16_t, std::uint32_t>>> per(vertices);
  for (const model::BoneAssignment& ba : assignments)
    if (ba.vertex < vertices) per[ba.vertex].push_back({ba.bone, ba.weight.bits()});
  for (std::uint32_t v = 0; v < vertices; ++v) {
    if (per[v].empty()) continue;
    std::sort(per[v].begin(), per[v].end());
    auto [it, added] = sets.emplace(per[v], static_cast<std::uint32_t>(sets.size() + 1));
    skin[v] = it->second;
  }
}

// Per vertex of `vd` the id of its canonical position in `positions`, appended when new.
void WeldPositions(const model::VertexData& vd, const model::VertexElement& pos, IdTable& welded,
                   std::vector<Vec3>& positions, std::vector<std::uint32_t>& ids) {
  const GeometryRecords::Column column = ColumnOf(vd, pos);
  for (std::uint32_t v = 0; v < vd.vertex_count; ++v) {
    Vec3 p;
    std::uint64_t hash;
    if (pos.type == model::kFloat3) {
      float f[3];
      std::memcpy(f, column.at(v), sizeof f);
      // Hashed from the float bits, so that the hash does not wait for the conversion.
      std::uint32_t u[3];
      for (int k = 0; k < 3; ++k) {
        f[k] = Canonical(f[k]);
        u[k] = std::bit_cast<std::uint32_t>(f[k]);
      }
      p = {f[0], f[1], f[2]};
      hash = (std::uint64_t{u[0]} << 32 | u[1]) ^ (std::uint64_t{u[2]} * 0x9E3779B97F4A7C15ull);
    } else {
      const std::array<double, 4> d = model::DecodeElement(pos.type, column.at(v));
      p = {Canonical(d[0]), Canonical(d[1]), Canonical(d[2])};
      auto bits = [](double x) { return std::bit_cast<std::uint64_t>(x); };
      hash = bits(p[0]) ^ std::rotl(bits(p[1]), 21) ^ std::rotl(bits(p[2]), 42);
    }
    const std::uint32_t id = welded.FindOrInsert(
        hash, static_cast<std::uint32_t>(positions.size()),
        [&](std::uint32_t other) { return std::memcmp(&positions[other], &p, sizeof p) == 0; });
    if (id == positions.size()) positions.push_back(p);
    ids[v] = id;
  }
}

// Extends out's box and radius by `added` positions.
void ExtendBounds(std::span<const Vec3> added, AssetRecords& out) {
  double lo[3] = {out.lo[0], out.lo[1], out.lo[2]}, hi[3] = {out.hi[0], out.hi[1], out.hi[2]},
         radius2 = out.radius2;
  for (const Vec3& p : added) {
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
    radius2 = std::max(radius2, p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
  }
  out.lo = {lo[0], lo[1], lo[2]};
  out.hi = {hi[0], hi[1], hi[2]};
  out.radius2 = radius2;
}

// Which vertices of `target` move in a pose or a morph keyframe (`moves` stays empty when
// none does).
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
      if (track.target != target || track.type != model::kMorphTrack) continue;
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

}  // namespace

void BuildGeometryRecords(const model::Asset& asset, AssetRecords& out) {
  const std::size_t targets = asset.submeshes.size() + 1;  // 0: shared, k: submesh k-1's own
  std::size_t all_vertices = 0;
  for (std::size_t t = 0; t < targets; ++t)
    if (const model::VertexData* vd = asset.TargetGeometry(static_cast<std::uint16_t>(t)))
      all_vertices += vd->vertex_count;
  IdTable welded(all_vertices);
  out.positions.reserve(all_vertices);  // reserved pages cost nothing until written
  SkinSets skins;
  out.geometries.resize(targets);
  for (std::size_t t = 0; t < targets; ++t) {
    const model::VertexData* vd = asset.TargetGeometry(static_cast<std::uint16_t>(t));
    if (vd == nullptr) continue;
    const model::VertexElement* pos = vd->FindElement(model::kPosition);
    if (pos == nullptr || !Complete(*vd)) continue;
    GeometryRecords& g = out.geometries[t];
    g.present = true;
    g.position.resize(vd->vertex_count);
    AssignSkins(t == 0 ? asset.shared_bone_assignments : asset.submeshes[t - 1].bone_assignments,
                vd->vertex_count, skins, g.skin);
    const std::size_t first = out.positions.size();
    WeldPositions(*vd, *pos, welded, out.positions, g.position);
    ExtendBounds(std::span(out.positions).subspan(first), out);
    for (const model::VertexElement& e : vd->elements)
      if (&e != pos) g.others.push_back(ColumnOf(*vd, e));
    MarkMoving(asset, static_cast<std::uint16_t>(t), *vd, *pos, g.moves);
  }
}

}  // namespace meshpress::records
