// SPDX-License-Identifier: GPL-3.0-or-later
// The records' two edge matchings, a hash table and lists sorted by position (internal to
// src/records; templates, so that the caller's link is inlined into their loops).
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "src/base/scratch.h"
#include "src/records/triangle_records.h"

namespace meshpress::records {

// Scratch of the edge matching, reused from submesh to submesh (a ThreadScratch on the calling
// thread).
struct EdgeScratch {
  std::vector<std::uint32_t> table, partner, pairs;  // hashed
  std::vector<std::uint64_t> keys;
  // Sorted. `local`, by welded position: its dense id in the submesh being matched, kNone for
  // every position between submeshes (each resets the ones it set, listed in `seen`).
  std::vector<std::uint32_t> local, seen, corner, start;
  std::vector<std::uint64_t> edges;
  std::size_t Bytes() const {
    return CapacityBytes(table, partner, pairs, keys, local, seen, corner, start, edges);
  }
};

inline constexpr std::uint32_t kNone = 0xFFFFFFFFu;

// The two edge matchings below give the same result: they call link(x, y) once for every
// pair of record edges x < y (as record * 3 + edge) that are the only two eligible records'
// edges between their two welded ends, in some order.

// In a hash table keyed by the two ends, each slot holding the first edge with its key,
// which is paired with the second. Fewer passes than the lists and fewer mispredicted
// branches: faster while the table is small (RecordOptions::hashed_edge_records).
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
      // All ones when `first` has no partner yet: x is its second.
      const std::uint32_t second = 0u - static_cast<std::uint32_t>(old == 0);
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
  // Counts, then ends: once filled, start[p] is the first entry of position p's list and
  // start[p + 1] one past its last.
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

}  // namespace meshpress::records
