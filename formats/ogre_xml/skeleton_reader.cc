// SPDX-License-Identifier: GPL-3.0-or-later
// The .skeleton.xml reader on tinyxml2.
#include "formats/ogre_xml/ogre_xml.h"

namespace meshpress::formats::ogre_xml {

Result<model::Skeleton> ReadSkeleton(std::span<const std::uint8_t>, Diagnostics&) {
  return Status(ErrorCode::kUnsupported, "the .skeleton.xml reader is not written yet");
}

int ProbeSkeleton(std::span<const std::uint8_t>) { return 0; }

}  // namespace meshpress::formats::ogre_xml
