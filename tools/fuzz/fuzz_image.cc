// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target for the texture images (formats/image): any input, named as each type (the
// name matters only for TGA, which has no magic number), is rejected with a message or decoded
// to width * height RGBA pixels, which EncodePng must write and Decode read back unchanged;
// ToWebImage must agree.
#include <array>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>
#include <vector>

#include "formats/image/image.h"

namespace {

namespace img = meshpress::formats::image;

// Smaller than Decode's default, so that a tiny PNG inflating to a huge image costs
// milliseconds, not seconds; the limit's own code runs either way.
constexpr std::uint64_t kMaxPixels = std::uint64_t{1} << 20;

[[noreturn]] void Fail(const char* what, const meshpress::Status& status = {}) {
  std::fprintf(stderr, "%s %s\n", what, status.ToString().c_str());
  std::abort();
}

// Whether `bytes` decode (as `name`).
bool Check(std::span<const std::uint8_t> bytes, const char* name) {
  meshpress::Diagnostics diag;
  meshpress::Result<img::Pixels> p = img::Decode(bytes, name, diag, kMaxPixels);
  if (!p.ok()) {
    if (p.status().message().empty()) Fail("an error without a message");
    return false;
  }
  if (p->width == 0 || p->height == 0 || p->rgba.size() != std::size_t{p->width} * p->height * 4 ||
      std::uint64_t{p->width} * p->height > kMaxPixels)
    Fail("decoded pixels of the wrong size");
  meshpress::Result<std::vector<std::uint8_t>> png = img::EncodePng(*p);
  if (!png.ok()) Fail("decoded pixels do not encode:", png.status());
  meshpress::Diagnostics again;
  meshpress::Result<img::Pixels> back = img::Decode(*png, "back.png", again, kMaxPixels);
  if (!back.ok()) Fail("our own PNG does not decode:", back.status());
  if (!(*back == *p)) Fail("our own PNG decodes to other pixels");
  if (again.HasLoss()) Fail("our own PNG decodes with a loss");
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> bytes(data, size);
  // Each name once per distinct sniffed type: the other names would decode the same way.
  std::array<bool, 6> tried{};
  bool as_tga = false;
  for (const char* name : {"fuzz.tga", "fuzz.dds", "fuzz.png", "fuzz.bmp", "fuzz.jpg"}) {
    const auto type = static_cast<std::size_t>(img::Sniff(bytes, name));
    if (tried[type]) continue;
    tried[type] = true;
    const bool ok = Check(bytes, name);
    if (std::string_view(name) == "fuzz.tga") as_tga = ok;
  }
  // ToWebImage passes PNG and JPEG through and otherwise decodes with Decode's larger default
  // limit, which the checks above ran with kMaxPixels: only what decoded there goes on.
  const img::ImageType type = img::Sniff(bytes, "fuzz.tga");
  if (type != img::ImageType::kPng && type != img::ImageType::kJpeg && !as_tga) return 0;
  meshpress::Diagnostics diag;
  meshpress::Result<img::WebImage> web = img::ToWebImage(bytes, "fuzz.tga", diag);
  if (!web.ok()) {
    if (web.status().message().empty()) Fail("a web image error without a message");
  } else if (web->bytes.empty() || web->width == 0 || web->height == 0 ||
             (web->mime_type != "image/png" && web->mime_type != "image/jpeg") ||
             (!web->converted && web->bytes.size() != size)) {
    Fail("an inconsistent web image");
  }
  return 0;
}
