// SPDX-License-Identifier: GPL-3.0-or-later
// Ogre vertex element types and semantics: sizes, names, and decoders/encoders of one element.
// The rest of the code reads and writes vertex attributes only through these functions.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string_view>

namespace meshpress::model {

// VertexElementType codes as stored in Ogre files (ogre-mesh-format.md 4.2).
enum VertexType : std::uint16_t {
  kFloat1 = 0,
  kFloat2 = 1,
  kFloat3 = 2,
  kFloat4 = 3,
  kColour = 4,  // legacy packed colour, byte order ambiguous; decoded as ABGR (bytes R,G,B,A)
  kShort1 = 5,
  kShort2 = 6,
  kShort3 = 7,
  kShort4 = 8,
  kUByte4 = 9,
  kColourArgb = 10,  // packed u32 0xAARRGGBB
  kColourAbgr = 11,  // packed u32 0xAABBGGRR
  kDouble1 = 12,
  kDouble2 = 13,
  kDouble3 = 14,
  kDouble4 = 15,
  kUShort1 = 16,
  kUShort2 = 17,
  kUShort3 = 18,
  kUShort4 = 19,
  kInt1 = 20,
  kInt2 = 21,
  kInt3 = 22,
  kInt4 = 23,
  kUInt1 = 24,
  kUInt2 = 25,
  kUInt3 = 26,
  kUInt4 = 27,
  kByte4 = 28,
  kByte4Norm = 29,
  kUByte4Norm = 30,
  kShort2Norm = 31,
  kShort4Norm = 32,
  kUShort2Norm = 33,
  kUShort4Norm = 34,
  kInt1010102Norm = 35,
  kHalf1 = 36,
  kHalf2 = 37,
  kHalf3 = 38,
  kHalf4 = 39,
};
inline constexpr std::uint16_t kMaxVertexType = 39;

// VertexElementSemantic codes (4.1).
enum VertexSemantic : std::uint16_t {
  kPosition = 1,
  kBlendWeights = 2,
  kBlendIndices = 3,
  kNormal = 4,
  kDiffuse = 5,
  kSpecular = 6,
  kTexCoord = 7,
  kBinormal = 8,
  kTangent = 9,
};
inline constexpr std::uint16_t kMaxVertexSemantic = 9;

// Static facts about one type code.
struct VertexTypeInfo {
  std::string_view name;        // Ogre's name without VET_, e.g. "FLOAT3", "HALF3"
  std::uint8_t size = 0;        // bytes of one element; 0 for an unknown code
  std::uint8_t components = 0;  // decoded components (a packed colour counts 4: r,g,b,a)
  std::uint8_t swap_unit = 0;   // byte-swap unit in big-endian files: 0 none, 2, 4 or 8
  // First Ogre release knowing it, 0 for "always": 1.x as 1000 + 10 * minor + patch (1090 = 1.9,
  // 1107 = 1.10.7), later as 100 * major + minor (1304 = 13.4), so newer is larger.
  std::uint16_t first_ogre = 0;
  bool known() const { return size != 0; }
};

// Information for `type`; a default VertexTypeInfo (size 0) for codes > 39.
const VertexTypeInfo& TypeInfo(std::uint16_t type);
// "POSITION", "TEXTURE_COORDINATES"...; "UNKNOWN" for other codes.
std::string_view SemanticName(std::uint16_t semantic);

// Decodes one element at `p` (little-endian bytes, TypeInfo(type).size of them) into up to
// four doubles; unused components are 0, except the 4th which is 1 for 3-component types.
// Normalised types map to their normalised range (UBYTE4_NORM to 0..1, SHORT2_NORM to
// -1..1 with -32768 -> -1); colours give r, g, b, a in 0..1 whatever their packing;
// INT_10_10_10_2_NORM gives x/511, y/511, z/511 and the unnormalised 2-bit w.
// Unknown types decode as all zeros.
std::array<double, 4> DecodeElement(std::uint16_t type, const std::uint8_t* p);

// Encodes up to four components into TypeInfo(type).size bytes at `p` (little-endian), the
// inverse of DecodeElement: values are rounded to nearest (halves away from zero for integer
// codes, to even for FLOAT and HALF) and clamped to the type's range. For every type and every
// bit pattern b that DecodeElement turns into finite values v, EncodeElement(v) gives back b,
// except for duplicate encodings: the most negative code of a normalised signed type (-128,
// -32768) decodes to -1 like the next one, and -1 encodes as that next one (-127, -32767).
void EncodeElement(std::uint16_t type, const std::array<double, 4>& v, std::uint8_t* p);

// IEEE-754 binary16 <-> binary32, round to nearest even; NaN stays NaN (payload kept
// where it fits), infinities stay infinite.
float HalfToFloat(std::uint16_t h);
std::uint16_t FloatToHalf(float f);

// Byte-swaps one element of `type` in place between file order and little-endian: each
// component by its own size (4.5); legacy colours 4/10/11 as one 32-bit word; byte types
// untouched. Applying it twice restores the bytes.
void SwapElement(std::uint16_t type, std::uint8_t* p);

}  // namespace meshpress::model
