// SPDX-License-Identifier: GPL-3.0-or-later
// The image plug-in's entry points: sniffing by content, Decode's dispatch, and ToWebImage.
#include "formats/image/image.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <utility>

#include "formats/image/internal.h"
#include "src/base/byte_io.h"

namespace meshpress::formats::image {
namespace internal {

Status Invalid(std::string message, std::size_t offset) {
  return InvalidInput(std::move(message), "offset " + HexOffset(offset));
}

Status Unsupported(std::string message, std::size_t offset) {
  return Status(ErrorCode::kUnsupported, std::move(message), "offset " + HexOffset(offset));
}

Status CheckDimensions(std::uint64_t width, std::uint64_t height, std::uint64_t max_pixels,
                       std::string_view what, std::size_t offset) {
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  if (width == 0 || height == 0)
    return Invalid(std::string(what) + " image of " + size + " pixels is empty", offset);
  if (width > kMaxDimension || height > kMaxDimension)
    return Invalid(std::string(what) + " image of " + size + " pixels: a side is longer than " +
                       std::to_string(kMaxDimension),
                   offset);
  // Both are at most 2^24, so the product cannot overflow.
  if (width * height > max_pixels)
    return Invalid(std::string(what) + " image of " + size +
                       " pixels is larger than the limit of " + std::to_string(max_pixels) +
                       " pixels",
                   offset);
  return Status::Ok();
}

namespace {

std::string Prefixed(std::string_view file_name, const std::string& message) {
  if (file_name.empty()) return message;
  return std::string(file_name) + ": " + message;
}

}  // namespace

void Note(Diagnostics& diag, std::string_view file_name, const std::string& message) {
  diag.Note("textures", Prefixed(file_name, message));
}

void Warn(Diagnostics& diag, std::string_view file_name, const std::string& message) {
  diag.Warn("textures", Prefixed(file_name, message));
}

}  // namespace internal

namespace {

bool StartsWith(std::span<const std::uint8_t> bytes, std::string_view magic) {
  return bytes.size() >= magic.size() && std::memcmp(bytes.data(), magic.data(), magic.size()) == 0;
}

bool EndsWithNoCase(std::string_view s, std::string_view suffix) {
  if (s.size() < suffix.size()) return false;
  return std::equal(suffix.begin(), suffix.end(),
                    s.end() - static_cast<std::ptrdiff_t>(suffix.size()), [](char a, char b) {
                      auto lower = [](char c) {
                        return c >= 'A' && c <= 'Z' ? char(c - 'A' + 'a') : c;
                      };
                      return lower(a) == lower(b);
                    });
}

constexpr std::string_view kPngMagic("\x89PNG\r\n\x1a\n", 8);

// Image formats we recognise but do not decode, so that the error names them.
struct OtherFormat {
  std::string_view magic;
  std::size_t at;
  const char* name;
};
constexpr std::array<OtherFormat, 9> kOtherFormats = {{
    {"GIF8", 0, "GIF"},
    {"WEBP", 8, "WebP"},
    {"8BPS", 0, "Photoshop (PSD)"},
    {std::string_view("\xabKTX 11\xbb", 8), 0, "KTX"},
    {std::string_view("\xabKTX 20\xbb", 8), 0, "KTX2"},
    {std::string_view("PVR\x03", 4), 0, "PowerVR (PVR)"},
    {std::string_view("\x13\xab\xa1\x5c", 4), 0, "ASTC"},
    {"#?RADIANCE", 0, "Radiance HDR"},
    {"#?RGBE", 0, "Radiance HDR"},
}};

Status UnknownType(std::span<const std::uint8_t> bytes) {
  if (bytes.empty()) return internal::Invalid("empty file: not an image", 0);
  for (const OtherFormat& f : kOtherFormats)
    if (bytes.size() >= f.at && StartsWith(bytes.subspan(f.at), f.magic))
      return internal::Unsupported(
          std::string("a ") + f.name + " image: only PNG, JPEG, TGA, BMP and DDS are read", 0);
  std::string head;
  for (std::size_t i = 0; i < std::min<std::size_t>(bytes.size(), 8); ++i) {
    char hex[4];
    std::snprintf(hex, sizeof hex, "%02x ", bytes[i]);
    head += hex;
  }
  head.pop_back();
  return internal::Invalid(
      "not a PNG, JPEG, BMP or DDS image (first bytes " + head + "), nor named .tga", 0);
}

}  // namespace

ImageType Sniff(std::span<const std::uint8_t> bytes, std::string_view file_name) {
  if (StartsWith(bytes, kPngMagic)) return ImageType::kPng;
  if (StartsWith(bytes, "\xff\xd8\xff")) return ImageType::kJpeg;
  if (StartsWith(bytes, "DDS ")) return ImageType::kDds;
  if (StartsWith(bytes, "BM")) return ImageType::kBmp;
  if (EndsWithNoCase(file_name, ".tga")) return ImageType::kTga;
  return ImageType::kUnknown;
}

const char* TypeName(ImageType type) {
  switch (type) {
    case ImageType::kPng:
      return "PNG";
    case ImageType::kJpeg:
      return "JPEG";
    case ImageType::kTga:
      return "TGA";
    case ImageType::kBmp:
      return "BMP";
    case ImageType::kDds:
      return "DDS";
    case ImageType::kUnknown:
      break;
  }
  return "unknown";
}

Result<Pixels> Decode(std::span<const std::uint8_t> bytes, std::string_view file_name,
                      Diagnostics& diag, std::uint64_t max_pixels) {
  const ImageType type = Sniff(bytes, file_name);
  switch (type) {
    case ImageType::kDds:
      return internal::DecodeDds(bytes, file_name, diag, max_pixels);
    case ImageType::kPng:
    case ImageType::kJpeg:
    case ImageType::kTga:
    case ImageType::kBmp:
      return internal::DecodeWithStb(type, bytes, file_name, diag, max_pixels);
    case ImageType::kUnknown:
      break;
  }
  return UnknownType(bytes);
}

Result<WebImage> ToWebImage(std::span<const std::uint8_t> bytes, std::string_view file_name,
                            Diagnostics& diag) {
  const ImageType type = Sniff(bytes, file_name);
  if (type == ImageType::kPng || type == ImageType::kJpeg) {
    Result<internal::WebHeader> header =
        type == ImageType::kPng ? internal::CheckPng(bytes) : internal::CheckJpeg(bytes);
    if (!header.ok()) return header.status();
    WebImage out;
    out.bytes.assign(bytes.begin(), bytes.end());
    out.mime_type = type == ImageType::kPng ? "image/png" : "image/jpeg";
    out.width = header->width;
    out.height = header->height;
    out.has_alpha = header->has_alpha;
    return out;
  }
  ASSIGN_OR_RETURN(Pixels pixels, Decode(bytes, file_name, diag));
  ASSIGN_OR_RETURN(std::vector<std::uint8_t> png, EncodePng(pixels));
  WebImage out;
  out.bytes = std::move(png);
  out.mime_type = "image/png";
  out.width = pixels.width;
  out.height = pixels.height;
  out.converted = true;
  for (std::size_t i = 3; i < pixels.rgba.size(); i += 4)
    if (pixels.rgba[i] != 255) {
      out.has_alpha = true;
      break;
    }
  return out;
}

}  // namespace meshpress::formats::image
