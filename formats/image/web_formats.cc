// SPDX-License-Identifier: GPL-3.0-or-later
// Structural checks of PNG and JPEG files, which the glTF publisher embeds byte for byte: a
// file that passes is complete, so a browser gets no truncated texture from us.
#include <zlib.h>

#include <cstring>
#include <string>

#include "formats/image/internal.h"

namespace meshpress::formats::image::internal {
namespace {

std::uint32_t Be32(const std::uint8_t* p) {
  return std::uint32_t{p[0]} << 24 | std::uint32_t{p[1]} << 16 | std::uint32_t{p[2]} << 8 | p[3];
}

std::uint32_t Be16(const std::uint8_t* p) { return std::uint32_t{p[0]} << 8 | p[1]; }

std::string Hex2(unsigned v) {
  const char* digits = "0123456789abcdef";
  return {digits[(v >> 4) & 15], digits[v & 15]};
}

bool IsLetter(std::uint8_t c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'); }

// PNG 1.2, table 11.1: the bit depths each colour type allows.
bool ValidPngDepth(std::uint8_t colour_type, std::uint8_t depth) {
  switch (colour_type) {
    case 0:
      return depth == 1 || depth == 2 || depth == 4 || depth == 8 || depth == 16;
    case 3:
      return depth == 1 || depth == 2 || depth == 4 || depth == 8;
    case 2:
    case 4:
    case 6:
      return depth == 8 || depth == 16;
    default:
      return false;
  }
}

}  // namespace

Result<WebHeader> CheckPng(std::span<const std::uint8_t> bytes) {
  const std::uint8_t* d = bytes.data();
  const std::size_t size = bytes.size();
  if (size < 8 || std::memcmp(d, "\x89PNG\r\n\x1a\n", 8) != 0)
    return Invalid("not a PNG file (no PNG signature)", 0);
  WebHeader h;
  std::uint8_t colour_type = 0;
  bool have_ihdr = false, have_plte = false, have_idat = false;
  std::size_t pos = 8;
  for (;;) {
    if (size - pos < 12)
      return Invalid(
          "PNG ends after " + std::to_string(size) + " bytes without its IEND chunk (truncated)",
          pos);
    const std::uint32_t length = Be32(d + pos);
    const std::uint8_t* type = d + pos + 4;
    const std::string name(reinterpret_cast<const char*>(type), 4);
    if (!IsLetter(type[0]) || !IsLetter(type[1]) || !IsLetter(type[2]) || !IsLetter(type[3]))
      return Invalid("PNG chunk type is not four letters", pos + 4);
    if (length > 0x7fffffffu)
      return Invalid("PNG chunk '" + name + "' has a length of " + std::to_string(length) +
                         " (at most 2^31 - 1)",
                     pos);
    if (size - pos - 12 < length)
      return Invalid("PNG chunk '" + name + "' of " + std::to_string(length) + " bytes runs past " +
                         "the end of the file (" + std::to_string(size - pos - 12) +
                         " bytes left; truncated)",
                     pos);
    const std::uint8_t* data = type + 4;
    const std::uint32_t crc = Be32(data + length);
    if (crc32(crc32(0, type, 4), data, length) != crc)
      return Invalid("PNG chunk '" + name + "' has a wrong CRC", pos + 8 + length);
    if (!have_ihdr) {
      if (name == "CgBI")
        return Unsupported(
            "Apple's CgBI PNG variant (an optimised iOS resource): browsers cannot decode it", pos);
      if (name != "IHDR") return Invalid("PNG's first chunk is '" + name + "', not IHDR", pos);
      if (length != 13)
        return Invalid("PNG IHDR chunk has " + std::to_string(length) + " bytes, not 13", pos);
      h.width = Be32(data);
      h.height = Be32(data + 4);
      const std::uint8_t depth = data[8];
      colour_type = data[9];
      if (h.width == 0 || h.height == 0 || h.width > 0x7fffffffu || h.height > 0x7fffffffu)
        return Invalid("PNG size " + std::to_string(h.width) + "x" + std::to_string(h.height) +
                           " is not valid",
                       pos + 8);
      if (!ValidPngDepth(colour_type, depth))
        return Invalid("PNG colour type " + std::to_string(colour_type) + " with bit depth " +
                           std::to_string(depth) + " is not valid",
                       pos + 16);
      if (data[10] != 0 || data[11] != 0 || data[12] > 1)
        return Invalid("PNG compression, filter or interlace method is not valid", pos + 18);
      h.has_alpha = colour_type == 4 || colour_type == 6;
      h.paletted = colour_type == 3;
      h.sixteen_bit = depth == 16;
      have_ihdr = true;
    } else if (name == "IHDR") {
      return Invalid("PNG has a second IHDR chunk", pos);
    } else if (name == "PLTE") {
      have_plte = true;
    } else if (name == "tRNS") {
      h.has_alpha = true;
    } else if (name == "acTL") {
      h.animated = true;
    } else if (name == "IDAT") {
      if (colour_type == 3 && !have_plte)
        return Invalid("paletted PNG has no PLTE chunk before its image data", pos);
      have_idat = true;
    } else if (name == "IEND") {
      if (!have_idat) return Invalid("PNG has no IDAT chunk (no image data)", pos);
      return h;
    } else if ((type[0] & 0x20) == 0) {
      // An upper-case first letter: a decoder must refuse a critical chunk it does not know.
      return Unsupported("PNG has the unknown critical chunk '" + name + "'", pos);
    }
    pos += 12 + std::size_t{length};
  }
}

Result<WebHeader> CheckJpeg(std::span<const std::uint8_t> bytes) {
  const std::uint8_t* d = bytes.data();
  const std::size_t size = bytes.size();
  if (size < 2 || d[0] != 0xff || d[1] != 0xd8) return Invalid("not a JPEG file (no SOI)", 0);
  WebHeader h;
  bool have_frame = false, have_scan = false;
  std::size_t pos = 2;
  for (;;) {
    if (pos >= size) return Invalid("JPEG ends before its EOI marker (truncated)", pos);
    if (d[pos] != 0xff) return Invalid("expected a JPEG marker, found byte 0x" + Hex2(d[pos]), pos);
    const std::size_t at = pos;
    while (pos < size && d[pos] == 0xff) ++pos;  // fill bytes
    if (pos >= size) return Invalid("JPEG ends before its EOI marker (truncated)", pos);
    const std::uint8_t marker = d[pos++];
    const std::string name = "0xff" + Hex2(marker);
    if (marker == 0xd9) {
      if (!have_frame || !have_scan)
        return Invalid("JPEG reaches EOI without a frame and a scan", at);
      return h;
    }
    if (marker == 0xd8) return Invalid("JPEG has a second SOI marker", at);
    if (marker == 0x00) return Invalid("JPEG has a stuffed 0xff00 outside a scan", at);
    if (marker == 0x01 || (marker >= 0xd0 && marker <= 0xd7)) continue;  // no length
    if (size - pos < 2)
      return Invalid("JPEG segment " + name + " ends before its length (truncated)", at);
    const std::size_t length = Be16(d + pos);
    if (length < 2) return Invalid("JPEG segment " + name + " has a length below 2", pos);
    if (size - pos < length)
      return Invalid("JPEG segment " + name + " of " + std::to_string(length) +
                         " bytes runs past the end of the file (truncated)",
                     at);
    const std::uint8_t* seg = d + pos + 2;
    const bool frame =
        marker >= 0xc0 && marker <= 0xcf && marker != 0xc4 && marker != 0xc8 && marker != 0xcc;
    if (frame) {
      if (have_frame) return Invalid("JPEG has a second frame header", at);
      if (marker > 0xc2)
        return Unsupported("JPEG frame " + name +
                               " (lossless, hierarchical or arithmetic-coded): web browsers "
                               "decode only baseline and progressive JPEG",
                           at);
      if (length < 8) return Invalid("JPEG frame header is shorter than 8 bytes", at);
      const unsigned precision = seg[0];
      h.height = Be16(seg + 1);
      h.width = Be16(seg + 3);
      const unsigned components = seg[5];
      if (precision != 8)
        return Unsupported(std::to_string(precision) + "-bit JPEG: web browsers decode 8-bit only",
                           pos + 2);
      if (h.height == 0)
        return Unsupported("JPEG whose height is given by a later DNL marker", pos + 3);
      if (h.width == 0) return Invalid("JPEG width is 0", pos + 5);
      if (components != 1 && components != 3 && components != 4)
        return Invalid("JPEG frame has " + std::to_string(components) + " components (1, 3 or 4)",
                       pos + 7);
      if (length < 8 + 3 * components)
        return Invalid("JPEG frame header is too short for its components", at);
      have_frame = true;
    }
    if (marker == 0xc4) {
      // Huffman tables: Debian's stb_image 2.27 writes past its tables when the 16 code
      // counts of one add up to more than 256 (fixed upstream in 2.28).
      for (std::size_t t = 2; t < length;) {
        if (length - t < 17)
          return Invalid("JPEG Huffman table header runs past its DHT segment", pos + t);
        if ((d[pos + t] >> 4) > 1 || (d[pos + t] & 15) > 3)
          return Invalid(
              "JPEG Huffman table class or number 0x" + Hex2(d[pos + t]) + " is not valid",
              pos + t);
        std::size_t codes = 0;
        for (std::size_t i = 1; i <= 16; ++i) codes += d[pos + t + i];
        if (codes > 256)
          return Invalid("JPEG Huffman table has " + std::to_string(codes) + " codes (at most 256)",
                         pos + t);
        if (length - t - 17 < codes)
          return Invalid("JPEG Huffman table values run past their DHT segment", pos + t);
        t += 17 + codes;
      }
    }
    pos += length;
    if (marker != 0xda) continue;
    if (!have_frame) return Invalid("JPEG scan before its frame header", at);
    have_scan = true;
    // The entropy-coded data runs to the next marker that is neither a stuffed 0xff00 nor a
    // restart marker.
    for (;;) {
      const void* ff = std::memchr(d + pos, 0xff, size - pos);
      if (ff == nullptr) return Invalid("JPEG scan data ends before EOI (truncated)", size);
      pos = static_cast<std::size_t>(static_cast<const std::uint8_t*>(ff) - d);
      if (pos + 1 >= size) return Invalid("JPEG scan data ends before EOI (truncated)", size);
      const std::uint8_t next = d[pos + 1];
      if (next == 0x00 || (next >= 0xd0 && next <= 0xd7)) {
        pos += 2;
        continue;
      }
      break;  // a marker (0xff fill bytes included): the outer loop reads it
    }
  }
}

}  // namespace meshpress::formats::image::internal
