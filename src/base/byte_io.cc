// SPDX-License-Identifier: GPL-3.0-or-later
// Small helpers of byte_io.h.
#include "src/base/byte_io.h"

#include <cstdio>

namespace meshpress {

std::string HexOffset(std::size_t offset) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "0x%zx", offset);
  return buf;
}

}  // namespace meshpress
