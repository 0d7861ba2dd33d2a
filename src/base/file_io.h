// SPDX-License-Identifier: GPL-3.0-or-later
// Whole-file reading and atomic writing (temporary file in the same folder, then rename).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "base/status.h"

namespace meshpress {

// Reads a whole file. Errors have code kIoError.
Result<std::vector<std::uint8_t>> ReadFile(const std::string& path);

// Writes `bytes` to `path` so that `path` either keeps its old content or gets all the new
// bytes: the data go to a temporary file beside it, which is then renamed over `path`
// (no fsync: this protects against our own failures, not against a power cut).
// On failure no temporary file is left. Errors have code kIoError.
Status WriteFileAtomic(const std::string& path, std::span<const std::uint8_t> bytes);

}  // namespace meshpress
