// SPDX-License-Identifier: GPL-3.0-or-later
// Formatting of Status for people.
#include "src/base/status.h"

namespace meshpress {

std::string Status::ToString() const {
  if (ok()) return "ok";
  if (location_.empty()) return message_;
  return location_ + ": " + message_;
}

}  // namespace meshpress
