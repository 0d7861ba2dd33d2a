// SPDX-License-Identifier: GPL-3.0-or-later
// Smoothing groups and normals. The reader's rule is 3ds Max's (3ds-format.md section 6),
// computed in double with unit face normals as lib3ds does; the writer's derivation joins
// faces across edges whose normals agree and colours the groups greedily with 32 bits.
#include "formats/max3ds/smoothing.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <map>
#include <numeric>
#include <unordered_map>

namespace meshpress::formats::max3ds {
namespace {

using Vec3d = std::array<double, 3>;

// A position compared by value: -0 equals +0 (NaN equals the same NaN bits).
struct PosKey {
  std::uint32_t x, y, z;
  auto operator<=>(const PosKey&) const = default;
};

std::uint32_t KeyBits(float f) { return f == 0.0f ? 0u : std::bit_cast<std::uint32_t>(f); }
PosKey KeyOf(const Vec3f& p) { return {KeyBits(p[0]), KeyBits(p[1]), KeyBits(p[2])}; }

Vec3d FaceNormal(const Vec3f& a, const Vec3f& b, const Vec3f& c) {
  const Vec3d u{double{b[0]} - a[0], double{b[1]} - a[1], double{b[2]} - a[2]};
  const Vec3d v{double{c[0]} - a[0], double{c[1]} - a[1], double{c[2]} - a[2]};
  Vec3d n{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (!(len > 0) || !std::isfinite(len)) return {0, 0, 0};
  return {n[0] / len, n[1] / len, n[2] / len};
}

// Normalised `v`, or `fallback` when v has no direction.
Vec3f Normalised(const Vec3d& v, const Vec3f& fallback) {
  const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (!(len > 0) || !std::isfinite(len)) return fallback;
  return {static_cast<float>(v[0] / len), static_cast<float>(v[1] / len),
          static_cast<float>(v[2] / len)};
}

// Corners (face * 3 + corner) sorted so that corners at one position are adjacent; returns
// the sorted corner ids and the start of each run of equal positions (plus the end).
void GroupCornersByPosition(std::span<const Vec3f> positions, std::span<const Face> faces,
                            std::vector<std::uint32_t>& corners,
                            std::vector<std::size_t>& run_starts) {
  const std::size_t n = faces.size() * 3;
  std::vector<PosKey> keys(n);
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (int c = 0; c < 3; ++c) keys[f * 3 + c] = KeyOf(positions[faces[f][c]]);
  corners.resize(n);
  std::iota(corners.begin(), corners.end(), 0u);
  std::stable_sort(corners.begin(), corners.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return keys[a] < keys[b]; });
  run_starts.clear();
  for (std::size_t i = 0; i < n; ++i)
    if (i == 0 || keys[corners[i]] != keys[corners[i - 1]]) run_starts.push_back(i);
  run_starts.push_back(n);
}

}  // namespace

bool SameDirection(const Vec3f& a, const Vec3f& b) {
  const double la = std::sqrt(double{a[0]} * a[0] + double{a[1]} * a[1] + double{a[2]} * a[2]);
  const double lb = std::sqrt(double{b[0]} * b[0] + double{b[1]} * b[1] + double{b[2]} * b[2]);
  if (!(la > 0) || !(lb > 0) || !std::isfinite(la) || !std::isfinite(lb)) return false;
  const double dot = (double{a[0]} * b[0] + double{a[1]} * b[1] + double{a[2]} * b[2]) / (la * lb);
  return dot >= 1.0 - 2e-6;  // cos(0.115 degrees)
}

std::vector<Vec3f> CornerNormals(std::span<const Vec3f> positions, std::span<const Face> faces,
                                 std::span<const std::uint32_t> masks) {
  std::vector<Vec3d> face_normal(faces.size());
  std::vector<Vec3f> face_fallback(faces.size());
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const Face& t = faces[f];
    face_normal[f] = FaceNormal(positions[t[0]], positions[t[1]], positions[t[2]]);
    face_fallback[f] = Normalised(face_normal[f], Vec3f{0, 0, 1});
  }
  std::vector<Vec3f> out(faces.size() * 3);
  std::vector<std::uint32_t> corners;
  std::vector<std::size_t> runs;
  GroupCornersByPosition(positions, faces, corners, runs);

  // Per position: distinct masks (in order of first appearance) with the sum of the face
  // normals that carry exactly that mask, then for each distinct mask the sum over the
  // distinct masks it shares a bit with. Summing in this fixed order makes equal sets of
  // neighbours give bit-identical normals.
  std::vector<std::uint32_t> distinct;
  std::vector<Vec3d> exact_sum;
  std::vector<Vec3f> smoothed;
  std::vector<std::uint32_t> slot;  // distinct index of each corner of the run
  for (std::size_t r = 0; r + 1 < runs.size(); ++r) {
    std::unordered_map<std::uint32_t, std::uint32_t> slot_of;  // masks after the 16th
    distinct.clear();
    exact_sum.clear();
    slot.clear();
    // A face with two corners at this position (degenerate) counts once.
    for (std::size_t i = runs[r]; i < runs[r + 1]; ++i) {
      const std::uint32_t corner = corners[i];
      const std::uint32_t f = corner / 3;
      const std::uint32_t m = masks[f];
      if (m == 0) {
        slot.push_back(0);
        continue;
      }
      // Distinct masks: a linear search while there are few (the normal case), a map for
      // the rest, so that thousands of faces at one position (damaged input) stay linear.
      std::size_t k = 0;
      const std::size_t scan = std::min<std::size_t>(distinct.size(), 16);
      while (k < scan && distinct[k] != m) ++k;
      if (k == scan && distinct.size() > 16) {
        auto found = slot_of.find(m);
        k = found != slot_of.end() ? found->second : distinct.size();
      }
      if (k == distinct.size()) {
        if (k >= 16) slot_of.emplace(m, static_cast<std::uint32_t>(k));
        distinct.push_back(m);
        exact_sum.push_back({0, 0, 0});
      }
      slot.push_back(static_cast<std::uint32_t>(k));
      // Only the face's first corner at this position adds its normal.
      bool seen_face = false;
      const PosKey key = KeyOf(positions[faces[f][corner % 3]]);
      for (std::uint32_t c = 0; c < corner % 3; ++c)
        seen_face = seen_face || KeyOf(positions[faces[f][c]]) == key;
      if (!seen_face)
        for (int c = 0; c < 3; ++c) exact_sum[k][c] += face_normal[f][c];
    }
    smoothed.assign(distinct.size(), Vec3f{});
    for (std::size_t k = 0; k < distinct.size(); ++k) {
      Vec3d sum{0, 0, 0};
      for (std::size_t j = 0; j < distinct.size(); ++j)
        if (distinct[k] & distinct[j])
          for (int c = 0; c < 3; ++c) sum[c] += exact_sum[j][c];
      smoothed[k] = Normalised(sum, Vec3f{});
    }
    for (std::size_t i = runs[r]; i < runs[r + 1]; ++i) {
      const std::uint32_t corner = corners[i];
      const std::uint32_t f = corner / 3;
      if (masks[f] == 0) {
        out[corner] = face_fallback[f];
        continue;
      }
      const Vec3f& s = smoothed[slot[i - runs[r]]];
      out[corner] = (s[0] == 0 && s[1] == 0 && s[2] == 0) ? face_fallback[f] : s;
    }
  }
  return out;
}

DerivedSmoothing DeriveSmoothingGroups(std::span<const Vec3f> positions,
                                       std::span<const Face> faces,
                                       std::span<const Vec3f> normals) {
  const std::size_t nf = faces.size();
  DerivedSmoothing result;
  result.masks.assign(nf, 0);
  if (nf == 0) return result;

  // Union-find over faces joined across smooth edges.
  std::vector<std::uint32_t> parent(nf);
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::vector<std::uint32_t> size(nf, 1);

  // Edges keyed by their endpoint positions (unordered pair).
  struct EdgeKey {
    PosKey a, b;
    auto operator<=>(const EdgeKey&) const = default;
  };
  struct EdgeUse {
    EdgeKey key;
    std::uint32_t face;
    std::uint8_t ca, cb;  // corners of `face` at key.a and key.b
  };
  std::vector<EdgeUse> uses;
  uses.reserve(nf * 3);
  for (std::uint32_t f = 0; f < nf; ++f) {
    for (int e = 0; e < 3; ++e) {
      const int c0 = e, c1 = (e + 1) % 3;
      PosKey k0 = KeyOf(positions[faces[f][c0]]), k1 = KeyOf(positions[faces[f][c1]]);
      if (k0 == k1) continue;  // degenerate edge
      if (k1 < k0)
        uses.push_back({{k1, k0}, f, static_cast<std::uint8_t>(c1), static_cast<std::uint8_t>(c0)});
      else
        uses.push_back({{k0, k1}, f, static_cast<std::uint8_t>(c0), static_cast<std::uint8_t>(c1)});
    }
  }
  std::stable_sort(uses.begin(), uses.end(),
                   [](const EdgeUse& x, const EdgeUse& y) { return x.key < y.key; });
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i;
    while (j < uses.size() && uses[j].key == uses[i].key) ++j;
    // Non-manifold edges: each use is compared with the first few of its edge only, which
    // keeps piles of thousands of faces on one edge (damaged input) linear.
    for (std::size_t q = i + 1; q < j; ++q) {
      for (std::size_t p = i; p < q && p < i + 16; ++p) {
        const EdgeUse& u = uses[p];
        const EdgeUse& v = uses[q];
        if (u.face == v.face) continue;
        if (!SameDirection(normals[u.face * 3 + u.ca], normals[v.face * 3 + v.ca]) ||
            !SameDirection(normals[u.face * 3 + u.cb], normals[v.face * 3 + v.cb]))
          continue;
        std::uint32_t a = find(u.face), b = find(v.face);
        if (a == b) continue;
        if (size[a] < size[b]) std::swap(a, b);
        parent[b] = a;
        size[a] += size[b];
      }
    }
    i = j;
  }

  // Which faces need a group: members of a group of two or more, and single faces whose
  // corner normals are not their face normal.
  std::vector<char> needs_bit(nf, 0);
  for (std::uint32_t f = 0; f < nf; ++f) {
    const std::uint32_t root = find(f);
    if (size[root] > 1) {
      needs_bit[f] = 1;
      continue;
    }
    const Face& t = faces[f];
    Vec3d fn = FaceNormal(positions[t[0]], positions[t[1]], positions[t[2]]);
    Vec3f n{static_cast<float>(fn[0]), static_cast<float>(fn[1]), static_cast<float>(fn[2])};
    bool flat = true;
    for (int c = 0; c < 3; ++c) flat = flat && SameDirection(normals[f * 3 + c], n);
    needs_bit[f] = flat ? 0 : 1;
  }

  // Groups that meet at a position must not share a bit.
  std::vector<std::uint32_t> group_of_root(nf, UINT32_MAX);
  std::vector<std::uint32_t> group_root;
  for (std::uint32_t f = 0; f < nf; ++f) {
    if (!needs_bit[f]) continue;
    const std::uint32_t root = find(f);
    if (group_of_root[root] == UINT32_MAX) {
      group_of_root[root] = static_cast<std::uint32_t>(group_root.size());
      group_root.push_back(root);
    }
  }
  // Greedy colouring in group order: a group takes the lowest bit that no group already
  // coloured uses at any of its positions (a per-position "bits in use" keeps this linear).
  std::vector<std::uint32_t> corners;
  std::vector<std::size_t> runs;
  GroupCornersByPosition(positions, faces, corners, runs);
  std::vector<std::vector<std::uint32_t>> runs_of_group(group_root.size());
  for (std::size_t r = 0; r + 1 < runs.size(); ++r) {
    for (std::size_t i = runs[r]; i < runs[r + 1]; ++i) {
      const std::uint32_t f = corners[i] / 3;
      if (!needs_bit[f]) continue;
      std::vector<std::uint32_t>& list = runs_of_group[group_of_root[find(f)]];
      if (list.empty() || list.back() != r) list.push_back(static_cast<std::uint32_t>(r));
    }
  }
  std::vector<std::uint32_t> bits_at_run(runs.size(), 0);
  std::vector<std::uint32_t> group_mask(group_root.size(), 0);
  for (std::size_t g = 0; g < group_root.size(); ++g) {
    std::uint32_t used = 0;
    for (std::uint32_t r : runs_of_group[g]) used |= bits_at_run[r];
    if (used == UINT32_MAX) {
      ++result.bit_conflicts;
      group_mask[g] = 1u << (g % 32);
    } else {
      group_mask[g] = (~used) & (used + 1);  // lowest free bit
    }
    for (std::uint32_t r : runs_of_group[g]) bits_at_run[r] |= group_mask[g];
  }
  for (std::uint32_t f = 0; f < nf; ++f)
    if (needs_bit[f]) result.masks[f] = group_mask[group_of_root[find(f)]];
  return result;
}

}  // namespace meshpress::formats::max3ds
