// SPDX-License-Identifier: GPL-3.0-or-later
// The .skeleton.xml writer: streams text, Ogre's dialect plus the extension attributes.
#include "formats/ogre_xml/ogre_xml.h"

namespace meshpress::formats::ogre_xml {

Result<std::vector<std::uint8_t>> WriteSkeleton(const model::Skeleton&, Diagnostics&) {
  return Status(ErrorCode::kUnsupported, "the .skeleton.xml writer is not written yet");
}

}  // namespace meshpress::formats::ogre_xml
