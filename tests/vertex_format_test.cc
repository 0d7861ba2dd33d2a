// SPDX-License-Identifier: GPL-3.0-or-later
// Property tests of the vertex type table, half conversion and element decode/encode/swap.
#include "src/model/vertex_format.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

namespace meshpress::model {
namespace {

using Bytes = std::vector<std::uint8_t>;

bool IsHalfNaN(std::uint16_t h) { return (h & 0x7C00u) == 0x7C00u && (h & 0x3FFu) != 0; }

Bytes Encode(std::uint16_t type, const std::array<double, 4>& v) {
  Bytes out(TypeInfo(type).size, 0xCD);
  EncodeElement(type, v, out.data());
  return out;
}

Bytes RoundTrip(std::uint16_t type, const Bytes& in) {
  return Encode(type, DecodeElement(type, in.data()));
}

// Written from ogre-mesh-format.md 4.2 independently of the implementation's table.
constexpr std::uint8_t kSpecSizes[40] = {4,  8,  12, 16, 4, 2, 4, 6, 8,  4,  4, 4, 8,  16,
                                         24, 32, 2,  4,  6, 8, 4, 8, 12, 16, 4, 8, 12, 16,
                                         4,  4,  4,  4,  8, 4, 8, 4, 2,  4,  6, 8};
constexpr std::uint8_t kSpecComponents[40] = {1, 2, 3, 4, 4, 1, 2, 3, 4, 4, 4, 4, 1, 2,
                                              3, 4, 1, 2, 3, 4, 1, 2, 3, 4, 1, 2, 3, 4,
                                              4, 4, 4, 2, 4, 2, 4, 4, 1, 2, 3, 4};

TEST(TypeInfoTest, SizesAndComponentsMatchTheSpecTable) {
  for (std::uint16_t t = 0; t <= kMaxVertexType; ++t) {
    SCOPED_TRACE(t);
    EXPECT_TRUE(TypeInfo(t).known());
    EXPECT_EQ(TypeInfo(t).size, kSpecSizes[t]);
    EXPECT_EQ(TypeInfo(t).components, kSpecComponents[t]);
    EXPECT_FALSE(TypeInfo(t).name.empty());
    // Components of the swap unit tile the element exactly.
    if (TypeInfo(t).swap_unit != 0) {
      EXPECT_EQ(TypeInfo(t).size % TypeInfo(t).swap_unit, 0);
    }
  }
}

TEST(TypeInfoTest, CodesAbove39AreUnknown) {
  for (std::uint16_t t : {std::uint16_t{40}, std::uint16_t{41}, std::uint16_t{0xFFFF}}) {
    EXPECT_FALSE(TypeInfo(t).known());
    EXPECT_EQ(TypeInfo(t).size, 0);
    EXPECT_EQ(TypeInfo(t).components, 0);
  }
}

TEST(TypeInfoTest, NamesSwapUnitsAndReleases) {
  EXPECT_EQ(TypeInfo(kFloat3).name, "FLOAT3");
  EXPECT_EQ(TypeInfo(kColourArgb).name, "COLOUR_ARGB");
  EXPECT_EQ(TypeInfo(kInt1010102Norm).name, "INT_10_10_10_2_NORM");
  EXPECT_EQ(TypeInfo(kHalf3).name, "HALF3");
  EXPECT_EQ(TypeInfo(kUByte4Norm).name, "UBYTE4_NORM");

  EXPECT_EQ(TypeInfo(kFloat2).swap_unit, 4);
  EXPECT_EQ(TypeInfo(kColour).swap_unit, 4);
  EXPECT_EQ(TypeInfo(kColourAbgr).swap_unit, 4);
  EXPECT_EQ(TypeInfo(kDouble3).swap_unit, 8);
  EXPECT_EQ(TypeInfo(kShort2Norm).swap_unit, 2);
  EXPECT_EQ(TypeInfo(kHalf1).swap_unit, 2);
  EXPECT_EQ(TypeInfo(kInt1010102Norm).swap_unit, 4);
  for (std::uint16_t t : {kUByte4, kUByte4Norm, kByte4, kByte4Norm})
    EXPECT_EQ(TypeInfo(t).swap_unit, 0) << t;

  EXPECT_EQ(TypeInfo(kColourAbgr).first_ogre, 0);
  EXPECT_EQ(TypeInfo(kDouble1).first_ogre, 1090);
  EXPECT_EQ(TypeInfo(kUInt4).first_ogre, 1090);
  EXPECT_EQ(TypeInfo(kByte4).first_ogre, 1107);
  EXPECT_EQ(TypeInfo(kUShort4Norm).first_ogre, 1107);
  EXPECT_EQ(TypeInfo(kInt1010102Norm).first_ogre, 1304);
  EXPECT_EQ(TypeInfo(kHalf4).first_ogre, 1403);
}

TEST(SemanticNameTest, KnownAndUnknown) {
  EXPECT_EQ(SemanticName(kPosition), "POSITION");
  EXPECT_EQ(SemanticName(kTexCoord), "TEXTURE_COORDINATES");
  EXPECT_EQ(SemanticName(kTangent), "TANGENT");
  EXPECT_EQ(SemanticName(0), "UNKNOWN");
  EXPECT_EQ(SemanticName(10), "UNKNOWN");
  EXPECT_EQ(SemanticName(0xFFFF), "UNKNOWN");
}

TEST(HalfTest, AllBitPatternsRoundTrip) {
  for (std::uint32_t i = 0; i <= 0xFFFF; ++i) {
    const auto h = static_cast<std::uint16_t>(i);
    const float f = HalfToFloat(h);
    if (IsHalfNaN(h)) {
      ASSERT_TRUE(std::isnan(f)) << h;
      ASSERT_TRUE(IsHalfNaN(FloatToHalf(f))) << h;
    } else {
      ASSERT_EQ(FloatToHalf(f), h) << h;
    }
  }
}

TEST(HalfTest, KnownValues) {
  EXPECT_EQ(HalfToFloat(0x3C00), 1.0f);
  EXPECT_EQ(HalfToFloat(0xC000), -2.0f);
  EXPECT_EQ(HalfToFloat(0x7BFF), 65504.0f);
  EXPECT_EQ(HalfToFloat(0x0400), std::ldexp(1.0f, -14));
  EXPECT_EQ(HalfToFloat(0x0001), std::ldexp(1.0f, -24));
  EXPECT_EQ(HalfToFloat(0x03FF), std::ldexp(1023.0f, -24));
  EXPECT_EQ(HalfToFloat(0x7C00), std::numeric_limits<float>::infinity());
  EXPECT_EQ(HalfToFloat(0xFC00), -std::numeric_limits<float>::infinity());
  EXPECT_TRUE(std::signbit(HalfToFloat(0x8000)));
  EXPECT_EQ(HalfToFloat(0x8000), 0.0f);
}

TEST(HalfTest, FloatToHalfRounding) {
  // Ties to even in the normal range: 1 + 2^-11 lies halfway between 0x3C00 and 0x3C01.
  EXPECT_EQ(FloatToHalf(1.0f + std::ldexp(1.0f, -11)), 0x3C00);
  EXPECT_EQ(FloatToHalf(1.0f + 3 * std::ldexp(1.0f, -11)), 0x3C02);
  EXPECT_EQ(FloatToHalf(1.0f + std::ldexp(1.0f, -11) + std::ldexp(1.0f, -20)), 0x3C01);
  // Subnormals: exact, ties to even, and the carry from the largest one into 0x0400.
  EXPECT_EQ(FloatToHalf(std::ldexp(1023.0f, -24)), 0x03FF);
  EXPECT_EQ(FloatToHalf(std::ldexp(1.0f, -24)), 0x0001);
  EXPECT_EQ(FloatToHalf(std::ldexp(1.0f, -25)), 0x0000);
  EXPECT_EQ(FloatToHalf(std::nextafter(std::ldexp(1.0f, -25), 1.0f)), 0x0001);
  EXPECT_EQ(FloatToHalf(std::ldexp(3.0f, -25)), 0x0002);
  EXPECT_EQ(FloatToHalf(std::ldexp(2047.0f, -25)), 0x0400);
  EXPECT_EQ(FloatToHalf(std::ldexp(1.0f, -14)), 0x0400);
  EXPECT_EQ(FloatToHalf(1e-40f), 0x0000);  // float subnormal
  EXPECT_EQ(FloatToHalf(-1e-40f), 0x8000);
  EXPECT_EQ(FloatToHalf(-0.0f), 0x8000);
  // Top of the range: 65504 is the largest finite half, 65520 the tie with "65536" -> inf.
  EXPECT_EQ(FloatToHalf(65504.0f), 0x7BFF);
  EXPECT_EQ(FloatToHalf(65519.996f), 0x7BFF);
  EXPECT_EQ(FloatToHalf(65520.0f), 0x7C00);
  EXPECT_EQ(FloatToHalf(-65520.0f), 0xFC00);
  EXPECT_EQ(FloatToHalf(1e10f), 0x7C00);
  EXPECT_EQ(FloatToHalf(std::numeric_limits<float>::max()), 0x7C00);
  EXPECT_EQ(FloatToHalf(std::numeric_limits<float>::infinity()), 0x7C00);
  EXPECT_EQ(FloatToHalf(-std::numeric_limits<float>::infinity()), 0xFC00);
  EXPECT_TRUE(IsHalfNaN(FloatToHalf(std::numeric_limits<float>::quiet_NaN())));
  // A NaN whose payload lives only in bits the half drops must not turn into infinity.
  EXPECT_TRUE(IsHalfNaN(FloatToHalf(std::bit_cast<float>(0x7F800001u))));
  EXPECT_TRUE(IsHalfNaN(FloatToHalf(std::bit_cast<float>(0xFF800FFFu))));
}

// Every midpoint between neighbouring halves (exact in float) rounds to the even one, and the
// floats just beside it round to the nearer one.
TEST(HalfTest, EveryMidpointRoundsToEven) {
  for (std::uint32_t sign : {0x0000u, 0x8000u}) {
    for (std::uint32_t lo = 0; lo < 0x7C00; ++lo) {
      const auto a = static_cast<std::uint16_t>(sign | lo);
      const auto b = static_cast<std::uint16_t>(sign | (lo + 1));
      // b = 0x7C00 is infinity; the midpoint is then 65520, computed from the would-be 65536.
      const double fb = (lo + 1 == 0x7C00) ? (sign ? -65536.0 : 65536.0) : HalfToFloat(b);
      const auto mid = static_cast<float>((static_cast<double>(HalfToFloat(a)) + fb) / 2);
      ASSERT_EQ(static_cast<double>(mid), (static_cast<double>(HalfToFloat(a)) + fb) / 2);
      const std::uint16_t even = (lo & 1u) == 0 ? a : b;
      ASSERT_EQ(FloatToHalf(mid), even) << lo;
      ASSERT_EQ(FloatToHalf(std::nextafter(mid, 0.0f)), a) << lo;
      ASSERT_EQ(FloatToHalf(std::nextafter(mid, sign ? -1e30f : 1e30f)), b) << lo;
    }
  }
}

TEST(HalfTest, RandomFloatsRoundToANearestHalf) {
  std::mt19937 rng(12345);
  for (int i = 0; i < 200000; ++i) {
    const float f = std::bit_cast<float>(static_cast<std::uint32_t>(rng()));
    if (!std::isfinite(f) || std::fabs(f) >= 65520.0f) continue;
    const std::uint16_t h = FloatToHalf(f);
    ASSERT_FALSE(IsHalfNaN(h));
    const double err = std::fabs(static_cast<double>(HalfToFloat(h)) - f);
    const std::uint16_t mag = h & 0x7FFFu;
    // The neighbours of h of the same sign (towards zero and away from it) are no closer.
    if (mag > 0) {
      const auto down = static_cast<std::uint16_t>(h - 1);
      ASSERT_LE(err, std::fabs(static_cast<double>(HalfToFloat(down)) - f)) << f;
    }
    if (mag < 0x7BFF) {
      const auto up = static_cast<std::uint16_t>(h + 1);
      ASSERT_LE(err, std::fabs(static_cast<double>(HalfToFloat(up)) - f)) << f;
    }
    if (mag == 0 && f != 0.0f) {
      ASSERT_EQ(std::signbit(f), (h & 0x8000u) != 0);
    }
  }
}

TEST(DecodeTest, UnknownTypesDecodeToZerosAndEncodeNothing) {
  const std::uint8_t bytes[8] = {1, 2, 3, 4, 5, 6, 7, 8};
  for (std::uint16_t t : {std::uint16_t{40}, std::uint16_t{0xFFFF}}) {
    EXPECT_EQ(DecodeElement(t, bytes), (std::array<double, 4>{0, 0, 0, 0}));
    std::uint8_t out[4] = {9, 9, 9, 9};
    EncodeElement(t, {1, 1, 1, 1}, out);
    SwapElement(t, out);
    EXPECT_EQ(out[0], 9);
    EXPECT_EQ(out[3], 9);
  }
}

TEST(DecodeTest, UnusedComponentsAndThreeComponentW) {
  const Bytes zeros(32, 0);
  for (std::uint16_t t = 0; t <= kMaxVertexType; ++t) {
    const auto v = DecodeElement(t, zeros.data());
    const int n = TypeInfo(t).components;
    SCOPED_TRACE(t);
    for (int i = n; i < 4; ++i) EXPECT_EQ(v[i], (n == 3 && i == 3) ? 1.0 : 0.0);
  }
  // A 3-component type ignores the 4th value on encode.
  EXPECT_EQ(Encode(kShort3, {1, 2, 3, 99}), (Bytes{1, 0, 2, 0, 3, 0}));
}

TEST(DecodeTest, IntegerTypesDecodeToTheirValues) {
  const Bytes s = {0x00, 0x80, 0xFF, 0x7F, 0x01, 0x00, 0xFF, 0xFF};
  EXPECT_EQ(DecodeElement(kShort4, s.data()), (std::array<double, 4>{-32768, 32767, 1, -1}));
  EXPECT_EQ(DecodeElement(kUShort4, s.data()), (std::array<double, 4>{32768, 32767, 1, 65535}));
  const Bytes i = {0x00, 0x00, 0x00, 0x80, 0xFF, 0xFF, 0xFF, 0xFF};
  EXPECT_EQ(DecodeElement(kInt2, i.data()), (std::array<double, 4>{-2147483648.0, -1, 0, 0}));
  EXPECT_EQ(DecodeElement(kUInt2, i.data()),
            (std::array<double, 4>{2147483648.0, 4294967295.0, 0, 0}));
  const Bytes b = {0x80, 0x7F, 0xFF, 0x00};
  EXPECT_EQ(DecodeElement(kByte4, b.data()), (std::array<double, 4>{-128, 127, -1, 0}));
  EXPECT_EQ(DecodeElement(kUByte4, b.data()), (std::array<double, 4>{128, 127, 255, 0}));
  EXPECT_EQ(DecodeElement(kByte4Norm, b.data()), (std::array<double, 4>{-1, 1, -1.0 / 127, 0}));
  EXPECT_EQ(DecodeElement(kUByte4Norm, b.data()),
            (std::array<double, 4>{128 / 255.0, 127 / 255.0, 1, 0}));
}

TEST(EncodeTest, RoundsToNearestAndClamps) {
  EXPECT_EQ(Encode(kShort2, {1.4, -2.6, 0, 0}), (Bytes{0x01, 0x00, 0xFD, 0xFF}));
  EXPECT_EQ(Encode(kShort2, {1e9, -1e9, 0, 0}), (Bytes{0xFF, 0x7F, 0x00, 0x80}));
  EXPECT_EQ(Encode(kUShort1, {-5, 0, 0, 0}), (Bytes{0x00, 0x00}));
  EXPECT_EQ(Encode(kUByte4, {300, -1, 2.5, std::nan("")}), (Bytes{255, 0, 3, 0}));
  EXPECT_EQ(Encode(kUInt1, {1e20, 0, 0, 0}), (Bytes{0xFF, 0xFF, 0xFF, 0xFF}));
  EXPECT_EQ(Encode(kInt1, {-1e20, 0, 0, 0}), (Bytes{0x00, 0x00, 0x00, 0x80}));
  // Normalised: -1 encodes as the symmetric code, out-of-range values clamp.
  EXPECT_EQ(Encode(kShort2Norm, {-1, 2, 0, 0}), (Bytes{0x01, 0x80, 0xFF, 0x7F}));
  EXPECT_EQ(Encode(kByte4Norm, {-5, 5, 0.5, -0.5}), (Bytes{0x81, 0x7F, 64, 0xC0}));
  EXPECT_EQ(Encode(kUShort2Norm, {-1, 1.5, 0, 0}), (Bytes{0, 0, 0xFF, 0xFF}));
  EXPECT_EQ(Encode(kColourAbgr, {0.5, 1.2, -0.1, 1}), (Bytes{128, 255, 0, 255}));
}

TEST(EncodeTest, FloatsAreBitExactIncludingNegativeZero) {
  const Bytes neg_zero = {0, 0, 0, 0x80};
  EXPECT_EQ(RoundTrip(kFloat1, neg_zero), neg_zero);
  const Bytes neg_zero_d = {0, 0, 0, 0, 0, 0, 0, 0x80};
  EXPECT_EQ(RoundTrip(kDouble1, neg_zero_d), neg_zero_d);
  const Bytes neg_zero_h = {0x00, 0x80};
  EXPECT_EQ(RoundTrip(kHalf1, neg_zero_h), neg_zero_h);
  const Bytes float_subnormal = {1, 0, 0, 0};
  EXPECT_EQ(RoundTrip(kFloat1, float_subnormal), float_subnormal);
}

// Going through float would round 1 + 2^-11 + 2^-40 twice (to the tie, then down to even).
TEST(EncodeTest, HalfEncodesDoublesWithOneRounding) {
  const double x = 1.0 + std::ldexp(1.0, -11) + std::ldexp(1.0, -40);
  EXPECT_EQ(Encode(kHalf1, {x, 0, 0, 0}), (Bytes{0x01, 0x3C}));
  EXPECT_EQ(Encode(kHalf1, {1e300, 0, 0, 0}), (Bytes{0x00, 0x7C}));
  EXPECT_EQ(Encode(kHalf1, {-1e-300, 0, 0, 0}), (Bytes{0x00, 0x80}));
  EXPECT_EQ(Encode(kHalf1, {std::ldexp(1.0, -25) * (1 + 1e-15), 0, 0, 0}), (Bytes{0x01, 0x00}));
  EXPECT_EQ(Encode(kHalf1, {65519.99999, 0, 0, 0}), (Bytes{0xFF, 0x7B}));
}

// Exhaustive over 16-bit component values; x and y get different values so a swapped
// component would show.
TEST(RoundTripTest, All16BitComponentValues) {
  for (std::uint16_t t : {kShort1, kShort2, kUShort1, kUShort2, kShort2Norm, kUShort2Norm,
                          kShort4Norm, kUShort4Norm, kHalf2}) {
    SCOPED_TRACE(TypeInfo(t).name);
    for (std::uint32_t i = 0; i <= 0xFFFF; ++i) {
      Bytes b(TypeInfo(t).size);
      for (std::size_t c = 0; c < b.size() / 2; ++c) {
        const auto value = static_cast<std::uint16_t>(i ^ (c * 0x5555u));
        b[2 * c] = static_cast<std::uint8_t>(value);
        b[2 * c + 1] = static_cast<std::uint8_t>(value >> 8);
      }
      Bytes want = b;
      bool skip = false;
      for (std::size_t c = 0; c < b.size() / 2; ++c) {
        const auto value = static_cast<std::uint16_t>(b[2 * c] | (b[2 * c + 1] << 8));
        if (t == kHalf2 && (value & 0x7C00u) == 0x7C00u) skip = true;  // inf and NaN
        // The documented duplicate: -32768 means -1 like -32767, which is what comes back.
        if ((t == kShort2Norm || t == kShort4Norm) && value == 0x8000u) want[2 * c] = 0x01;
      }
      if (skip) continue;
      ASSERT_EQ(RoundTrip(t, b), want) << i;
    }
  }
}

TEST(RoundTripTest, SignedNormalisedDuplicateOfMinusOne) {
  const Bytes s_min = {0x00, 0x80, 0x01, 0x80};
  const auto v = DecodeElement(kShort2Norm, s_min.data());
  EXPECT_EQ(v[0], -1.0);
  EXPECT_EQ(v[1], -1.0);
  EXPECT_EQ(Encode(kShort2Norm, v), (Bytes{0x01, 0x80, 0x01, 0x80}));
  const Bytes b_min = {0x80, 0x81, 0, 0};
  const auto w = DecodeElement(kByte4Norm, b_min.data());
  EXPECT_EQ(w[0], -1.0);
  EXPECT_EQ(w[1], -1.0);
  EXPECT_EQ(Encode(kByte4Norm, w), (Bytes{0x81, 0x81, 0, 0}));
}

TEST(RoundTripTest, AllByteValuesOfByteTypes) {
  for (std::uint16_t t :
       {kUByte4, kByte4, kByte4Norm, kUByte4Norm, kColour, kColourArgb, kColourAbgr}) {
    SCOPED_TRACE(TypeInfo(t).name);
    for (int i = 0; i < 256; ++i) {
      const Bytes b = {static_cast<std::uint8_t>(i), static_cast<std::uint8_t>(i ^ 0x5A),
                       static_cast<std::uint8_t>(i ^ 0xA5), static_cast<std::uint8_t>(255 - i)};
      Bytes want = b;
      if (t == kByte4Norm)
        for (auto& x : want)
          if (x == 0x80) x = 0x81;
      ASSERT_EQ(RoundTrip(t, b), want) << i;
    }
  }
}

TEST(ColourTest, ArgbAndAbgrByteOrder) {
  // Bytes in a little-endian file.
  const Bytes bytes = {0x10, 0x20, 0x30, 0x40};
  const std::array<double, 4> rgba_direct = {0x10 / 255.0, 0x20 / 255.0, 0x30 / 255.0,
                                             0x40 / 255.0};
  const std::array<double, 4> rgba_swapped = {0x30 / 255.0, 0x20 / 255.0, 0x10 / 255.0,
                                              0x40 / 255.0};
  EXPECT_EQ(DecodeElement(kUByte4Norm, bytes.data()), rgba_direct);
  EXPECT_EQ(DecodeElement(kColourAbgr, bytes.data()), rgba_direct);
  EXPECT_EQ(DecodeElement(kColour, bytes.data()), rgba_direct);
  EXPECT_EQ(DecodeElement(kColourArgb, bytes.data()), rgba_swapped);

  // Opaque pure red as D3D's 0xAARRGGBB and GL's 0xAABBGGRR words.
  EXPECT_EQ(Encode(kColourArgb, {1, 0, 0, 1}), (Bytes{0x00, 0x00, 0xFF, 0xFF}));
  EXPECT_EQ(Encode(kColourAbgr, {1, 0, 0, 1}), (Bytes{0xFF, 0x00, 0x00, 0xFF}));
  const std::uint32_t argb_word = 0xFF804020u;  // A=FF R=80 G=40 B=20
  std::uint8_t le[4];
  for (int i = 0; i < 4; ++i) le[i] = static_cast<std::uint8_t>(argb_word >> (8 * i));
  EXPECT_EQ(DecodeElement(kColourArgb, le),
            (std::array<double, 4>{0x80 / 255.0, 0x40 / 255.0, 0x20 / 255.0, 1.0}));
}

TEST(ColourTest, BigEndianAbgrExampleFromTheSpec) {
  // 1.12.10 -E big stores ABGR (R,G,B,A) = (2,4,5,255) as bytes 255,5,4,2.
  std::uint8_t b[4] = {255, 5, 4, 2};
  SwapElement(kColourAbgr, b);
  EXPECT_EQ(DecodeElement(kColourAbgr, b),
            (std::array<double, 4>{2 / 255.0, 4 / 255.0, 5 / 255.0, 1.0}));
}

TEST(Packed1010102Test, SpecExampleWord) {
  const std::uint32_t word = 0x45B7AB92u;
  std::uint8_t b[4];
  for (int i = 0; i < 4; ++i) b[i] = static_cast<std::uint8_t>(word >> (8 * i));
  const auto v = DecodeElement(kInt1010102Norm, b);
  EXPECT_EQ(v[0], -110 / 511.0);
  EXPECT_EQ(v[1], 490 / 511.0);
  EXPECT_EQ(v[2], 91 / 511.0);
  EXPECT_EQ(v[3], 1.0);
  const double length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  EXPECT_NEAR(length, 0.9988, 1e-4);
  std::uint8_t out[4];
  EncodeElement(kInt1010102Norm, v, out);
  EXPECT_EQ(std::memcmp(out, b, 4), 0);
}

TEST(Packed1010102Test, ExtremesAndClamping) {
  // x = -512 (no clamping on decode), y = 511, z = 0, w = -2.
  const std::uint32_t word = 0x200u | (0x1FFu << 10) | (0x2u << 30);
  std::uint8_t b[4];
  for (int i = 0; i < 4; ++i) b[i] = static_cast<std::uint8_t>(word >> (8 * i));
  const auto v = DecodeElement(kInt1010102Norm, b);
  EXPECT_EQ(v[0], -512 / 511.0);
  EXPECT_LT(v[0], -1.0);
  EXPECT_EQ(v[1], 1.0);
  EXPECT_EQ(v[2], 0.0);
  EXPECT_EQ(v[3], -2.0);
  // Out-of-range inputs clamp to the fields' ranges.
  std::uint8_t out[4];
  EncodeElement(kInt1010102Norm, {-3, 3, 0, 7}, out);
  std::uint32_t got = 0;
  for (int i = 0; i < 4; ++i) got |= static_cast<std::uint32_t>(out[i]) << (8 * i);
  EXPECT_EQ(got, 0x200u | (0x1FFu << 10) | (0x1u << 30));
}

TEST(Packed1010102Test, EveryFieldValueAndRandomWordsRoundTrip) {
  Bytes b(4);
  auto check = [&](std::uint32_t word) {
    for (int i = 0; i < 4; ++i) b[i] = static_cast<std::uint8_t>(word >> (8 * i));
    ASSERT_EQ(RoundTrip(kInt1010102Norm, b), b) << std::hex << word;
  };
  for (std::uint32_t f = 0; f < 1024; ++f)
    for (std::uint32_t w = 0; w < 4; ++w)
      check(f | ((f ^ 0x155u) << 10) | ((1023 - f) << 20) | (w << 30));
  std::mt19937 rng(7);
  for (int i = 0; i < 200000; ++i) check(static_cast<std::uint32_t>(rng()));
}

TEST(SwapTest, SwapsPerComponentSize) {
  auto swapped = [](std::uint16_t t) {
    Bytes b(TypeInfo(t).size);
    for (std::size_t i = 0; i < b.size(); ++i) b[i] = static_cast<std::uint8_t>(i);
    SwapElement(t, b.data());
    return b;
  };
  EXPECT_EQ(swapped(kFloat3), (Bytes{3, 2, 1, 0, 7, 6, 5, 4, 11, 10, 9, 8}));
  EXPECT_EQ(swapped(kHalf3), (Bytes{1, 0, 3, 2, 5, 4}));
  EXPECT_EQ(swapped(kShort2Norm), (Bytes{1, 0, 3, 2}));
  EXPECT_EQ(swapped(kDouble2), (Bytes{7, 6, 5, 4, 3, 2, 1, 0, 15, 14, 13, 12, 11, 10, 9, 8}));
  EXPECT_EQ(swapped(kInt1010102Norm), (Bytes{3, 2, 1, 0}));
  EXPECT_EQ(swapped(kColourArgb), (Bytes{3, 2, 1, 0}));
  EXPECT_EQ(swapped(kColour), (Bytes{3, 2, 1, 0}));
  EXPECT_EQ(swapped(kUByte4), (Bytes{0, 1, 2, 3}));
  EXPECT_EQ(swapped(kUByte4Norm), (Bytes{0, 1, 2, 3}));
  EXPECT_EQ(swapped(kByte4Norm), (Bytes{0, 1, 2, 3}));
}

TEST(SwapTest, BigEndianFloatDecodesAfterSwap) {
  std::uint8_t b[4] = {0x3F, 0x80, 0x00, 0x00};  // 1.0f big-endian
  SwapElement(kFloat1, b);
  EXPECT_EQ(DecodeElement(kFloat1, b)[0], 1.0);
}

TEST(SwapTest, TwiceIsIdentityForEveryType) {
  std::mt19937 rng(99);
  for (std::uint16_t t = 0; t <= kMaxVertexType; ++t) {
    Bytes b(TypeInfo(t).size);
    for (auto& x : b) x = static_cast<std::uint8_t>(rng());
    Bytes c = b;
    SwapElement(t, c.data());
    SwapElement(t, c.data());
    EXPECT_EQ(c, b) << t;
  }
}

// Skips patterns whose decode is not finite and expects the documented duplicates' canonical
// codes instead of the originals.
TEST(RoundTripTest, RandomBytesOfEveryType) {
  std::mt19937 rng(2024);
  for (std::uint16_t t = 0; t <= kMaxVertexType; ++t) {
    SCOPED_TRACE(TypeInfo(t).name);
    int checked = 0;
    for (int iter = 0; iter < 20000; ++iter) {
      Bytes b(TypeInfo(t).size);
      for (auto& x : b) x = static_cast<std::uint8_t>(rng());
      const auto v = DecodeElement(t, b.data());
      if (!std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); })) continue;
      Bytes want = b;
      if (t == kShort2Norm || t == kShort4Norm) {
        for (std::size_t i = 0; i < want.size(); i += 2)
          if (want[i] == 0x00 && want[i + 1] == 0x80) want[i] = 0x01;
      } else if (t == kByte4Norm) {
        for (auto& x : want)
          if (x == 0x80) x = 0x81;
      }
      ASSERT_EQ(RoundTrip(t, b), want);
      ++checked;
    }
    EXPECT_GT(checked, 10000);
  }
}

}  // namespace
}  // namespace meshpress::model
