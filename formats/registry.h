// SPDX-License-Identifier: GPL-3.0-or-later
// The one list of built-in format plug-ins, and choosing a format for a file.
#pragma once

#include <span>
#include <string>

#include "formats/format.h"

namespace meshpress::formats {

std::span<const Format> AllFormats();
const Format* FindFormatById(std::string_view id);
// The format whose extension ends `path` (case-insensitive, longest match), or nullptr.
const Format* FindFormatByPath(const std::string& path);

// Reads `bytes` of the file `path`: the format is chosen by extension and confirmed by its
// probe; a mismatch is an error (kInvalidInput) naming both, never a guess.
Result<model::Asset> ReadAsset(const std::string& path, std::span<const std::uint8_t> bytes,
                               Diagnostics& diag, const ReadOptions& options = {});

// The same for a skeleton file (.skeleton, .skeleton.xml).
Result<model::Skeleton> ReadSkeleton(const std::string& path, std::span<const std::uint8_t> bytes,
                                     Diagnostics& diag, const ReadOptions& options = {});

}  // namespace meshpress::formats
