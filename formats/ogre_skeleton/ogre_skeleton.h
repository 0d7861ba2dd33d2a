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
// ("offset 0x1a3c in SKELETON_ANIMATION 'Walk' > SKELETON_ANIMATION_TRACK #3"; bones,
// animations and links by name once it is read, the others by their 0-based index in the
// parent, "#i"). The rules of model::CheckSkeleton apply: its errors are errors here (at the
// chunk of the element concerned), its warnings go to `diag` as notes. Notes also name:
// unknown chunks kept ("chunks"), stored lengths that differ from Ogre's ("chunk_lengths"),
// parent records and tracks that name a bone stored later ("hierarchy", "animations").
// Cost: one pass, the model's size in memory; nothing is allocated from a value of the file.
Result<model::Skeleton> Read(std::span<const std::uint8_t> bytes, Diagnostics& diag,
                             const ReadOptions& options = {});

struct WriteOptions {
  // Exact header string to write; empty: the skeleton's own version when it is one of the two,
  // else [Serializer_v1.80].
  std::string version;
  std::optional<ByteOrder> byte_order;  // default: the skeleton's
};

// Serialises `skeleton`; a skeleton read from a .skeleton comes back byte-identical when
// written with its own version and byte order (its chunk order, kept lengths and unknown
// chunks as read). New content gets Ogre's layout and lengths (Appendix A). Writing
// [Serializer_v1.10] drops what it cannot hold with one warning per kind: base infos (a loss,
// "base_info") and the blend-mode chunk (a loss, "blend_mode", unless it holds 0, the meaning
// of its absence: then a note). Writing [Serializer_v1.80] for a v1.10 skeleton adds the blend
// mode 0 first, as Ogre does. Unknown chunks cannot be byte-swapped: written as kept, with a
// loss warning ("chunks") in the other byte order. A kept length that contradicts the
// presence of a scale is replaced by Ogre's ("chunk_lengths", a loss). Errors: kUnsupported
// (unknown version), kProcessing (more than 256 bones, a name with a line feed, a chunk over
// 4 GiB, a kept unknown chunk that would not read back as itself).
Result<std::vector<std::uint8_t>> Write(const model::Skeleton& skeleton,
                                        const WriteOptions& options, Diagnostics& diag);

// The name of a skeleton chunk id ("SKELETON_ANIMATION_TRACK"), "" for an unknown id.
std::string_view ChunkName(std::uint16_t id);

// The header string of a version as a user names it: "1.8"/"1.80" -> [Serializer_v1.80],
// "1.0"/"1.1"/"1.10" -> [Serializer_v1.10] (the header strings themselves are accepted too);
// nullptr for any other name.
const char* FindVersionByName(std::string_view name);

// 100 when `head` starts like an Ogre skeleton of a known version, 50 for the skeleton header
// with an unknown version, 0 otherwise.
int Probe(std::span<const std::uint8_t> head);

}  // namespace meshpress::formats::ogre_skeleton
