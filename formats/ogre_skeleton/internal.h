// SPDX-License-Identifier: GPL-3.0-or-later
// What the .skeleton reader and writer share: the sizes of Appendix A and the version lookup.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace meshpress::formats::ogre_skeleton {

inline constexpr std::size_t kChunkHeaderSize = 6;
// Declared lengths as Ogre writes them (ogre-skeleton-format.md Appendix A). The bone's does
// not count the name; Ogre reads a scale iff the length is above the one without it.
inline constexpr std::uint32_t kBoneLength = 36;
inline constexpr std::uint32_t kBoneScaledLength = 48;
inline constexpr std::uint32_t kKeyframeLength = 38;
inline constexpr std::uint32_t kKeyframeScaledLength = 50;
inline constexpr std::uint32_t kBlendModeLength = 8;

// The header string `raw` stands for (model::kSkeletonVersion110 or 180): the exact string, or
// the string with one trailing 0x0D, which Ogre drops; nullptr for any other.
const char* FindVersionByHeader(std::string_view raw);

// Compares version strings by content (never by address: a string literal may have several
// addresses, e.g. in a sanitizer build); false when `a` is nullptr.
inline bool SameVersion(const char* a, const char* b) {
  return a != nullptr && std::string_view(a) == b;
}

// The ids Ogre's top-level loop processes (1.5): 0x1010 0x2000 0x3000 0x4000 0x5000.
bool IsTopLevelId(std::uint16_t id);

}  // namespace meshpress::formats::ogre_skeleton
