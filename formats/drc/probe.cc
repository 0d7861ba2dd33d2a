// SPDX-License-Identifier: GPL-3.0-or-later
// The probe, without Draco: telling a file's format never loads the web plug-in module.
#include <cstring>

#include "formats/drc/drc.h"

namespace meshpress::formats::drc {

int Probe(std::span<const std::uint8_t> head) {
  return head.size() >= 5 && std::memcmp(head.data(), "DRACO", 5) == 0 ? 100 : 0;
}

}  // namespace meshpress::formats::drc
