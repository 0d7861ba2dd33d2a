// SPDX-License-Identifier: GPL-3.0-or-later
// The DirectDraw Surface container (spec 10.3) parsed by us, its BC1-BC5 blocks decoded by
// libsquish: mip level 0 of the first face, slice and array element, top row first.
#include <squish.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <utility>

#include "formats/image/internal.h"

namespace meshpress::formats::image::internal {
namespace {

constexpr std::size_t kHeaderEnd = 128, kDx10HeaderEnd = 148;

// Pixel format flags (offset 80), caps2 bits (offset 112), DX10 misc flag.
constexpr std::uint32_t kAlphaPixels = 0x1, kAlphaOnly = 0x2, kFourCc = 0x4, kRgb = 0x40,
                        kYuv = 0x200, kLuminance = 0x20000, kBumpDuDv = 0x80000;
constexpr std::uint32_t kCaps2Cube = 0x200, kCaps2Faces = 0xfc00, kCaps2Volume = 0x200000;
constexpr std::uint32_t kDx10MiscCube = 0x4;
constexpr std::array<const char*, 6> kFaceNames = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};

std::uint32_t Le32(const std::uint8_t* p) {
  return std::uint32_t{p[0]} | std::uint32_t{p[1]} << 8 | std::uint32_t{p[2]} << 16 |
         std::uint32_t{p[3]} << 24;
}

constexpr std::uint32_t FourCc(const char (&s)[5]) {
  return std::uint32_t(std::uint8_t(s[0])) | std::uint32_t(std::uint8_t(s[1])) << 8 |
         std::uint32_t(std::uint8_t(s[2])) << 16 | std::uint32_t(std::uint8_t(s[3])) << 24;
}

enum class Codec : std::uint8_t { kBc1, kBc2, kBc3, kBc4, kBc5, kMasks };

struct Format {
  Codec codec = Codec::kMasks;
  std::string name;
  bool premultiplied = false;
  // Codec::kMasks: bits per pixel (8, 16, 24, 32), the R, G, B, A masks (0: absent; alpha
  // absent means 255), and whether R is a luminance to copy into G and B.
  std::uint32_t bits = 0;
  std::array<std::uint32_t, 4> masks{};
  bool luminance = false;
};

Format Block(Codec codec, std::string name, bool premultiplied = false) {
  Format f;
  f.codec = codec;
  f.name = std::move(name);
  f.premultiplied = premultiplied;
  return f;
}

Format Masks(std::string name, std::uint32_t bits, std::uint32_t r, std::uint32_t g,
             std::uint32_t b, std::uint32_t a, bool luminance = false) {
  Format f;
  f.name = std::move(name);
  f.bits = bits;
  f.masks = {r, g, b, a};
  f.luminance = luminance;
  return f;
}

std::string FourCcText(std::uint32_t code) {
  std::string s;
  for (int i = 0; i < 4; ++i) {
    const char c = static_cast<char>((code >> (8 * i)) & 0xff);
    if (c < 0x20 || c > 0x7e) return "";
    s += c;
  }
  return s;
}

// The DXGI formats of a DX10 header (dxgiformat.h) that we decode, and the names of a few we
// refuse, so that the message says what the file holds.
Result<Format> Dx10Format(std::uint32_t dxgi) {
  const std::string n = "DXGI " + std::to_string(dxgi);
  switch (dxgi) {
    case 70:
    case 71:
    case 72:
      return Block(Codec::kBc1, n + " (BC1)");
    case 73:
    case 74:
    case 75:
      return Block(Codec::kBc2, n + " (BC2)");
    case 76:
    case 77:
    case 78:
      return Block(Codec::kBc3, n + " (BC3)");
    case 79:
    case 80:
      return Block(Codec::kBc4, n + " (BC4)");
    case 82:
    case 83:
      return Block(Codec::kBc5, n + " (BC5)");
    case 27:
    case 28:
    case 29:
      return Masks(n + " (R8G8B8A8)", 32, 0xff, 0xff00, 0xff0000, 0xff000000);
    case 87:
    case 90:
    case 91:
      return Masks(n + " (B8G8R8A8)", 32, 0xff0000, 0xff00, 0xff, 0xff000000);
    case 88:
    case 92:
    case 93:
      return Masks(n + " (B8G8R8X8)", 32, 0xff0000, 0xff00, 0xff, 0);
    case 24:
      return Masks(n + " (R10G10B10A2)", 32, 0x3ff, 0xffc00, 0x3ff00000, 0xc0000000);
    case 49:
      return Masks(n + " (R8G8)", 16, 0xff, 0xff00, 0, 0);
    case 61:
      return Masks(n + " (R8)", 8, 0xff, 0, 0, 0);
    case 65:
      return Masks(n + " (A8)", 8, 0, 0, 0, 0xff);
    case 85:
      return Masks(n + " (B5G6R5)", 16, 0xf800, 0x7e0, 0x1f, 0);
    case 86:
      return Masks(n + " (B5G5R5A1)", 16, 0x7c00, 0x3e0, 0x1f, 0x8000);
    case 115:
      return Masks(n + " (B4G4R4A4)", 16, 0xf00, 0xf0, 0xf, 0xf000);
    default:
      break;
  }
  const char* name = nullptr;
  switch (dxgi) {
    case 2:
      name = "R32G32B32A32_FLOAT";
      break;
    case 10:
      name = "R16G16B16A16_FLOAT";
      break;
    case 11:
      name = "R16G16B16A16_UNORM";
      break;
    case 26:
      name = "R11G11B10_FLOAT";
      break;
    case 41:
      name = "R32_FLOAT";
      break;
    case 54:
      name = "R16_FLOAT";
      break;
    case 81:
      name = "BC4_SNORM";
      break;
    case 84:
      name = "BC5_SNORM";
      break;
    case 94:
    case 95:
    case 96:
      name = "BC6H";
      break;
    case 97:
    case 98:
    case 99:
      name = "BC7";
      break;
    default:
      break;
  }
  return Unsupported("unsupported DDS format " + n + (name ? std::string(" (") + name + ")" : "") +
                         ": no decoder (BC1-BC5 and 8-bit RGBA layouts are read)",
                     128);
}

// The legacy pixel format (offsets 76-107): a FourCC, or masks.
Result<Format> LegacyFormat(const std::uint8_t* d) {
  const std::uint32_t flags = Le32(d + 80), code = Le32(d + 84), bits = Le32(d + 88);
  const std::uint32_t r = Le32(d + 92), g = Le32(d + 96), b = Le32(d + 100), a = Le32(d + 104);
  if (flags & kFourCc) {
    switch (code) {
      case FourCc("DXT1"):
        return Block(Codec::kBc1, "DXT1");
      case FourCc("DXT2"):
        return Block(Codec::kBc2, "DXT2", true);
      case FourCc("DXT3"):
        return Block(Codec::kBc2, "DXT3");
      case FourCc("DXT4"):
        return Block(Codec::kBc3, "DXT4", true);
      case FourCc("DXT5"):
        return Block(Codec::kBc3, "DXT5");
      case FourCc("ATI1"):
      case FourCc("BC4U"):
        return Block(Codec::kBc4, FourCcText(code));
      case FourCc("ATI2"):
      case FourCc("BC5U"):
        return Block(Codec::kBc5, FourCcText(code));
      // Direct3D 9 format codes that some writers put in the FourCC field.
      case 20:
        return Masks("D3DFMT_R8G8B8", 24, 0xff0000, 0xff00, 0xff, 0);
      case 21:
        return Masks("D3DFMT_A8R8G8B8", 32, 0xff0000, 0xff00, 0xff, 0xff000000);
      case 22:
        return Masks("D3DFMT_X8R8G8B8", 32, 0xff0000, 0xff00, 0xff, 0);
      case 23:
        return Masks("D3DFMT_R5G6B5", 16, 0xf800, 0x7e0, 0x1f, 0);
      case 25:
        return Masks("D3DFMT_A1R5G5B5", 16, 0x7c00, 0x3e0, 0x1f, 0x8000);
      case 26:
        return Masks("D3DFMT_A4R4G4B4", 16, 0xf00, 0xf0, 0xf, 0xf000);
      case 28:
        return Masks("D3DFMT_A8", 8, 0, 0, 0, 0xff);
      case 32:
        return Masks("D3DFMT_A8B8G8R8", 32, 0xff, 0xff00, 0xff0000, 0xff000000);
      case 33:
        return Masks("D3DFMT_X8B8G8R8", 32, 0xff, 0xff00, 0xff0000, 0);
      case 50:
        return Masks("D3DFMT_L8", 8, 0xff, 0, 0, 0, true);
      case 51:
        return Masks("D3DFMT_A8L8", 16, 0xff, 0, 0, 0xff00, true);
      default:
        break;
    }
    const std::string text = FourCcText(code);
    if (text == "BC4S" || text == "BC5S")
      return Unsupported("unsupported DDS format " + text + " (signed): no decoder", 84);
    if (!text.empty())
      return Unsupported("unsupported DDS FourCC '" + text + "' (BC1-BC5 are read)", 84);
    return Unsupported("unsupported DDS format: Direct3D format code " + std::to_string(code) +
                           " (a float or 16-bit-per-channel format)",
                       84);
  }
  if (flags & (kYuv | kBumpDuDv)) return Unsupported("DDS YUV or bump (du/dv) pixel format", 80);
  if ((flags & (kRgb | kLuminance | kAlphaOnly)) == 0)
    return Invalid("DDS pixel format has neither a FourCC nor RGB, luminance or alpha masks", 80);
  if (bits != 8 && bits != 16 && bits != 24 && bits != 32)
    return Invalid("DDS uncompressed pixels of " + std::to_string(bits) + " bits (8-32)", 88);
  const std::uint32_t alpha = (flags & (kAlphaPixels | kAlphaOnly)) ? a : 0;
  Format f;
  if (flags & kRgb) {
    f = Masks("uncompressed RGB", bits, r, g, b, alpha);
  } else if (flags & kLuminance) {
    f = Masks("uncompressed luminance", bits, r, 0, 0, alpha, true);
  } else {
    f = Masks("uncompressed alpha", bits, 0, 0, 0, a);
  }
  if (alpha != 0) f.name += " with alpha";
  f.name += " (" + std::to_string(bits) + "-bit)";
  return f;
}

// Ok when every mask is one run of bits inside the pixel and at least one is set.
Status CheckMasks(const Format& f) {
  bool any = false;
  for (std::size_t i = 0; i < 4; ++i) {
    const std::uint32_t m = f.masks[i];
    if (m == 0) continue;
    any = true;
    const std::uint32_t run = m >> std::countr_zero(m);
    const bool contiguous = (run & (run + 1)) == 0;
    const bool inside = f.bits == 32 || (m >> f.bits) == 0;
    if (!contiguous || !inside)
      return Invalid(
          "DDS " + std::string("RGBA").substr(i, 1) + " mask 0x" +
              [&] {
                char hex[9];
                std::snprintf(hex, sizeof hex, "%08x", m);
                return std::string(hex);
              }() +
              " is not one run of bits within " + std::to_string(f.bits) + " bits",
          92 + 4 * i);
  }
  if (!any) return Invalid("DDS pixel format has no channel mask", 92);
  return Status::Ok();
}

// a * b and a + b, saturating: the sizes are compared with the bytes present, so a saturated
// size is simply too large.
std::uint64_t Mul(std::uint64_t a, std::uint64_t b) {
  std::uint64_t r;
  return __builtin_mul_overflow(a, b, &r) ? UINT64_MAX : r;
}
std::uint64_t Add(std::uint64_t a, std::uint64_t b) {
  std::uint64_t r;
  return __builtin_add_overflow(a, b, &r) ? UINT64_MAX : r;
}

std::uint64_t SliceBytes(const Format& f, std::uint64_t w, std::uint64_t h) {
  if (f.codec == Codec::kMasks) return Mul((Mul(w, f.bits) + 7) / 8, h);
  const std::uint64_t block = f.codec == Codec::kBc1 || f.codec == Codec::kBc4 ? 8 : 16;
  return Mul(Mul((w + 3) / 4, (h + 3) / 4), block);
}

// One channel value of `bits` bits scaled to 8 bits, rounded.
std::uint8_t To8(std::uint32_t v, int bits) {
  if (bits == 8) return static_cast<std::uint8_t>(v);
  const std::uint64_t max = (std::uint64_t{1} << bits) - 1;
  return static_cast<std::uint8_t>((std::uint64_t{v} * 255 + max / 2) / max);
}

void DecodeMasks(const Format& f, const std::uint8_t* src, std::uint32_t w, std::uint32_t h,
                 std::uint8_t* out) {
  const std::size_t bytes = f.bits / 8, n = std::size_t{w} * h;
  std::array<int, 4> shift{}, width{};
  for (std::size_t c = 0; c < 4; ++c) {
    if (f.masks[c] == 0) continue;
    shift[c] = std::countr_zero(f.masks[c]);
    width[c] = std::popcount(f.masks[c]);
  }
  for (std::size_t i = 0; i < n; ++i, src += bytes, out += 4) {
    std::uint32_t px = 0;
    for (std::size_t k = 0; k < bytes; ++k) px |= std::uint32_t{src[k]} << (8 * k);
    for (std::size_t c = 0; c < 4; ++c) {
      if (f.masks[c] != 0) {
        out[c] = To8((px & f.masks[c]) >> shift[c], width[c]);
      } else {
        out[c] = c == 3 ? std::uint8_t{255} : std::uint8_t{0};  // no alpha: opaque
      }
    }
    if (f.luminance) out[1] = out[2] = out[0];
  }
}

// BC4 and BC5 channels are BC3's alpha block: libsquish decodes each as the alpha half of a
// BC3 block (its own BC4/BC5 paths, in 1.15, do not decode them).
void DecodeBc45(bool bc5, const std::uint8_t* src, std::uint32_t w, std::uint32_t h,
                std::uint8_t* out) {
  const std::size_t stride = bc5 ? 16 : 8;
  for (std::uint32_t by = 0; by < h; by += 4) {
    for (std::uint32_t bx = 0; bx < w; bx += 4, src += stride) {
      std::array<std::array<std::uint8_t, 64>, 2> texels{};
      for (std::size_t c = 0; c < (bc5 ? 2u : 1u); ++c) {
        std::array<std::uint8_t, 16> block{};
        std::memcpy(block.data(), src + 8 * c, 8);
        squish::Decompress(texels[c].data(), block.data(), squish::kDxt5);
      }
      for (std::uint32_t y = 0; y < 4 && by + y < h; ++y) {
        for (std::uint32_t x = 0; x < 4 && bx + x < w; ++x) {
          const std::size_t t = (y * 4 + x) * 4 + 3;
          std::uint8_t* p = out + ((std::size_t{by} + y) * w + bx + x) * 4;
          if (!bc5) {
            p[0] = p[1] = p[2] = texels[0][t];
          } else {
            // A two-channel normal map: z from x and y, in [0, 1] as the unit vector allows.
            p[0] = texels[0][t];
            p[1] = texels[1][t];
            const double nx = p[0] / 127.5 - 1, ny = p[1] / 127.5 - 1;
            const double nz = std::sqrt(std::max(0.0, 1 - nx * nx - ny * ny));
            p[2] = static_cast<std::uint8_t>(std::lround((nz + 1) * 127.5));
          }
          p[3] = 255;
        }
      }
    }
  }
}

}  // namespace

Result<Pixels> DecodeDds(std::span<const std::uint8_t> bytes, std::string_view file_name,
                         Diagnostics& diag, std::uint64_t max_pixels) {
  const std::uint8_t* d = bytes.data();
  const std::size_t size = bytes.size();
  if (size < 4 || std::memcmp(d, "DDS ", 4) != 0) return Invalid("not a DDS file", 0);
  if (size < kHeaderEnd)
    return Invalid("DDS header needs 128 bytes, the file has " + std::to_string(size), size);
  if (const std::uint32_t n = Le32(d + 4); n != 124)
    return Invalid("DDS header size is " + std::to_string(n) + ", not 124", 4);
  if (const std::uint32_t n = Le32(d + 76); n != 32)
    return Invalid("DDS pixel format size is " + std::to_string(n) + ", not 32", 76);
  // The flags at offset 8 are unreliable (spec 10.3): the fields are read whatever they say.
  const std::uint32_t height = Le32(d + 12), width = Le32(d + 16), header_depth = Le32(d + 24);
  const std::uint32_t mip_field = Le32(d + 28), caps2 = Le32(d + 112);
  RETURN_IF_ERROR(CheckDimensions(width, height, max_pixels, "DDS", 12));

  Format format;
  std::size_t data_start = kHeaderEnd;
  std::uint32_t faces = 1, depth = 1, elements = 1;
  std::string first_face = kFaceNames[0];
  bool cube = false;
  const bool dx10 = (Le32(d + 80) & kFourCc) != 0 && Le32(d + 84) == FourCc("DX10");
  if (dx10) {
    if (size < kDx10HeaderEnd)
      return Invalid("DDS DX10 header needs 148 bytes, the file has " + std::to_string(size), size);
    ASSIGN_OR_RETURN(format, Dx10Format(Le32(d + 128)));
    const std::uint32_t dimension = Le32(d + 132), misc = Le32(d + 136);
    elements = Le32(d + 140);
    if (dimension < 2 || dimension > 4)
      return Invalid(
          "DDS DX10 resource dimension " + std::to_string(dimension) + " (2: 1D, 3: 2D, 4: 3D)",
          132);
    if (elements == 0) return Invalid("DDS DX10 array size is 0", 140);
    if (dimension == 4) {
      if (elements != 1)
        return Invalid("DDS 3D texture with an array size of " + std::to_string(elements), 140);
      depth = std::max<std::uint32_t>(header_depth, 1);
    }
    if ((misc & kDx10MiscCube) && dimension == 3) {
      cube = true;
      faces = 6;
    }
    if ((Le32(d + 144) & 7) == 2) format.premultiplied = true;  // DDS_ALPHA_MODE_PREMULTIPLIED
    data_start = kDx10HeaderEnd;
  } else {
    ASSIGN_OR_RETURN(format, LegacyFormat(d));
    if ((caps2 & kCaps2Cube) && (caps2 & kCaps2Volume))
      return Invalid("DDS caps2 says both cube map and volume", 112);
    if (caps2 & kCaps2Cube) {
      cube = true;
      faces = static_cast<std::uint32_t>(std::popcount(caps2 & kCaps2Faces));
      if (faces == 0)
        return Invalid("DDS cube map without any face (caps2 bits 0x400-0x8000)", 112);
      first_face = kFaceNames[std::countr_zero(caps2 & kCaps2Faces) - 10];
    }
    if (caps2 & kCaps2Volume) depth = std::max<std::uint32_t>(header_depth, 1);
  }
  if (format.codec == Codec::kMasks) RETURN_IF_ERROR(CheckMasks(format));
  if (depth > kMaxDimension)
    return Invalid("DDS volume depth " + std::to_string(depth) + " is too large", 24);

  const std::uint32_t longest = std::max({width, height, depth});
  const std::uint32_t max_levels = static_cast<std::uint32_t>(std::bit_width(longest));
  const std::uint32_t levels = std::max<std::uint32_t>(mip_field, 1);
  if (levels > max_levels)
    return Invalid("DDS mip count " + std::to_string(mip_field) + " exceeds the " +
                       std::to_string(max_levels) + " levels of a " + std::to_string(width) + "x" +
                       std::to_string(height) +
                       (depth > 1 ? "x" + std::to_string(depth) : std::string()) + " image",
                   28);
  // The data: for each array element, for each face, each mip level's slices.
  std::uint64_t chain = 0;
  for (std::uint32_t l = 0; l < levels; ++l)
    chain = Add(chain, Mul(SliceBytes(format, std::max(width >> l, 1u), std::max(height >> l, 1u)),
                           std::max(depth >> l, 1u)));
  const std::uint64_t total = Mul(Mul(chain, faces), elements);
  if (total > size - data_start)
    return Invalid(
        "DDS " + format.name + " data needs " +
            (total == UINT64_MAX ? std::string("more than 2^64") : std::to_string(total)) +
            " bytes for " + std::to_string(levels) + " mip level(s)" +
            (faces > 1 ? ", " + std::to_string(faces) + " faces" : std::string()) +
            (elements > 1 ? ", " + std::to_string(elements) + " array elements" : std::string()) +
            ", " + std::to_string(size - data_start) + " are left (truncated)",
        data_start);

  Pixels out;
  out.width = width;
  out.height = height;
  out.rgba.resize(std::size_t{width} * height * 4);
  const std::uint8_t* src = d + data_start;
  bool precision_lost = false;
  switch (format.codec) {
    case Codec::kBc1:
    case Codec::kBc2:
    case Codec::kBc3: {
      const int flags = format.codec == Codec::kBc1   ? squish::kDxt1
                        : format.codec == Codec::kBc2 ? squish::kDxt3
                                                      : squish::kDxt5;
      // Both are at most kMaxDimension and width * 4 fits an int.
      squish::DecompressImage(out.rgba.data(), static_cast<int>(width), static_cast<int>(height),
                              static_cast<int>(width * 4), src, flags);
      break;
    }
    case Codec::kBc4:
    case Codec::kBc5:
      DecodeBc45(format.codec == Codec::kBc5, src, width, height, out.rgba.data());
      break;
    case Codec::kMasks:
      DecodeMasks(format, src, width, height, out.rgba.data());
      for (std::uint32_t m : format.masks) precision_lost |= std::popcount(m) > 8;
      break;
  }

  if (format.premultiplied) {
    for (std::size_t i = 0; i < out.rgba.size(); i += 4) {
      const unsigned a = out.rgba[i + 3];
      if (a == 0 || a == 255) continue;
      for (std::size_t c = 0; c < 3; ++c)
        out.rgba[i + c] =
            static_cast<std::uint8_t>(std::min(255u, (out.rgba[i + c] * 255u + a / 2) / a));
    }
    Warn(diag, file_name,
         format.name +
             ": premultiplied alpha divided out (dark, transparent texels lose precision)");
  }
  if (precision_lost) Warn(diag, file_name, format.name + ": channels reduced to 8 bits");
  if (format.codec == Codec::kBc4)
    Note(diag, file_name, format.name + ": the single channel written as grey");
  if (format.codec == Codec::kBc5)
    Note(diag, file_name,
         format.name + ": two-channel normal map, blue reconstructed as the normal's z");
  if (levels > 1)
    Note(diag, file_name,
         std::to_string(levels - 1) +
             " mip level(s) after the first dropped (glTF viewers make their own)");
  if (cube)
    Warn(diag, file_name,
         "cube map: face " + first_face + " kept, " + std::to_string(faces - 1) +
             " face(s) dropped (glTF has no cube maps)");
  if (depth > 1)
    Warn(diag, file_name,
         "volume texture: slice 1 of " + std::to_string(depth) + " kept (glTF has no 3D textures)");
  if (elements > 1)
    Warn(diag, file_name, "texture array: element 1 of " + std::to_string(elements) + " kept");
  return out;
}

}  // namespace meshpress::formats::image::internal
