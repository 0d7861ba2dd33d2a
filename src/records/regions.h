// SPDX-License-Identifier: GPL-3.0-or-later
// The records' regions: which records are one region, and the groups and region lists made
// from that (internal to src/records).
#pragma once

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <utility>
#include <vector>

#include "src/records/triangle_records.h"

namespace meshpress::records {

// Exact mode: regions are the classes of mergeable neighbours, united as the edge matching
// finds them. A class's root is its lowest record, whatever the order of the unions.
class UnionFind {
 public:
  explicit UnionFind(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0u); }
  std::uint32_t Find(std::uint32_t x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  void Unite(std::uint32_t a, std::uint32_t b) {
    a = Find(a);
    b = Find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }
  // Each element's root (the union-find is spent).
  std::vector<std::uint32_t> Roots() && {
    for (std::uint32_t x = 0; x < parent_.size(); ++x) parent_[x] = Find(x);
    return std::move(parent_);
  }

 private:
  std::vector<std::uint32_t> parent_;
};

// Tolerance mode: per record its region's seed. Regions grow from seeds in record order
// across mergeable neighbours, each record joining while its normal is within the angle whose
// cosine is `cos_limit` of its seed's and its corners are within `distance` of the seed's
// plane, so that deviations cannot accumulate from neighbour to neighbour. An ineligible
// record is its own seed. Cost O(n) for n records.
std::vector<std::uint32_t> GrowRegions(const std::vector<TriangleRecord>& records,
                                       const std::vector<std::array<double, 3>>& positions,
                                       double cos_limit, double distance);

// From each record's root (`root`, by record): JL_group1 (records alone in their class),
// JL_group2 and the region ids (numbered in the order of their first record), and set's
// region list. With tolerances (!exact) a mergeable neighbour in another region is made not
// mergeable: its edge is not an interior edge of a region. Cost O(n) for n records.
void AssignRegions(std::vector<std::uint32_t> root, bool exact, TriangleRecordSet& set);

}  // namespace meshpress::records
