// SPDX-License-Identifier: GPL-3.0-or-later
// The Ogre binary .skeleton plug-in: reader and writer for both versions ([Serializer_v1.10],
// [Serializer_v1.80]) and both byte orders. See ../shared/docs/ogre-skeleton-format.md.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "src/base/byte_io.h"
#include "src/base/diagnostics.h"
#include "src/base/status.h"
#include "src/model/skeleton.h"

namespace meshpress::formats::ogre_skeleton {

struct ReadOptions {
  // Every chunk length of a skeleton is exact as Ogre writes it (but for the two quirks of
  // Appendix A: the bone's excludes its name, Ogre 1.8/1.9's animation omits its base info),
  // so by default a length that disagrees with its content is an error: that catches
  // truncation and corruption. true reads such files as Ogre does (by content; the length
  // decides only whether a bone or keyframe has a scale), keeping the lengths for rewriting.
  bool ignore_lengths = false;
};

// Parses a whole .skeleton. Errors (kInvalidInput) carry the byte offset and the chunk path
// ("offset 0x1a3c in SKELETON_ANIMATION 'Walk' > SKELETON_ANIMATION_TRACK #3"). The rules of
// model::CheckSkeleton apply: its errors are errors here, its warnings go to `diag`.
Result<model::Skeleton> Read(std::span<const std::uint8_t> bytes, Diagnostics& diag,
                             const ReadOptions& options = {});

struct WriteOptions {
  // Exact header string to write; empty: the skeleton's own version when it is one of the two,
  // else [Serializer_v1.80].
  std::string version;
  std::optional<ByteOrder> byte_order;  // default: the skeleton's
};

// Serialises `skeleton`; a skeleton read from a .skeleton comes back byte-identical when
// written with its own version and byte order. Writing [Serializer_v1.10] drops what it cannot
// hold (the blend mode chunk, base infos) with one loss warning per kind. Errors:
// kUnsupported (unknown version), kProcessing (more than 256 bones, a name with a line feed).
Result<std::vector<std::uint8_t>> Write(const model::Skeleton& skeleton,
                                        const WriteOptions& options, Diagnostics& diag);

// The header string of a version as a user names it: "1.8"/"1.80" -> [Serializer_v1.80],
// "1.0"/"1.1"/"1.10" -> [Serializer_v1.10]; nullptr for any other name.
const char* FindVersionByName(std::string_view name);

// 100 when `head` starts like an Ogre skeleton of a known version, 50 for the skeleton header
// with an unknown version, 0 otherwise.
int Probe(std::span<const std::uint8_t> head);

}  // namespace meshpress::formats::ogre_skeleton
