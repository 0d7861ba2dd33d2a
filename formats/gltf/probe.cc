// SPDX-License-Identifier: GPL-3.0-or-later
// The probe, without Draco: telling a file's format never loads the web plug-in module.
#include <cstring>

#include "formats/gltf/gltf.h"

namespace meshpress::formats::gltf {

int Probe(std::span<const std::uint8_t> head) {
  if (head.size() < 8 || std::memcmp(head.data(), "glTF", 4) != 0) return 0;
  return head[4] == 2 && head[5] == 0 && head[6] == 0 && head[7] == 0 ? 100 : 0;
}

}  // namespace meshpress::formats::gltf
