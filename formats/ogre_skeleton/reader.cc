// SPDX-License-Identifier: GPL-3.0-or-later
// The .skeleton reader: Ogre's walk (ogre-skeleton-format.md 1.5), with its errors made clear.
#include "formats/ogre_skeleton/ogre_skeleton.h"

namespace meshpress::formats::ogre_skeleton {

Result<model::Skeleton> Read(std::span<const std::uint8_t>, Diagnostics&, const ReadOptions&) {
  return Status(ErrorCode::kUnsupported, "the .skeleton reader is not written yet");
}

int Probe(std::span<const std::uint8_t>) { return 0; }

}  // namespace meshpress::formats::ogre_skeleton
