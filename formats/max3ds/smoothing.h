// SPDX-License-Identifier: GPL-3.0-or-later
// Smoothing groups -> corner normals by 3ds Max's rule, and corner normals -> smoothing groups
// for the writer (3ds-format.md section 6). Both work in the file's coordinates.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace meshpress::formats::max3ds {

using Vec3f = std::array<float, 3>;
using Face = std::array<std::uint32_t, 3>;

// Corner normals of `faces` (indices into `positions`, all in range) with smoothing masks
// `masks` (one per face), three per face in corner order A, B, C.
//
// The rule (3ds Max, lib3ds 1.3): the normal of face F at a corner is the normalised sum of
// the unit face normals of every face G with a corner at the same position whose mask shares
// a bit with F's (F included); a face with mask 0 is flat. Corners are matched by position
// (value equality), not only by vertex index, so seam vertices duplicated for UVs still
// smooth. Face normal = normalised (B - A) x (C - A); degenerate faces (zero or non-finite
// normal) add nothing. A corner whose sum is zero takes its face normal, and when that is
// zero too, +Z. Faces whose sets of matching neighbours at a position are equal get
// bit-identical normals there. Cost O(corners log corners + sum over positions of d^2), d the
// number of distinct masks at a position.
std::vector<Vec3f> CornerNormals(std::span<const Vec3f> positions, std::span<const Face> faces,
                                 std::span<const std::uint32_t> masks);

struct DerivedSmoothing {
  std::vector<std::uint32_t> masks;  // one per face
  // Groups that had to reuse a bit of a neighbouring group (more than 32 groups meet).
  std::size_t bit_conflicts = 0;
};

// Smoothing masks that reproduce per-corner normals `normals` (three per face, any length;
// compared by direction) through CornerNormals as far as the format allows. Two faces that
// share an edge (by position) are joined when their normals agree at both ends of it; each
// connected group of two or more faces, or a single face whose normals are not its face
// normal, gets one bit, chosen greedily so that groups meeting at a vertex never share a bit.
// Single flat faces get mask 0.
DerivedSmoothing DeriveSmoothingGroups(std::span<const Vec3f> positions,
                                       std::span<const Face> faces, std::span<const Vec3f> normals);

// True when two normals point the same way within about 0.1 degree (zero vectors never agree).
bool SameDirection(const Vec3f& a, const Vec3f& b);

}  // namespace meshpress::formats::max3ds
