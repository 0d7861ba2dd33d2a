// SPDX-License-Identifier: GPL-3.0-or-later
// Chunk ids of the Ogre binary mesh format (ogre-mesh-format.md 3.1) and their names.
#pragma once

#include <cstdint>
#include <string_view>

namespace meshpress::formats::ogre_binary {

enum ChunkId : std::uint16_t {
  M_HEADER = 0x1000,
  M_MESH = 0x3000,
  M_SUBMESH = 0x4000,
  M_SUBMESH_OPERATION = 0x4010,
  M_SUBMESH_BONE_ASSIGNMENT = 0x4100,
  M_SUBMESH_TEXTURE_ALIAS = 0x4200,
  M_GEOMETRY = 0x5000,
  M_GEOMETRY_VERTEX_DECLARATION = 0x5100,  // v1.20 and older: M_GEOMETRY_NORMALS
  M_GEOMETRY_VERTEX_ELEMENT = 0x5110,
  M_GEOMETRY_VERTEX_BUFFER = 0x5200,  // v1.20 and older: M_GEOMETRY_COLOURS
  M_GEOMETRY_VERTEX_BUFFER_DATA = 0x5210,
  M_GEOMETRY_TEXCOORDS = 0x5300,  // v1.20 and older only
  M_MESH_SKELETON_LINK = 0x6000,
  M_MESH_BONE_ASSIGNMENT = 0x7000,
  M_MESH_LOD_LEVEL = 0x8000,
  M_MESH_LOD_USAGE = 0x8100,
  M_MESH_LOD_MANUAL = 0x8110,
  M_MESH_LOD_GENERATED = 0x8120,
  M_MESH_BOUNDS = 0x9000,
  M_SUBMESH_NAME_TABLE = 0xA000,
  M_SUBMESH_NAME_TABLE_ELEMENT = 0xA100,
  M_EDGE_LISTS = 0xB000,
  M_EDGE_LIST_LOD = 0xB100,
  M_EDGE_GROUP = 0xB110,
  M_POSES = 0xC000,
  M_POSE = 0xC100,
  M_POSE_VERTEX = 0xC111,
  M_ANIMATIONS = 0xD000,
  M_ANIMATION = 0xD100,
  M_ANIMATION_BASEINFO = 0xD105,
  M_ANIMATION_TRACK = 0xD110,
  M_ANIMATION_MORPH_KEYFRAME = 0xD111,
  M_ANIMATION_POSE_KEYFRAME = 0xD112,
  M_ANIMATION_POSE_REF = 0xD113,
  M_TABLE_EXTREMES = 0xE000,
};

inline constexpr std::uint32_t kChunkHeaderSize = 6;

// "M_SUBMESH", or "" for an id that is not in the table.
std::string_view ChunkName(std::uint16_t id);

}  // namespace meshpress::formats::ogre_binary
