// SPDX-License-Identifier: GPL-3.0-or-later
// The version table and chunk names.
#include "formats/ogre_binary/versions.h"

#include <array>

#include "formats/ogre_binary/chunk_ids.h"

namespace meshpress::formats::ogre_binary {
namespace {

using model::LodLayout;

// header, tool name, rank, writable, legacy geometry, flip v, LOD layout, edge lists,
// edge closed/ranges, pose/morph normals, exact lengths.
constexpr std::array<VersionTraits, 7> kVersions = {{
    {"[MeshSerializer_v1.100]", "1.100", 100, true, false, false, LodLayout::kV1_100, true, true,
     true, true},
    {"[MeshSerializer_v1.8]", "1.8", 80, true, false, false, LodLayout::kV1_8, true, true, true,
     false},
    {"[MeshSerializer_v1.41]", "1.7", 41, true, false, false, LodLayout::kV1_8, true, true, false,
     false},
    {"[MeshSerializer_v1.40]", "1.4", 40, true, false, false, LodLayout::kV1_4, true, true, false,
     false},
    {"[MeshSerializer_v1.30]", "1.0", 30, true, false, false, LodLayout::kV1_4, true, false, false,
     false},
    {"[MeshSerializer_v1.20]", "1.20", 20, false, true, false, LodLayout::kV1_4, false, false,
     false, false},
    {"[MeshSerializer_v1.10]", "1.10-legacy", 10, false, true, true, LodLayout::kV1_4, false, false,
     false, false},
}};

}  // namespace

std::span<const VersionTraits> AllVersions() { return kVersions; }

const VersionTraits* FindVersionByHeader(std::string_view header) {
  for (const VersionTraits& v : kVersions)
    if (v.header == header) return &v;
  return nullptr;
}

const VersionTraits* FindVersionByName(std::string_view name) {
  struct Alias {
    std::string_view name;
    int rank;
  };
  // "1.10" is what OgreMeshUpgrader calls v1.100; the legacy v1.10 format is never meant.
  static constexpr Alias kAliases[] = {{"1.100", 100}, {"1.10", 100}, {"1.8", 80},
                                       {"1.7", 41},    {"1.41", 41},  {"1.4", 40},
                                       {"1.40", 40},   {"1.0", 30},   {"1.30", 30}};
  for (const Alias& a : kAliases)
    if (a.name == name)
      for (const VersionTraits& v : kVersions)
        if (v.rank == a.rank) return &v;
  return nullptr;
}

const VersionTraits& LatestVersion() { return kVersions[0]; }

std::string_view ChunkName(std::uint16_t id) {
  switch (id) {
    case M_HEADER:
      return "M_HEADER";
    case M_MESH:
      return "M_MESH";
    case M_SUBMESH:
      return "M_SUBMESH";
    case M_SUBMESH_OPERATION:
      return "M_SUBMESH_OPERATION";
    case M_SUBMESH_BONE_ASSIGNMENT:
      return "M_SUBMESH_BONE_ASSIGNMENT";
    case M_SUBMESH_TEXTURE_ALIAS:
      return "M_SUBMESH_TEXTURE_ALIAS";
    case M_GEOMETRY:
      return "M_GEOMETRY";
    case M_GEOMETRY_VERTEX_DECLARATION:
      return "M_GEOMETRY_VERTEX_DECLARATION";
    case M_GEOMETRY_VERTEX_ELEMENT:
      return "M_GEOMETRY_VERTEX_ELEMENT";
    case M_GEOMETRY_VERTEX_BUFFER:
      return "M_GEOMETRY_VERTEX_BUFFER";
    case M_GEOMETRY_VERTEX_BUFFER_DATA:
      return "M_GEOMETRY_VERTEX_BUFFER_DATA";
    case M_GEOMETRY_TEXCOORDS:
      return "M_GEOMETRY_TEXCOORDS";
    case M_MESH_SKELETON_LINK:
      return "M_MESH_SKELETON_LINK";
    case M_MESH_BONE_ASSIGNMENT:
      return "M_MESH_BONE_ASSIGNMENT";
    case M_MESH_LOD_LEVEL:
      return "M_MESH_LOD_LEVEL";
    case M_MESH_LOD_USAGE:
      return "M_MESH_LOD_USAGE";
    case M_MESH_LOD_MANUAL:
      return "M_MESH_LOD_MANUAL";
    case M_MESH_LOD_GENERATED:
      return "M_MESH_LOD_GENERATED";
    case M_MESH_BOUNDS:
      return "M_MESH_BOUNDS";
    case M_SUBMESH_NAME_TABLE:
      return "M_SUBMESH_NAME_TABLE";
    case M_SUBMESH_NAME_TABLE_ELEMENT:
      return "M_SUBMESH_NAME_TABLE_ELEMENT";
    case M_EDGE_LISTS:
      return "M_EDGE_LISTS";
    case M_EDGE_LIST_LOD:
      return "M_EDGE_LIST_LOD";
    case M_EDGE_GROUP:
      return "M_EDGE_GROUP";
    case M_POSES:
      return "M_POSES";
    case M_POSE:
      return "M_POSE";
    case M_POSE_VERTEX:
      return "M_POSE_VERTEX";
    case M_ANIMATIONS:
      return "M_ANIMATIONS";
    case M_ANIMATION:
      return "M_ANIMATION";
    case M_ANIMATION_BASEINFO:
      return "M_ANIMATION_BASEINFO";
    case M_ANIMATION_TRACK:
      return "M_ANIMATION_TRACK";
    case M_ANIMATION_MORPH_KEYFRAME:
      return "M_ANIMATION_MORPH_KEYFRAME";
    case M_ANIMATION_POSE_KEYFRAME:
      return "M_ANIMATION_POSE_KEYFRAME";
    case M_ANIMATION_POSE_REF:
      return "M_ANIMATION_POSE_REF";
    case M_TABLE_EXTREMES:
      return "M_TABLE_EXTREMES";
    default:
      return "";
  }
}

}  // namespace meshpress::formats::ogre_binary
