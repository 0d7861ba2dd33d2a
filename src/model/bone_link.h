// SPDX-License-Identifier: GPL-3.0-or-later
// How a mesh's bone assignments fit the skeleton it links: every assignment must name one of
// its bones (ogre-skeleton-format.md 5.6); what Ogre renders differently from the file
// (more than 4 per vertex, unassigned vertices) is counted for reports.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "src/model/asset.h"
#include "src/model/skeleton.h"

namespace meshpress::model {

struct BoneLinkCheck {
  std::size_t assignments = 0;  // in all geometries
  // Assignments whose bone handle is no bone of the skeleton, and the distinct handles.
  std::size_t unknown_assignments = 0;
  std::vector<std::uint16_t> unknown_bones;   // ascending
  std::size_t max_per_vertex = 0;             // largest number of assignments of one vertex
  std::size_t vertices_over_four = 0;         // vertices Ogre trims to its 4 largest weights
  std::size_t vertices_unassigned = 0;        // vertices of skinned geometries with none
  std::size_t assignments_past_vertices = 0;  // vertex index beyond its geometry's count
  bool ok() const { return unknown_assignments == 0 && assignments_past_vertices == 0; }
};

// Checks the assignments of every geometry of `mesh` (the shared one and each submesh's own)
// against `skeleton`'s bone handles.
BoneLinkCheck CheckBoneLink(const Asset& mesh, const Skeleton& skeleton);

}  // namespace meshpress::model
