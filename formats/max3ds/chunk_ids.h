// SPDX-License-Identifier: GPL-3.0-or-later
// Chunk ids of the Autodesk 3D Studio (.3ds) format (3ds-format.md section 4), lib3ds's names.
#pragma once

#include <cstdint>
#include <string>

namespace meshpress::formats::max3ds {

enum ChunkId : std::uint16_t {
  M3D_VERSION = 0x0002,
  COLOR_F = 0x0010,
  COLOR_24 = 0x0011,
  LIN_COLOR_24 = 0x0012,
  LIN_COLOR_F = 0x0013,
  INT_PERCENTAGE = 0x0030,
  FLOAT_PERCENTAGE = 0x0031,
  MASTER_SCALE = 0x0100,
  AMBIENT_LIGHT = 0x2100,
  MDATA = 0x3D3D,
  MESH_VERSION = 0x3D3E,
  NAMED_OBJECT = 0x4000,
  N_TRI_OBJECT = 0x4100,
  POINT_ARRAY = 0x4110,
  POINT_FLAG_ARRAY = 0x4111,
  FACE_ARRAY = 0x4120,
  MSH_MAT_GROUP = 0x4130,
  TEX_VERTS = 0x4140,
  SMOOTH_GROUP = 0x4150,
  MESH_MATRIX = 0x4160,
  MESH_COLOR = 0x4165,
  MESH_TEXTURE_INFO = 0x4170,
  MSH_BOXMAP = 0x4190,
  N_DIRECT_LIGHT = 0x4600,
  N_CAMERA = 0x4700,
  MAIN = 0x4D4D,
  MAT_NAME = 0xA000,
  MAT_AMBIENT = 0xA010,
  MAT_DIFFUSE = 0xA020,
  MAT_SPECULAR = 0xA030,
  MAT_SHININESS = 0xA040,
  MAT_SHIN2PCT = 0xA041,
  MAT_TRANSPARENCY = 0xA050,
  MAT_SHADING = 0xA100,
  MAT_TEXMAP = 0xA200,
  MAT_MAPNAME = 0xA300,
  MAT_MAP_TILING = 0xA351,
  MAT_ENTRY = 0xAFFF,
  KFDATA = 0xB000,
  OBJECT_NODE_TAG = 0xB002,
  KFSEG = 0xB008,
  KFCURTIME = 0xB009,
  KFHDR = 0xB00A,
  NODE_HDR = 0xB010,
  PIVOT = 0xB013,
  POS_TRACK_TAG = 0xB020,
  ROT_TRACK_TAG = 0xB021,
  SCL_TRACK_TAG = 0xB022,
  NODE_ID = 0xB030,
};

// Top-level ids of the other 3D Studio files (material library, project), for error messages.
inline constexpr std::uint16_t kMaterialLibraryMagic = 0x3DAA;
inline constexpr std::uint16_t kProjectMagic = 0xC23D;

inline constexpr std::size_t kChunkHeaderSize = 6;

// "POINT_ARRAY (0x4110)"; "chunk 0xA08A" for ids without a name.
std::string ChunkName(std::uint16_t id);

}  // namespace meshpress::formats::max3ds
