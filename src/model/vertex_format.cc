// SPDX-License-Identifier: GPL-3.0-or-later
// Type table, half-float conversion and per-element decode/encode/swap of Ogre vertex data.
#include "src/model/vertex_format.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

namespace meshpress::model {
namespace {

// How one component is stored; the public table says how many there are.
enum class Kind : std::uint8_t {
  kNone,
  kF32,
  kF64,
  kHalf,
  kS8,
  kU8,
  kS16,
  kU16,
  kS32,
  kU32,
  kS8Norm,
  kU8Norm,  // also the legacy colours 4 and 11, whose bytes are R,G,B,A
  kS16Norm,
  kU16Norm,
  kColourArgb,  // bytes B,G,R,A
  kPacked1010102,
};

struct TypeRow {
  VertexTypeInfo info;
  Kind kind;
};

// Sizes and releases from ogre-mesh-format.md 4.2; swap units from 4.3 and 4.5.
constexpr std::array<TypeRow, kMaxVertexType + 1> kTypes = {{
    {{"FLOAT1", 4, 1, 4, 0}, Kind::kF32},
    {{"FLOAT2", 8, 2, 4, 0}, Kind::kF32},
    {{"FLOAT3", 12, 3, 4, 0}, Kind::kF32},
    {{"FLOAT4", 16, 4, 4, 0}, Kind::kF32},
    {{"COLOUR", 4, 4, 4, 0}, Kind::kU8Norm},
    {{"SHORT1", 2, 1, 2, 0}, Kind::kS16},
    {{"SHORT2", 4, 2, 2, 0}, Kind::kS16},
    {{"SHORT3", 6, 3, 2, 0}, Kind::kS16},
    {{"SHORT4", 8, 4, 2, 0}, Kind::kS16},
    {{"UBYTE4", 4, 4, 0, 0}, Kind::kU8},
    {{"COLOUR_ARGB", 4, 4, 4, 0}, Kind::kColourArgb},
    {{"COLOUR_ABGR", 4, 4, 4, 0}, Kind::kU8Norm},
    {{"DOUBLE1", 8, 1, 8, 1090}, Kind::kF64},
    {{"DOUBLE2", 16, 2, 8, 1090}, Kind::kF64},
    {{"DOUBLE3", 24, 3, 8, 1090}, Kind::kF64},
    {{"DOUBLE4", 32, 4, 8, 1090}, Kind::kF64},
    {{"USHORT1", 2, 1, 2, 1090}, Kind::kU16},
    {{"USHORT2", 4, 2, 2, 1090}, Kind::kU16},
    {{"USHORT3", 6, 3, 2, 1090}, Kind::kU16},
    {{"USHORT4", 8, 4, 2, 1090}, Kind::kU16},
    {{"INT1", 4, 1, 4, 1090}, Kind::kS32},
    {{"INT2", 8, 2, 4, 1090}, Kind::kS32},
    {{"INT3", 12, 3, 4, 1090}, Kind::kS32},
    {{"INT4", 16, 4, 4, 1090}, Kind::kS32},
    {{"UINT1", 4, 1, 4, 1090}, Kind::kU32},
    {{"UINT2", 8, 2, 4, 1090}, Kind::kU32},
    {{"UINT3", 12, 3, 4, 1090}, Kind::kU32},
    {{"UINT4", 16, 4, 4, 1090}, Kind::kU32},
    {{"BYTE4", 4, 4, 0, 1107}, Kind::kS8},
    {{"BYTE4_NORM", 4, 4, 0, 1107}, Kind::kS8Norm},
    {{"UBYTE4_NORM", 4, 4, 0, 1107}, Kind::kU8Norm},
    {{"SHORT2_NORM", 4, 2, 2, 1107}, Kind::kS16Norm},
    {{"SHORT4_NORM", 8, 4, 2, 1107}, Kind::kS16Norm},
    {{"USHORT2_NORM", 4, 2, 2, 1107}, Kind::kU16Norm},
    {{"USHORT4_NORM", 8, 4, 2, 1107}, Kind::kU16Norm},
    {{"INT_10_10_10_2_NORM", 4, 4, 4, 1304}, Kind::kPacked1010102},
    {{"HALF1", 2, 1, 2, 1403}, Kind::kHalf},
    {{"HALF2", 4, 2, 2, 1403}, Kind::kHalf},
    {{"HALF3", 6, 3, 2, 1403}, Kind::kHalf},
    {{"HALF4", 8, 4, 2, 1403}, Kind::kHalf},
}};

constexpr VertexTypeInfo kUnknownType{};

Kind KindOf(std::uint16_t type) { return type <= kMaxVertexType ? kTypes[type].kind : Kind::kNone; }

// Files are little-endian; reversing on a big-endian host keeps the functions host-independent.
template <typename T>
T Load(const std::uint8_t* p) {
  std::uint8_t bytes[sizeof(T)];
  std::memcpy(bytes, p, sizeof(T));
  if constexpr (std::endian::native == std::endian::big) std::reverse(bytes, bytes + sizeof(T));
  T value;
  std::memcpy(&value, bytes, sizeof(T));
  return value;
}

template <typename T>
void Store(T value, std::uint8_t* p) {
  std::uint8_t bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  if constexpr (std::endian::native == std::endian::big) std::reverse(bytes, bytes + sizeof(T));
  std::memcpy(p, bytes, sizeof(T));
}

// Rounds half away from zero and clamps to [lo, hi]; NaN becomes 0 because converting NaN to
// an integer is undefined behaviour.
template <typename Int>
Int RoundClamp(double x, double lo, double hi) {
  double r = std::round(x);
  if (std::isnan(r)) return 0;
  return static_cast<Int>(std::clamp(r, lo, hi));
}

template <typename Int>
Int RoundClampFull(double x) {
  return RoundClamp<Int>(x, static_cast<double>(std::numeric_limits<Int>::min()),
                         static_cast<double>(std::numeric_limits<Int>::max()));
}

// Signed normalised values follow D3D10/GL 4.2: max(x/max, -1), so the most negative code and
// the next one both mean -1; the encoder writes the symmetric one (-max).
template <typename Int>
double DecodeSignedNorm(Int x) {
  constexpr double kMax = std::numeric_limits<Int>::max();
  return std::max(static_cast<double>(x) / kMax, -1.0);
}

template <typename Int>
Int EncodeSignedNorm(double v) {
  constexpr double kMax = std::numeric_limits<Int>::max();
  return RoundClamp<Int>(v * kMax, -kMax, kMax);
}

template <typename UInt>
double DecodeUnsignedNorm(UInt x) {
  constexpr double kMax = std::numeric_limits<UInt>::max();
  return static_cast<double>(x) / kMax;
}

template <typename UInt>
UInt EncodeUnsignedNorm(double v) {
  constexpr double kMax = std::numeric_limits<UInt>::max();
  return RoundClamp<UInt>(v * kMax, 0.0, kMax);
}

// Sign-extends the low `bits` bits of `field`.
std::int32_t SignExtend(std::uint32_t field, int bits) {
  const std::uint32_t sign = 1u << (bits - 1);
  field &= (sign << 1) - 1u;
  return static_cast<std::int32_t>(field ^ sign) - static_cast<std::int32_t>(sign);
}

// Rounds an IEEE binary float given by its bits (kMantBits fraction bits, kExpBits exponent
// bits) to binary16, nearest even. Used for doubles as well because going through float would
// round twice: 1 + 2^-11 + 2^-40 becomes the tie 1 + 2^-11 in float and then 1.0, not 1 + 2^-10.
template <int kMantBits, int kExpBits, typename UInt>
std::uint16_t ToHalf(UInt bits) {
  constexpr int kBias = (1 << (kExpBits - 1)) - 1;
  constexpr int kDrop = kMantBits - 10;  // fraction bits a normal half does not keep
  constexpr UInt kOne = 1;
  const auto sign = static_cast<std::uint32_t>((bits >> (kMantBits + kExpBits - 15)) & 0x8000u);
  const auto exp = static_cast<int>((bits >> kMantBits) & ((kOne << kExpBits) - 1));
  const UInt mant = bits & ((kOne << kMantBits) - 1);
  if (exp == (1 << kExpBits) - 1) {
    if (mant == 0) return static_cast<std::uint16_t>(sign | 0x7C00u);
    // Keep the payload's top bits; if they are all zero, set the quiet bit so it stays NaN.
    auto payload = static_cast<std::uint32_t>(mant >> kDrop);
    if (payload == 0) payload = 0x200u;
    return static_cast<std::uint16_t>(sign | 0x7C00u | payload);
  }
  const int e = exp - kBias;
  if (e > 15) return static_cast<std::uint16_t>(sign | 0x7C00u);
  if (e >= -14) {
    // Normal half. A rounding carry out of the fraction bumps the exponent, and out of
    // exponent 30 gives 0x7C00 = inf, both by plain integer addition.
    auto h = (static_cast<std::uint32_t>(e + 15) << 10) | static_cast<std::uint32_t>(mant >> kDrop);
    const UInt rest = mant & ((kOne << kDrop) - 1);
    const UInt half_way = kOne << (kDrop - 1);
    if (rest > half_way || (rest == half_way && (h & 1u) != 0)) ++h;
    return static_cast<std::uint16_t>(sign | h);
  }
  // Half subnormal or zero: the result counts units of 2^-24, i.e. m * 2^(e - kMantBits + 24).
  // Source subnormals (exp 0) are far below 2^-25 and round to zero.
  const int shift = kMantBits - 24 - e;  // > kDrop
  if (exp == 0 || shift > kMantBits + 1) return static_cast<std::uint16_t>(sign);
  const UInt m = mant | (kOne << kMantBits);
  auto h = static_cast<std::uint32_t>(m >> shift);
  const UInt rest = m & ((kOne << shift) - 1);
  const UInt half_way = kOne << (shift - 1);
  if (rest > half_way || (rest == half_way && (h & 1u) != 0)) ++h;  // may carry into 0x400
  return static_cast<std::uint16_t>(sign | h);
}

}  // namespace

const VertexTypeInfo& TypeInfo(std::uint16_t type) {
  return type <= kMaxVertexType ? kTypes[type].info : kUnknownType;
}

std::string_view SemanticName(std::uint16_t semantic) {
  // Ogre 1.x names; master renamed DIFFUSE/SPECULAR to COLOUR/COLOUR2 but files carry codes.
  static constexpr std::array<std::string_view, kMaxVertexSemantic + 1> kNames = {
      "UNKNOWN", "POSITION", "BLEND_WEIGHTS",       "BLEND_INDICES", "NORMAL",
      "DIFFUSE", "SPECULAR", "TEXTURE_COORDINATES", "BINORMAL",      "TANGENT",
  };
  return semantic <= kMaxVertexSemantic ? kNames[semantic] : kNames[0];
}

float HalfToFloat(std::uint16_t h) {
  const std::uint32_t sign = static_cast<std::uint32_t>(h & 0x8000u) << 16;
  std::uint32_t exp = (h >> 10) & 0x1Fu;
  std::uint32_t mant = h & 0x3FFu;
  std::uint32_t bits;
  if (exp == 0x1F) {
    bits = sign | 0x7F800000u | (mant << 13);  // inf, or NaN with its payload
  } else if (exp != 0) {
    bits = sign | ((exp + 112u) << 23) | (mant << 13);  // rebias 15 -> 127
  } else if (mant == 0) {
    bits = sign;
  } else {
    // Every half subnormal is a float normal: shift the leading 1 into the hidden bit.
    exp = 113;  // exponent of mant bit 10 (2^-14) in float bias, before normalising
    while ((mant & 0x400u) == 0) {
      mant <<= 1;
      --exp;
    }
    bits = sign | (exp << 23) | ((mant & 0x3FFu) << 13);
  }
  return std::bit_cast<float>(bits);
}

std::uint16_t FloatToHalf(float f) { return ToHalf<23, 8>(std::bit_cast<std::uint32_t>(f)); }

std::array<double, 4> DecodeElement(std::uint16_t type, const std::uint8_t* p) {
  std::array<double, 4> v = {0.0, 0.0, 0.0, 0.0};
  const Kind kind = KindOf(type);
  const int n = TypeInfo(type).components;
  switch (kind) {
    case Kind::kNone:
      return v;
    case Kind::kColourArgb:
      v = {p[2] / 255.0, p[1] / 255.0, p[0] / 255.0, p[3] / 255.0};
      return v;
    case Kind::kPacked1010102: {
      const std::uint32_t w = Load<std::uint32_t>(p);
      // No clamping: -512/511 is slightly below -1, as in Ogre's unpacker.
      for (int i = 0; i < 3; ++i) v[i] = SignExtend(w >> (10 * i), 10) / 511.0;
      v[3] = SignExtend(w >> 30, 2);
      return v;
    }
    default:
      break;
  }
  for (int i = 0; i < n; ++i) {
    double& out = v[i];
    switch (kind) {
      case Kind::kF32:
        out = Load<float>(p + 4 * i);
        break;
      case Kind::kF64:
        out = Load<double>(p + 8 * i);
        break;
      case Kind::kHalf:
        out = HalfToFloat(Load<std::uint16_t>(p + 2 * i));
        break;
      case Kind::kS8:
        out = static_cast<std::int8_t>(p[i]);
        break;
      case Kind::kU8:
        out = p[i];
        break;
      case Kind::kS16:
        out = Load<std::int16_t>(p + 2 * i);
        break;
      case Kind::kU16:
        out = Load<std::uint16_t>(p + 2 * i);
        break;
      case Kind::kS32:
        out = Load<std::int32_t>(p + 4 * i);
        break;
      case Kind::kU32:
        out = Load<std::uint32_t>(p + 4 * i);
        break;
      case Kind::kS8Norm:
        out = DecodeSignedNorm(static_cast<std::int8_t>(p[i]));
        break;
      case Kind::kU8Norm:
        out = DecodeUnsignedNorm(p[i]);
        break;
      case Kind::kS16Norm:
        out = DecodeSignedNorm(Load<std::int16_t>(p + 2 * i));
        break;
      case Kind::kU16Norm:
        out = DecodeUnsignedNorm(Load<std::uint16_t>(p + 2 * i));
        break;
      case Kind::kNone:
      case Kind::kColourArgb:
      case Kind::kPacked1010102:
        break;
    }
  }
  // Like a GPU fetching a 3-component attribute into a vec4.
  if (n == 3) v[3] = 1.0;
  return v;
}

void EncodeElement(std::uint16_t type, const std::array<double, 4>& v, std::uint8_t* p) {
  const Kind kind = KindOf(type);
  const int n = TypeInfo(type).components;
  switch (kind) {
    case Kind::kNone:
      return;
    case Kind::kColourArgb:
      p[0] = EncodeUnsignedNorm<std::uint8_t>(v[2]);
      p[1] = EncodeUnsignedNorm<std::uint8_t>(v[1]);
      p[2] = EncodeUnsignedNorm<std::uint8_t>(v[0]);
      p[3] = EncodeUnsignedNorm<std::uint8_t>(v[3]);
      return;
    case Kind::kPacked1010102: {
      std::uint32_t w = 0;
      for (int i = 0; i < 3; ++i) {
        const auto x = RoundClamp<std::int32_t>(v[i] * 511.0, -512.0, 511.0);
        w |= (static_cast<std::uint32_t>(x) & 0x3FFu) << (10 * i);
      }
      const auto hand = RoundClamp<std::int32_t>(v[3], -2.0, 1.0);
      w |= (static_cast<std::uint32_t>(hand) & 0x3u) << 30;
      Store(w, p);
      return;
    }
    default:
      break;
  }
  for (int i = 0; i < n; ++i) {
    const double x = v[i];
    switch (kind) {
      case Kind::kF32:
        Store(static_cast<float>(x), p + 4 * i);
        break;
      case Kind::kF64:
        Store(x, p + 8 * i);
        break;
      case Kind::kHalf:
        Store(ToHalf<52, 11>(std::bit_cast<std::uint64_t>(x)), p + 2 * i);
        break;
      case Kind::kS8:
        p[i] = static_cast<std::uint8_t>(RoundClampFull<std::int8_t>(x));
        break;
      case Kind::kU8:
        p[i] = RoundClampFull<std::uint8_t>(x);
        break;
      case Kind::kS16:
        Store(RoundClampFull<std::int16_t>(x), p + 2 * i);
        break;
      case Kind::kU16:
        Store(RoundClampFull<std::uint16_t>(x), p + 2 * i);
        break;
      case Kind::kS32:
        Store(RoundClampFull<std::int32_t>(x), p + 4 * i);
        break;
      case Kind::kU32:
        Store(RoundClampFull<std::uint32_t>(x), p + 4 * i);
        break;
      case Kind::kS8Norm:
        p[i] = static_cast<std::uint8_t>(EncodeSignedNorm<std::int8_t>(x));
        break;
      case Kind::kU8Norm:
        p[i] = EncodeUnsignedNorm<std::uint8_t>(x);
        break;
      case Kind::kS16Norm:
        Store(EncodeSignedNorm<std::int16_t>(x), p + 2 * i);
        break;
      case Kind::kU16Norm:
        Store(EncodeUnsignedNorm<std::uint16_t>(x), p + 2 * i);
        break;
      case Kind::kNone:
      case Kind::kColourArgb:
      case Kind::kPacked1010102:
        break;
    }
  }
}

void SwapElement(std::uint16_t type, std::uint8_t* p) {
  const VertexTypeInfo& info = TypeInfo(type);
  if (info.swap_unit < 2) return;
  for (std::uint8_t* unit = p; unit < p + info.size; unit += info.swap_unit)
    std::reverse(unit, unit + info.swap_unit);
}

}  // namespace meshpress::model
