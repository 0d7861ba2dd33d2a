// SPDX-License-Identifier: GPL-3.0-or-later
// Names of the .3ds chunk ids for messages, including chunks the reader only skips.
#include "formats/max3ds/chunk_ids.h"

#include <cstdio>

namespace meshpress::formats::max3ds {

std::string ChunkName(std::uint16_t id) {
  const char* name = nullptr;
  switch (id) {
    // clang-format off
    case 0x0002: name = "M3D_VERSION"; break;
    case 0x0010: name = "COLOR_F"; break;
    case 0x0011: name = "COLOR_24"; break;
    case 0x0012: name = "LIN_COLOR_24"; break;
    case 0x0013: name = "LIN_COLOR_F"; break;
    case 0x0030: name = "INT_PERCENTAGE"; break;
    case 0x0031: name = "FLOAT_PERCENTAGE"; break;
    case 0x0100: name = "MASTER_SCALE"; break;
    case 0x1100: name = "BIT_MAP"; break;
    case 0x1101: name = "USE_BIT_MAP"; break;
    case 0x1200: name = "SOLID_BGND"; break;
    case 0x1201: name = "USE_SOLID_BGND"; break;
    case 0x1300: name = "V_GRADIENT"; break;
    case 0x1301: name = "USE_V_GRADIENT"; break;
    case 0x1400: name = "LO_SHADOW_BIAS"; break;
    case 0x1410: name = "HI_SHADOW_BIAS"; break;
    case 0x1420: name = "SHADOW_MAP_SIZE"; break;
    case 0x1430: name = "SHADOW_SAMPLES"; break;
    case 0x1440: name = "SHADOW_RANGE"; break;
    case 0x1450: name = "SHADOW_FILTER"; break;
    case 0x1460: name = "RAY_BIAS"; break;
    case 0x1500: name = "O_CONSTS"; break;
    case 0x2100: name = "AMBIENT_LIGHT"; break;
    case 0x2200: name = "FOG"; break;
    case 0x2201: name = "USE_FOG"; break;
    case 0x2300: name = "DISTANCE_CUE"; break;
    case 0x2301: name = "USE_DISTANCE_CUE"; break;
    case 0x2302: name = "LAYER_FOG"; break;
    case 0x2303: name = "USE_LAYER_FOG"; break;
    case 0x3000: name = "DEFAULT_VIEW"; break;
    case 0x3D3D: name = "MDATA"; break;
    case 0x3D3E: name = "MESH_VERSION"; break;
    case 0x3DAA: name = "MLIBMAGIC"; break;
    case 0x4000: name = "NAMED_OBJECT"; break;
    case 0x4010: name = "OBJ_HIDDEN"; break;
    case 0x4011: name = "OBJ_VIS_LOFTER"; break;
    case 0x4012: name = "OBJ_DOESNT_CAST"; break;
    case 0x4013: name = "OBJ_MATTE"; break;
    case 0x4014: name = "OBJ_FAST"; break;
    case 0x4015: name = "OBJ_PROCEDURAL"; break;
    case 0x4016: name = "OBJ_FROZEN"; break;
    case 0x4017: name = "OBJ_DONT_RCVSHADOW"; break;
    case 0x4100: name = "N_TRI_OBJECT"; break;
    case 0x4110: name = "POINT_ARRAY"; break;
    case 0x4111: name = "POINT_FLAG_ARRAY"; break;
    case 0x4120: name = "FACE_ARRAY"; break;
    case 0x4130: name = "MSH_MAT_GROUP"; break;
    case 0x4140: name = "TEX_VERTS"; break;
    case 0x4150: name = "SMOOTH_GROUP"; break;
    case 0x4160: name = "MESH_MATRIX"; break;
    case 0x4165: name = "MESH_COLOR"; break;
    case 0x4170: name = "MESH_TEXTURE_INFO"; break;
    case 0x4190: name = "MSH_BOXMAP"; break;
    case 0x4600: name = "N_DIRECT_LIGHT"; break;
    case 0x4700: name = "N_CAMERA"; break;
    case 0x4D4D: name = "MAIN"; break;
    case 0x7001: name = "VIEWPORT_LAYOUT"; break;
    case 0xA000: name = "MAT_NAME"; break;
    case 0xA010: name = "MAT_AMBIENT"; break;
    case 0xA020: name = "MAT_DIFFUSE"; break;
    case 0xA030: name = "MAT_SPECULAR"; break;
    case 0xA040: name = "MAT_SHININESS"; break;
    case 0xA041: name = "MAT_SHIN2PCT"; break;
    case 0xA050: name = "MAT_TRANSPARENCY"; break;
    case 0xA052: name = "MAT_XPFALL"; break;
    case 0xA053: name = "MAT_REFBLUR"; break;
    case 0xA080: name = "MAT_SELF_ILLUM"; break;
    case 0xA081: name = "MAT_TWO_SIDE"; break;
    case 0xA082: name = "MAT_DECAL"; break;
    case 0xA083: name = "MAT_ADDITIVE"; break;
    case 0xA084: name = "MAT_SELF_ILPCT"; break;
    case 0xA085: name = "MAT_WIRE"; break;
    case 0xA087: name = "MAT_WIRE_SIZE"; break;
    case 0xA08C: name = "MAT_PHONGSOFT"; break;
    case 0xA100: name = "MAT_SHADING"; break;
    case 0xA200: name = "MAT_TEXMAP"; break;
    case 0xA204: name = "MAT_SPECMAP"; break;
    case 0xA210: name = "MAT_OPACMAP"; break;
    case 0xA220: name = "MAT_REFLMAP"; break;
    case 0xA230: name = "MAT_BUMPMAP"; break;
    case 0xA300: name = "MAT_MAPNAME"; break;
    case 0xA33A: name = "MAT_TEX2MAP"; break;
    case 0xA33C: name = "MAT_SHINMAP"; break;
    case 0xA33D: name = "MAT_SELFIMAP"; break;
    case 0xA351: name = "MAT_MAP_TILING"; break;
    case 0xA353: name = "MAT_MAP_TEXBLUR"; break;
    case 0xA354: name = "MAT_MAP_USCALE"; break;
    case 0xA356: name = "MAT_MAP_VSCALE"; break;
    case 0xA358: name = "MAT_MAP_UOFFSET"; break;
    case 0xA35A: name = "MAT_MAP_VOFFSET"; break;
    case 0xA35C: name = "MAT_MAP_ANG"; break;
    case 0xAFFF: name = "MAT_ENTRY"; break;
    case 0xB000: name = "KFDATA"; break;
    case 0xC23D: name = "PRJMAGIC"; break;
    // clang-format on
    default:
      break;
  }
  char hex[8];
  std::snprintf(hex, sizeof hex, "0x%04X", static_cast<unsigned>(id));
  return name ? std::string(name) + " (" + hex + ")" : "chunk " + std::string(hex);
}

}  // namespace meshpress::formats::max3ds
