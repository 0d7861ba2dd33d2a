// SPDX-License-Identifier: GPL-3.0-or-later
// Float32: a float that compares by its bits, so a defaulted operator== means "lossless".
#pragma once

#include <bit>
#include <cstdint>

namespace meshpress {

// Behaves as a float in arithmetic, but two Float32 are equal only when their bit patterns
// are: -0 differs from +0 and a NaN equals the same NaN. The model stores file floats in it.
struct Float32 {
  float value = 0.0f;
  constexpr Float32() = default;
  constexpr Float32(float v) : value(v) {}            // NOLINT: implicit on purpose
  constexpr operator float() const { return value; }  // NOLINT
  std::uint32_t bits() const { return std::bit_cast<std::uint32_t>(value); }
  static Float32 FromBits(std::uint32_t b) { return Float32(std::bit_cast<float>(b)); }
  friend bool operator==(Float32 a, Float32 b) { return a.bits() == b.bits(); }
};
static_assert(sizeof(Float32) == 4);

}  // namespace meshpress
