// SPDX-License-Identifier: GPL-3.0-or-later
// What the XML reader and writer agree on about Ogre's dialect: which semantics have an element,
// which types are written as float text, Ogre's texcoord scalings.
#pragma once

#include <cstdint>

#include "src/model/vertex_format.h"

namespace meshpress::formats::ogre_xml {

// Types whose components are written and read as float text (exact by construction).
inline bool IsFloatText(std::uint16_t type) {
  return (type >= model::kFloat1 && type <= model::kFloat4) ||
         (type >= model::kHalf1 && type <= model::kHalf4);
}

// Packed and byte colour types: written as Ogre's "r g b a" in 0..1.
inline bool IsColourType(std::uint16_t type) {
  return type == model::kColour || type == model::kColourArgb || type == model::kColourAbgr ||
         type == model::kUByte4Norm;
}

// Ogre's texcoord encodings (ogre-mesh-format.md 6.4): ubyte4 as byte/255, shortN as
// value/65535; 1 for every other type.
inline double TexcoordScale(std::uint16_t type) {
  if (type == model::kUByte4) return 255.0;
  if (type >= model::kShort1 && type <= model::kShort4) return 65535.0;
  return 1.0;
}

// Ogre XML names of the semantics its dialect has a sub-element for; nullptr for the others.
inline const char* OgreElementName(std::uint16_t semantic) {
  switch (semantic) {
    case model::kPosition:
      return "position";
    case model::kNormal:
      return "normal";
    case model::kTangent:
      return "tangent";
    case model::kBinormal:
      return "binormal";
    case model::kDiffuse:
      return "colour_diffuse";
    case model::kSpecular:
      return "colour_specular";
    case model::kTexCoord:
      return "texcoord";
    default:
      return nullptr;
  }
}

}  // namespace meshpress::formats::ogre_xml
