// SPDX-License-Identifier: GPL-3.0-or-later
// Ogre mesh versions as data: one row per exact header string, each reader/writer difference
// a named trait (ogre-mesh-format.md section 2).
#pragma once

#include <span>
#include <string_view>

#include "src/model/asset.h"

namespace meshpress::formats::ogre_binary {

struct VersionTraits {
  std::string_view header;     // exact string, e.g. "[MeshSerializer_v1.100]"
  std::string_view ogre_name;  // OgreMeshUpgrader's -V name: "1.100", "1.8", "1.7", ...
  int rank;                    // larger is newer
  bool writable;               // we write it (the legacy versions are read only)
  bool legacy_geometry;        // v1.20 and older: inline positions, 0x5100 normals...
  bool flip_v;                 // v1.10: readers flip 2-D texture coordinates, v = 1 - v
  model::LodLayout lod_layout;
  bool has_edge_lists;          // v1.30+: M_EDGE_LISTS in the file
  bool edge_closed_and_ranges;  // v1.40+: isClosed, triStart, triCount
  bool pose_morph_normals;      // v1.8+: includesNormals in poses and morph keyframes
  bool exact_lengths;           // files of this version are written with exact chunk lengths
};

// All versions, newest first.
std::span<const VersionTraits> AllVersions();
const VersionTraits* FindVersionByHeader(std::string_view header);
// Accepts Ogre's tool names (1.100, 1.10, 1.8, 1.7, 1.4, 1.0) and the header numbers (1.41,
// 1.40, 1.30). nullptr for anything else.
const VersionTraits* FindVersionByName(std::string_view name);
const VersionTraits& LatestVersion();

}  // namespace meshpress::formats::ogre_binary
