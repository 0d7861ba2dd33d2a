// SPDX-License-Identifier: GPL-3.0-or-later
// The .skeleton writer: Ogre's chunk layout and lengths (Appendix A), the file's own where kept.
#include "formats/ogre_skeleton/ogre_skeleton.h"

namespace meshpress::formats::ogre_skeleton {

Result<std::vector<std::uint8_t>> Write(const model::Skeleton&, const WriteOptions&, Diagnostics&) {
  return Status(ErrorCode::kUnsupported, "the .skeleton writer is not written yet");
}

const char* FindVersionByName(std::string_view) { return nullptr; }

}  // namespace meshpress::formats::ogre_skeleton
