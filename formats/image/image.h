// SPDX-License-Identifier: GPL-3.0-or-later
// The texture images of the glTF publisher: sniffing, decoding (PNG, JPEG, TGA, BMP, DDS) to
// 8-bit RGBA, PNG encoding, and what a glTF file may embed (spec 10.1-10.3).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "src/base/diagnostics.h"
#include "src/base/status.h"

namespace meshpress::formats::image {

enum class ImageType : std::uint8_t { kPng, kJpeg, kTga, kBmp, kDds, kUnknown };

// The type by content: PNG (its 8-byte signature), JPEG (FF D8 FF), DDS ("DDS "), BMP ("BM").
// TGA has no magic number, so bytes of no known magic whose `file_name` ends in ".tga" (any
// case) are kTga; the name decides nothing else (a JPEG called .png is kJpeg). Reads at most
// 8 bytes.
ImageType Sniff(std::span<const std::uint8_t> bytes, std::string_view file_name);

// "PNG", "JPEG", "TGA", "BMP", "DDS", "unknown".
const char* TypeName(ImageType type);

// An 8-bit RGBA image, top row first (glTF's and Ogre's texture origin, spec 9.6).
struct Pixels {
  std::uint32_t width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4 bytes, rows top to bottom
  bool operator==(const Pixels&) const = default;
};

// Decodes mip level 0 of the first image of `bytes` (sniffed as Sniff does) to RGBA, top row
// first whatever the file's row order: stb_image for PNG, JPEG, TGA and BMP, our own DDS
// parser with libsquish for BC1-BC5 (DXT1-DXT5, ATI1/ATI2) and uncompressed RGB, RGBA,
// luminance and alpha layouts, also behind a DX10 header. Grey and paletted images become
// RGBA, 16-bit channels 8-bit.
// Errors: kInvalidInput naming what is wrong, with a byte offset ("offset 0x1c") where there
// is one: truncated data, impossible header fields, an image of more than `max_pixels`
// pixels (checked from the header before anything is allocated; every size is checked
// against the bytes present); kUnsupported for valid files we cannot decode (BC6H/BC7, float
// DDS formats, RLE BMP, 12-bit or arithmetic-coded JPEG, unknown magic numbers of other image
// formats).
// `diag` (part "textures"; messages start with `file_name` when it is not empty) receives a
// note for what changes nothing that matters to glTF (further mip levels dropped: viewers
// make their own; a palette expanded; BC4 written as grey; BC5's blue reconstructed) and a
// warning for what is lost (cube map faces after the first, +X when present; volume slices
// and texture array elements after the first; 16-bit or 10-bit channels reduced to 8 bits;
// premultiplied alpha divided out; APNG frames after the default image).
// Cost: one pass over the data, memory for the RGBA result (stb also holds its own copy).
Result<Pixels> Decode(std::span<const std::uint8_t> bytes, std::string_view file_name,
                      Diagnostics& diag, std::uint64_t max_pixels = std::uint64_t{1} << 26);

// Encodes `p` as PNG with libpng (zlib level 6, adaptive filters, no colour-space chunk:
// glTF fixes the colour space by the texture's role): 8-bit RGB when every alpha is 255,
// RGBA otherwise. Errors: kInvalidInput when `p` is empty or rgba.size() != width * height
// * 4; kProcessing when libpng fails. Cost: one compression pass.
Result<std::vector<std::uint8_t>> EncodePng(const Pixels& p);

// An image as a glTF file embeds it.
struct WebImage {
  std::vector<std::uint8_t> bytes;  // PNG or JPEG
  std::string mime_type;            // "image/png" or "image/jpeg", matching the bytes
  std::uint32_t width = 0, height = 0;
  bool converted = false;  // decoded and re-encoded as PNG (false: the input's own bytes)
  // Alpha below 255 somewhere. For a PNG passed through: its colour type has alpha or it
  // has a tRNS chunk (whether some pixel uses it is not decoded); JPEG: never.
  bool has_alpha = false;
};

// What a glTF file may embed for `bytes` (spec 10.2): PNG and JPEG byte for byte (never
// re-encoded: JPEG would lose a generation), after a structural check (PNG: the chunks are
// complete with their CRCs, IHDR first, IEND present; JPEG: the segments are complete up to
// EOI, the frame is baseline or progressive 8-bit), width and height from their headers;
// every other type decoded (Decode with its default limit; its notes and warnings go to
// `diag`) and encoded as PNG (EncodePng). Errors: those of Decode, and for PNG/JPEG what the
// structural check finds (kUnsupported: Apple's CgBI PNG, JPEG processes browsers do not
// decode).
Result<WebImage> ToWebImage(std::span<const std::uint8_t> bytes, std::string_view file_name,
                            Diagnostics& diag);

}  // namespace meshpress::formats::image
