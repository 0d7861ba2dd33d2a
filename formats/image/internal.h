// SPDX-License-Identifier: GPL-3.0-or-later
// What the files of formats/image share: the per-type decoders, the structural checks of the
// web formats, and the error and size helpers (no third-party header: this is installed).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "formats/image/image.h"
#include "src/base/diagnostics.h"
#include "src/base/status.h"

namespace meshpress::formats::image::internal {

// Each image dimension is at most this, whatever `max_pixels` allows, so that every row
// length in bytes fits the int arguments of stb_image, libsquish and libpng.
inline constexpr std::uint32_t kMaxDimension = 1u << 24;

// kInvalidInput at "offset 0x..".
Status Invalid(std::string message, std::size_t offset);
// kUnsupported at "offset 0x..".
Status Unsupported(std::string message, std::size_t offset);
// Ok when a width x height image (of `what`: "TGA", "DDS"...) is not empty and within
// kMaxDimension and `max_pixels`; otherwise an error at `offset`, where the header holds the
// dimensions. Called before anything of that size is allocated.
Status CheckDimensions(std::uint64_t width, std::uint64_t height, std::uint64_t max_pixels,
                       std::string_view what, std::size_t offset);
// Reports `message` to `diag` (part "textures") as a note or a warning, prefixed with the file
// name when there is one.
void Note(Diagnostics& diag, std::string_view file_name, const std::string& message);
void Warn(Diagnostics& diag, std::string_view file_name, const std::string& message);

// What the header of a PNG or JPEG file says.
struct WebHeader {
  std::uint32_t width = 0, height = 0;
  bool has_alpha = false;  // PNG: colour type with alpha, or a tRNS chunk
  bool paletted = false;   // PNG colour type 3
  bool sixteen_bit = false;
  bool animated = false;  // PNG: an acTL chunk (APNG), whose default image is the first frame
};
// The PNG structure: signature, every chunk complete with a correct CRC, IHDR first and valid,
// PLTE where colour type 3 needs it, IDAT, IEND; no unknown critical chunk. Bytes after IEND
// are ignored. Cost: one CRC pass over the file.
Result<WebHeader> CheckPng(std::span<const std::uint8_t> bytes);
// The JPEG structure: SOI, complete marker segments, one frame header (SOF0/1/2, 8-bit, 1, 3
// or 4 components, a height given there), the entropy-coded data of every scan, EOI. Bytes
// after EOI are ignored. Cost: one pass over the file (memchr for the scans' markers).
Result<WebHeader> CheckJpeg(std::span<const std::uint8_t> bytes);

// Decode() for PNG, JPEG, TGA and BMP (stb_image, after our own header and size checks).
Result<Pixels> DecodeWithStb(ImageType type, std::span<const std::uint8_t> bytes,
                             std::string_view file_name, Diagnostics& diag,
                             std::uint64_t max_pixels);
// Decode() for DDS (our container parser, libsquish for the blocks).
Result<Pixels> DecodeDds(std::span<const std::uint8_t> bytes, std::string_view file_name,
                         Diagnostics& diag, std::uint64_t max_pixels);

}  // namespace meshpress::formats::image::internal
