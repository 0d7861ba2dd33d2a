// SPDX-License-Identifier: GPL-3.0-or-later
// formats/image: fixtures made here (TGA, BMP, DDS with libsquish's encoder, PNG and JPEG with
// Debian's stb_image_write) decoded to the exact pixels, top row first; PNG/JPEG passed
// through byte for byte; every prefix and corrupted header field rejected cleanly, with no
// allocation past max_pixels; and every image of the Ogre media corpus published, checked
// against Debian's own stb_image and libsquish.
#include "formats/image/image.h"

#include <gtest/gtest.h>
#include <squish.h>
#include <stb/stb_image.h>
#include <stb/stb_image_write.h>
#include <zlib.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <new>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include "tests/test_util.h"

// The largest single allocation while `g_tracking` is set: under ASan every malloc and new
// (stb_image's, libsquish's, ours) through the sanitizer's hook, otherwise every operator new
// (our vectors; stb is only reached after our size checks).
namespace {
std::atomic<bool> g_tracking{false};
std::atomic<std::size_t> g_largest{0};
void Record(std::size_t n) {
  if (!g_tracking.load(std::memory_order_relaxed)) return;
  std::size_t seen = g_largest.load(std::memory_order_relaxed);
  while (n > seen && !g_largest.compare_exchange_weak(seen, n)) {
  }
}
}  // namespace

#if defined(__SANITIZE_ADDRESS__)
#define MESHPRESS_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define MESHPRESS_TEST_ASAN 1
#endif
#endif

#ifdef MESHPRESS_TEST_ASAN
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*,
                                                                             std::size_t),
                                                         void (*free_hook)(const volatile void*));
namespace {
void MallocHook(const volatile void*, std::size_t n) { Record(n); }
void FreeHook(const volatile void*) {}
const int kHooksInstalled = __sanitizer_install_malloc_and_free_hooks(&MallocHook, &FreeHook);
}  // namespace
#else
// Not inlined, so that GCC does not see free() applied to what operator new returned.
[[gnu::noinline]] void* operator new(std::size_t n) {
  Record(n);
  void* p = std::malloc(n == 0 ? 1 : n);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#endif

namespace meshpress {
namespace {

namespace img = formats::image;
using Bytes = std::vector<std::uint8_t>;
namespace fs = std::filesystem;

// ---- little helpers ----

void Put16(Bytes& b, std::size_t at, std::uint32_t v) {
  b[at] = static_cast<std::uint8_t>(v);
  b[at + 1] = static_cast<std::uint8_t>(v >> 8);
}
void Put32(Bytes& b, std::size_t at, std::uint32_t v) {
  for (std::size_t i = 0; i < 4; ++i) b[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
}
void PutBe32(Bytes& b, std::size_t at, std::uint32_t v) {
  for (std::size_t i = 0; i < 4; ++i) b[at + i] = static_cast<std::uint8_t>(v >> (24 - 8 * i));
}
void Append(Bytes& b, const Bytes& more) { b.insert(b.end(), more.begin(), more.end()); }
std::uint32_t Le32(const Bytes& b, std::size_t at) {
  return std::uint32_t{b[at]} | std::uint32_t{b[at + 1]} << 8 | std::uint32_t{b[at + 2]} << 16 |
         std::uint32_t{b[at + 3]} << 24;
}
constexpr std::uint32_t Cc(std::string_view s) {
  return std::uint32_t(std::uint8_t(s[0])) | std::uint32_t(std::uint8_t(s[1])) << 8 |
         std::uint32_t(std::uint8_t(s[2])) << 16 | std::uint32_t(std::uint8_t(s[3])) << 24;
}

img::Pixels Blank(std::uint32_t w, std::uint32_t h) {
  img::Pixels p;
  p.width = w;
  p.height = h;
  p.rgba.assign(std::size_t{w} * h * 4, 0);
  return p;
}

std::uint8_t* At(img::Pixels& p, std::uint32_t x, std::uint32_t y) {
  return p.rgba.data() + (std::size_t{y} * p.width + x) * 4;
}
const std::uint8_t* At(const img::Pixels& p, std::uint32_t x, std::uint32_t y) {
  return p.rgba.data() + (std::size_t{y} * p.width + x) * 4;
}

// A pattern where every row and column differs, so that a flip or a mirror shows.
img::Pixels Pattern(std::uint32_t w, std::uint32_t h, bool alpha) {
  img::Pixels p = Blank(w, h);
  for (std::uint32_t y = 0; y < h; ++y)
    for (std::uint32_t x = 0; x < w; ++x) {
      std::uint8_t* q = At(p, x, y);
      q[0] = static_cast<std::uint8_t>(x * 37 + y * 11);
      q[1] = static_cast<std::uint8_t>(x * 5 + y * 71 + 13);
      q[2] = static_cast<std::uint8_t>(x * y + 101);
      q[3] = alpha ? static_cast<std::uint8_t>(x * 29 + y * 53 + 7) : 255;
    }
  return p;
}

// Runs of four equal pixels in reading order, across row ends: what TGA's RLE packs.
img::Pixels RunPattern(std::uint32_t w, std::uint32_t h, bool alpha) {
  img::Pixels p = Blank(w, h);
  for (std::uint32_t i = 0; i < w * h; ++i) {
    const std::uint32_t k = i / 4;
    std::uint8_t* q = p.rgba.data() + std::size_t{i} * 4;
    q[0] = static_cast<std::uint8_t>(k * 41);
    q[1] = static_cast<std::uint8_t>(k * 13 + 5);
    q[2] = static_cast<std::uint8_t>(255 - k * 7);
    q[3] = alpha ? static_cast<std::uint8_t>(k * 61 + 1) : 255;
  }
  // A few single pixels, so that raw packets occur too.
  for (std::uint32_t i = 1; i < w * h; i += 9) p.rgba[std::size_t{i} * 4] ^= 0x55;
  return p;
}

img::Pixels Opaque(img::Pixels p) {
  for (std::size_t i = 3; i < p.rgba.size(); i += 4) p.rgba[i] = 255;
  return p;
}

// "" when equal, else the first differing pixel.
std::string PixelDiff(const img::Pixels& got, const img::Pixels& want) {
  if (got.width != want.width || got.height != want.height)
    return "size " + std::to_string(got.width) + "x" + std::to_string(got.height) +
           " != " + std::to_string(want.width) + "x" + std::to_string(want.height);
  if (got.rgba.size() != want.rgba.size()) return "buffer sizes differ";
  for (std::uint32_t y = 0; y < got.height; ++y)
    for (std::uint32_t x = 0; x < got.width; ++x) {
      const std::uint8_t* a = At(got, x, y);
      const std::uint8_t* b = At(want, x, y);
      if (std::memcmp(a, b, 4) != 0) {
        char s[160];
        std::snprintf(s, sizeof s, "pixel (%u, %u): got %u %u %u %u, want %u %u %u %u", x, y, a[0],
                      a[1], a[2], a[3], b[0], b[1], b[2], b[3]);
        return s;
      }
    }
  return "";
}

img::Pixels MustDecode(const Bytes& bytes, const std::string& name, Diagnostics* diag = nullptr) {
  Diagnostics local;
  Result<img::Pixels> p = img::Decode(bytes, name, diag != nullptr ? *diag : local);
  EXPECT_TRUE(p.ok()) << name << ": " << p.status().ToString();
  return p.ok() ? *p : img::Pixels{};
}

std::string Messages(const Diagnostics& diag) {
  std::string s;
  for (const Warning& w : diag.warnings())
    s += (w.loss ? "[warn] " : "[note] ") + w.part + ": " + w.message + "\n";
  return s;
}

bool HasMessage(const Diagnostics& diag, const std::string& text, bool loss) {
  for (const Warning& w : diag.warnings())
    if (w.part == "textures" && w.loss == loss && w.message.find(text) != std::string::npos)
      return true;
  return false;
}

// Debian's stb_image (libstb.so, not our copy): RGBA, as it orients it.
img::Pixels StbDecode(const Bytes& bytes) {
  int w = 0, h = 0, n = 0;
  stbi_uc* data =
      stbi_load_from_memory(bytes.data(), static_cast<int>(bytes.size()), &w, &h, &n, 4);
  if (data == nullptr) return {};
  img::Pixels p;
  p.width = static_cast<std::uint32_t>(w);
  p.height = static_cast<std::uint32_t>(h);
  p.rgba.assign(data, data + std::size_t(w) * std::size_t(h) * 4);
  stbi_image_free(data);
  return p;
}

// ---- TGA ----

struct TgaOptions {
  int bits = 24;  // 24 or 32
  bool rle = false;
  bool top_down = false;
  bool right_to_left = false;
};

Bytes MakeTga(const img::Pixels& p, const TgaOptions& o) {
  Bytes b(18, 0);
  const std::string id = "meshpress";
  b[0] = static_cast<std::uint8_t>(id.size());
  b[2] = o.rle ? 10 : 2;
  Put16(b, 12, p.width);
  Put16(b, 14, p.height);
  b[16] = static_cast<std::uint8_t>(o.bits);
  b[17] = static_cast<std::uint8_t>((o.bits == 32 ? 8 : 0) | (o.top_down ? 0x20 : 0) |
                                    (o.right_to_left ? 0x10 : 0));
  b.insert(b.end(), id.begin(), id.end());
  // File order: bottom row first unless top-down; BGR(A).
  std::vector<std::array<std::uint8_t, 4>> px;
  for (std::uint32_t r = 0; r < p.height; ++r) {
    const std::uint32_t y = o.top_down ? r : p.height - 1 - r;
    for (std::uint32_t c = 0; c < p.width; ++c) {
      const std::uint32_t x = o.right_to_left ? p.width - 1 - c : c;
      const std::uint8_t* q = At(p, x, y);
      px.push_back({q[2], q[1], q[0], q[3]});
    }
  }
  const std::size_t n = static_cast<std::size_t>(o.bits / 8);
  auto put = [&](const std::array<std::uint8_t, 4>& v) {
    b.insert(b.end(), v.begin(), v.begin() + n);
  };
  if (!o.rle) {
    for (const auto& v : px) put(v);
    return b;
  }
  for (std::size_t i = 0; i < px.size();) {
    std::size_t run = 1;
    while (i + run < px.size() && run < 128 && px[i + run] == px[i]) ++run;
    if (run >= 2) {
      b.push_back(static_cast<std::uint8_t>(0x80 | (run - 1)));
      put(px[i]);
      i += run;
      continue;
    }
    std::size_t raw = 1;
    while (i + raw < px.size() && raw < 128 &&
           !(i + raw + 1 < px.size() && px[i + raw] == px[i + raw + 1]))
      ++raw;
    b.push_back(static_cast<std::uint8_t>(raw - 1));
    for (std::size_t k = 0; k < raw; ++k) put(px[i + k]);
    i += raw;
  }
  return b;
}

// ---- BMP ----

Bytes MakeBmp(const img::Pixels& p, int bits, bool top_down) {
  const std::size_t row = (std::size_t{p.width} * static_cast<std::size_t>(bits) + 31) / 32 * 4;
  Bytes b(54, 0);
  b[0] = 'B';
  b[1] = 'M';
  Put32(b, 2, static_cast<std::uint32_t>(54 + row * p.height));
  Put32(b, 10, 54);
  Put32(b, 14, 40);
  Put32(b, 18, p.width);
  Put32(b, 22,
        top_down ? static_cast<std::uint32_t>(-static_cast<std::int32_t>(p.height)) : p.height);
  Put16(b, 26, 1);
  Put16(b, 28, static_cast<std::uint32_t>(bits));
  Put32(b, 34, static_cast<std::uint32_t>(row * p.height));
  for (std::uint32_t r = 0; r < p.height; ++r) {
    const std::uint32_t y = top_down ? r : p.height - 1 - r;
    Bytes line(row, 0);
    for (std::uint32_t x = 0; x < p.width; ++x) {
      const std::uint8_t* q = At(p, x, y);
      std::uint8_t* o = line.data() + std::size_t{x} * static_cast<std::size_t>(bits / 8);
      o[0] = q[2];
      o[1] = q[1];
      o[2] = q[0];
      if (bits == 32) o[3] = q[3];
    }
    Append(b, line);
  }
  return b;
}

// ---- DDS ----

struct Dds {
  std::uint32_t width = 0, height = 0, depth = 0, mips = 0, caps2 = 0;
  std::uint32_t pf_flags = 0, fourcc = 0, bits = 0;
  std::array<std::uint32_t, 4> masks{};
  bool dx10 = false;
  std::uint32_t dxgi = 0, dimension = 3, misc = 0, array = 1, misc2 = 0;
  Bytes data;
};

Bytes MakeDds(const Dds& d) {
  Bytes b(128, 0);
  std::memcpy(b.data(), "DDS ", 4);
  Put32(b, 4, 124);
  Put32(b, 8, 0x1007 | (d.mips > 1 ? 0x20000 : 0) | (d.depth > 1 ? 0x800000 : 0));
  Put32(b, 12, d.height);
  Put32(b, 16, d.width);
  Put32(b, 24, d.depth);
  Put32(b, 28, d.mips);
  Put32(b, 76, 32);
  Put32(b, 80, d.dx10 ? 0x4 : d.pf_flags);
  Put32(b, 84, d.dx10 ? Cc("DX10") : d.fourcc);
  Put32(b, 88, d.bits);
  for (std::size_t i = 0; i < 4; ++i) Put32(b, 92 + 4 * i, d.masks[i]);
  Put32(b, 108, 0x1000 | (d.mips > 1 ? 0x400008 : 0));
  Put32(b, 112, d.caps2);
  if (d.dx10) {
    Bytes ext(20, 0);
    Put32(ext, 0, d.dxgi);
    Put32(ext, 4, d.dimension);
    Put32(ext, 8, d.misc);
    Put32(ext, 12, d.array);
    Put32(ext, 16, d.misc2);
    Append(b, ext);
  }
  Append(b, d.data);
  return b;
}

Bytes Compress(const img::Pixels& p, int flags) {
  const int w = static_cast<int>(p.width), h = static_cast<int>(p.height);
  Bytes blocks(static_cast<std::size_t>(squish::GetStorageRequirements(w, h, flags)));
  squish::CompressImage(p.rgba.data(), w, h, blocks.data(), flags);
  return blocks;
}

img::Pixels Decompress(const Bytes& blocks, std::uint32_t w, std::uint32_t h, int flags) {
  img::Pixels p = Blank(w, h);
  squish::DecompressImage(p.rgba.data(), static_cast<int>(w), static_cast<int>(h), blocks.data(),
                          flags);
  return p;
}

// RGBA8 bytes as stored: R, G, B, A (DXGI R8G8B8A8) or B, G, R, A (A8R8G8B8 masks).
Bytes Raw(const img::Pixels& p, bool bgra) {
  Bytes b = p.rgba;
  if (bgra)
    for (std::size_t i = 0; i < b.size(); i += 4) std::swap(b[i], b[i + 2]);
  return b;
}

Dds Rgba8(const img::Pixels& p) {
  Dds d;
  d.width = p.width;
  d.height = p.height;
  d.pf_flags = 0x41;  // RGB | ALPHAPIXELS
  d.bits = 32;
  d.masks = {0xff, 0xff00, 0xff0000, 0xff000000};
  d.data = Raw(p, false);
  return d;
}

Dds Bgra8(const img::Pixels& p) {
  Dds d = Rgba8(p);
  d.masks = {0xff0000, 0xff00, 0xff, 0xff000000};
  d.data = Raw(p, true);
  return d;
}

Dds Bc(const img::Pixels& p, std::string_view fourcc, int flags) {
  Dds d;
  d.width = p.width;
  d.height = p.height;
  d.pf_flags = 0x4;
  d.fourcc = Cc(fourcc);
  d.data = Compress(p, flags);
  return d;
}

// Half-size images, for mip levels.
img::Pixels Half(const img::Pixels& p) {
  img::Pixels q = Blank(std::max(p.width / 2, 1u), std::max(p.height / 2, 1u));
  for (std::uint32_t y = 0; y < q.height; ++y)
    for (std::uint32_t x = 0; x < q.width; ++x)
      std::memcpy(At(q, x, y), At(p, std::min(x * 2, p.width - 1), std::min(y * 2, p.height - 1)),
                  4);
  return q;
}

img::Pixels Solid(std::uint32_t w, std::uint32_t h, std::array<std::uint8_t, 4> c) {
  img::Pixels p = Blank(w, h);
  for (std::size_t i = 0; i < p.rgba.size(); i += 4) std::memcpy(&p.rgba[i], c.data(), 4);
  return p;
}

// ---- PNG and JPEG made by Debian's stb_image_write ----

void Sink(void* context, void* data, int size) {
  auto* out = static_cast<Bytes*>(context);
  const auto* p = static_cast<const std::uint8_t*>(data);
  out->insert(out->end(), p, p + size);
}

Bytes StbPng(const img::Pixels& p) {
  Bytes out;
  stbi_write_png_to_func(&Sink, &out, static_cast<int>(p.width), static_cast<int>(p.height), 4,
                         p.rgba.data(), static_cast<int>(p.width * 4));
  return out;
}

Bytes StbJpeg(const img::Pixels& p) {
  Bytes out;
  stbi_write_jpg_to_func(&Sink, &out, static_cast<int>(p.width), static_cast<int>(p.height), 4,
                         p.rgba.data(), 90);
  return out;
}

// A PNG chunk with its CRC.
void PngChunk(Bytes& b, const char* type, const Bytes& data) {
  Bytes c(8, 0);
  PutBe32(c, 0, static_cast<std::uint32_t>(data.size()));
  std::memcpy(c.data() + 4, type, 4);
  Append(c, data);
  const uLong crc = crc32(0, c.data() + 4, static_cast<uInt>(c.size() - 4));
  c.resize(c.size() + 4);
  PutBe32(c, c.size() - 4, static_cast<std::uint32_t>(crc));
  Append(b, c);
}

// ---- the fixtures every robustness sweep runs over ----

struct Fixture {
  std::string name;  // with the extension Decode sniffs TGA by
  Bytes bytes;
  img::Pixels want;  // empty: not compared
};

std::vector<Fixture> Fixtures() {
  std::vector<Fixture> f;
  const img::Pixels rgb = Pattern(13, 7, false), rgba = Pattern(13, 7, true);
  const img::Pixels runs = RunPattern(11, 6, true);
  for (int bits : {24, 32})
    for (bool top : {false, true}) {
      const img::Pixels& p = bits == 32 ? rgba : rgb;
      const std::string suffix = std::to_string(bits) + (top ? "_top" : "_bottom");
      TgaOptions o;
      o.bits = bits;
      o.top_down = top;
      f.push_back({"raw" + suffix + ".tga", MakeTga(p, o), p});
      o.rle = true;
      const img::Pixels r = bits == 32 ? runs : Opaque(runs);
      f.push_back({"rle" + suffix + ".tga", MakeTga(r, o), r});
      f.push_back({"bmp" + suffix + ".bmp", MakeBmp(p, bits, top), p});
    }
  const img::Pixels p8 = Pattern(8, 8, true), p10 = Pattern(10, 6, true);
  f.push_back({"rgba8.dds", MakeDds(Rgba8(p10)), p10});
  f.push_back({"bgra8.dds", MakeDds(Bgra8(p10)), p10});
  f.push_back({"dxt1.dds", MakeDds(Bc(p10, "DXT1", squish::kDxt1)),
               Decompress(Compress(p10, squish::kDxt1), 10, 6, squish::kDxt1)});
  f.push_back({"dxt3.dds", MakeDds(Bc(p10, "DXT3", squish::kDxt3)),
               Decompress(Compress(p10, squish::kDxt3), 10, 6, squish::kDxt3)});
  f.push_back({"dxt5.dds", MakeDds(Bc(p10, "DXT5", squish::kDxt5)),
               Decompress(Compress(p10, squish::kDxt5), 10, 6, squish::kDxt5)});
  {
    Dds d = Bc(p8, "DXT5", squish::kDxt5);
    d.mips = 4;
    for (img::Pixels m = Half(p8); d.mips > 0; m = Half(m)) {
      Append(d.data, Compress(m, squish::kDxt5));
      if (m.width == 1) break;
    }
    f.push_back({"dxt5_mips.dds", MakeDds(d),
                 Decompress(Compress(p8, squish::kDxt5), 8, 8, squish::kDxt5)});
  }
  {
    Dds d = Rgba8(Solid(4, 4, {255, 0, 0, 255}));
    d.caps2 = 0x200 | 0xfc00;
    const std::array<std::array<std::uint8_t, 4>, 5> others = {
        {{0, 255, 0, 255}, {0, 0, 255, 255}, {9, 9, 9, 255}, {80, 80, 0, 255}, {0, 7, 70, 255}}};
    for (const auto& c : others) Append(d.data, Raw(Solid(4, 4, c), false));
    f.push_back({"cube.dds", MakeDds(d), Solid(4, 4, {255, 0, 0, 255})});
  }
  {
    Dds d = Bc(p10, "DXT5", squish::kDxt5);
    d.dx10 = true;
    d.dxgi = 77;
    f.push_back({"dx10_bc3.dds", MakeDds(d),
                 Decompress(Compress(p10, squish::kDxt5), 10, 6, squish::kDxt5)});
  }
  f.push_back({"stb.png", StbPng(rgba), rgba});
  f.push_back({"stb.jpg", StbJpeg(rgb), {}});
  return f;
}

// ---- sniffing ----

TEST(ImageSniff, ByContentAndTgaByName) {
  const Bytes png = StbPng(Pattern(3, 2, false)), jpg = StbJpeg(Pattern(3, 2, false));
  EXPECT_EQ(img::Sniff(png, "a.png"), img::ImageType::kPng);
  EXPECT_EQ(img::Sniff(png, "a.tga"), img::ImageType::kPng);  // the content decides
  EXPECT_EQ(img::Sniff(jpg, "renamed.png"), img::ImageType::kJpeg);
  EXPECT_EQ(img::Sniff(MakeDds(Rgba8(Pattern(2, 2, true))), "x"), img::ImageType::kDds);
  EXPECT_EQ(img::Sniff(MakeBmp(Pattern(2, 2, false), 24, false), ""), img::ImageType::kBmp);
  const Bytes tga = MakeTga(Pattern(2, 2, false), {});
  EXPECT_EQ(img::Sniff(tga, "dir/SINBAD.TGA"), img::ImageType::kTga);
  EXPECT_EQ(img::Sniff(tga, "a.Tga"), img::ImageType::kTga);
  EXPECT_EQ(img::Sniff(tga, "a.tgax"), img::ImageType::kUnknown);
  EXPECT_EQ(img::Sniff({}, "a.png"), img::ImageType::kUnknown);
  EXPECT_STREQ(img::TypeName(img::ImageType::kDds), "DDS");
  EXPECT_STREQ(img::TypeName(img::ImageType::kUnknown), "unknown");
}

TEST(ImageSniff, OtherFormatsAreNamed) {
  Diagnostics diag;
  const std::string gif = "GIF89a\x01\x00\x01\x00";
  Result<img::Pixels> r = img::Decode(Bytes(gif.begin(), gif.end()), "a.gif", diag);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), ErrorCode::kUnsupported);
  EXPECT_NE(r.status().message().find("GIF"), std::string::npos) << r.status().ToString();
  Result<img::Pixels> text = img::Decode(Bytes{'h', 'e', 'l', 'l', 'o'}, "a.png", diag);
  ASSERT_FALSE(text.ok());
  EXPECT_EQ(text.status().code(), ErrorCode::kInvalidInput);
  EXPECT_NE(text.status().message().find("68 65 6c"), std::string::npos);
}

// ---- exact pixels, top row first ----

TEST(ImageDecode, EveryFixtureGivesItsPixelsTopRowFirst) {
  for (const Fixture& f : Fixtures()) {
    if (f.want.rgba.empty()) continue;
    SCOPED_TRACE(f.name);
    EXPECT_EQ(PixelDiff(MustDecode(f.bytes, f.name), f.want), "");
  }
}

TEST(ImageDecode, TgaOriginsAndRightToLeft) {
  const img::Pixels p = Pattern(9, 5, true);
  for (bool rle : {false, true})
    for (bool top : {false, true}) {
      TgaOptions o;
      o.bits = 32;
      o.rle = rle;
      o.top_down = top;
      o.right_to_left = true;
      SCOPED_TRACE(std::string(rle ? "rle" : "raw") + (top ? " top" : " bottom"));
      // stb_image ignores descriptor bit 4; we mirror the rows back.
      EXPECT_EQ(PixelDiff(MustDecode(MakeTga(p, o), "m.tga"), p), "");
    }
  // The orientation is ours to check, independently of stb: the bottom-up file's first
  // pixel is the bottom-left one.
  TgaOptions o;
  const Bytes bottom_up = MakeTga(Pattern(9, 5, false), o);
  const img::Pixels d = MustDecode(bottom_up, "b.tga");
  const std::size_t first = 18 + bottom_up[0];
  EXPECT_EQ(At(d, 0, 4)[0], bottom_up[first + 2]);
  EXPECT_EQ(At(d, 0, 4)[2], bottom_up[first]);
}

TEST(ImageDecode, TgaPalettedAndGrey) {
  // 8-bit indices into a 24-bit colour map of 3 entries.
  Bytes b(18, 0);
  b[1] = 1;
  b[2] = 1;
  Put16(b, 5, 3);
  b[7] = 24;
  Put16(b, 12, 2);
  Put16(b, 14, 2);
  b[16] = 8;
  b[17] = 0x20;                                            // top-down
  Append(b, {0, 0, 255, /**/ 0, 255, 0, /**/ 255, 0, 0});  // BGR: red, green, blue
  Append(b, {0, 1, 2, 1});
  Diagnostics diag;
  const img::Pixels p = MustDecode(b, "pal.tga", &diag);
  img::Pixels want = Blank(2, 2);
  want.rgba = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 0, 255, 0, 255};
  EXPECT_EQ(PixelDiff(p, want), "");
  EXPECT_TRUE(HasMessage(diag, "palette", false)) << Messages(diag);

  Bytes g(18, 0);
  g[2] = 3;
  Put16(g, 12, 2);
  Put16(g, 14, 1);
  g[16] = 8;
  Append(g, {10, 200});
  want = Blank(2, 1);
  want.rgba = {10, 10, 10, 255, 200, 200, 200, 255};
  EXPECT_EQ(PixelDiff(MustDecode(g, "grey.tga"), want), "");
}

TEST(ImageDecode, BmpPaletted) {
  // 8-bit, 3x2, bottom-up, 256-entry palette: index i is (i, 255 - i, i / 2).
  const std::uint32_t w = 3, h = 2;
  Bytes b(54, 0);
  b[0] = 'B';
  b[1] = 'M';
  Put32(b, 10, 54 + 1024);
  Put32(b, 14, 40);
  Put32(b, 18, w);
  Put32(b, 22, h);
  Put16(b, 26, 1);
  Put16(b, 28, 8);
  for (std::uint32_t i = 0; i < 256; ++i)
    Append(b, {static_cast<std::uint8_t>(i / 2), static_cast<std::uint8_t>(255 - i),
               static_cast<std::uint8_t>(i), 0});
  Append(b, {7, 8, 9, 0});    // bottom row
  Append(b, {1, 2, 250, 0});  // top row
  Put32(b, 2, static_cast<std::uint32_t>(b.size()));
  Diagnostics diag;
  const img::Pixels p = MustDecode(b, "p.bmp", &diag);
  ASSERT_EQ(p.rgba.size(), std::size_t{w * h * 4});
  auto expect = [&](std::uint32_t x, std::uint32_t y, std::uint8_t i) {
    const std::uint8_t* q = At(p, x, y);
    EXPECT_EQ(q[0], i) << x << "," << y;
    EXPECT_EQ(q[1], 255 - i);
    EXPECT_EQ(q[2], i / 2);
    EXPECT_EQ(q[3], 255);
  };
  expect(0, 0, 1);
  expect(2, 0, 250);
  expect(0, 1, 7);
  expect(2, 1, 9);
  EXPECT_TRUE(HasMessage(diag, "palette", false)) << Messages(diag);

  // A palette of two colours and an index of 7: stb_image would read an uninitialised entry.
  Bytes two(b.begin(), b.begin() + 54 + 8);
  Put32(two, 10, 54 + 8);
  Append(two, {0, 1, 0, 0, 1, 1, 7, 0});
  Put32(two, 2, static_cast<std::uint32_t>(two.size()));
  Result<img::Pixels> r = img::Decode(two, "two.bmp", diag);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("index 7 beyond its palette of 2 colours"), std::string::npos)
      << r.status().ToString();
}

TEST(ImageDecode, BcOrientationRowZeroIsTheTop) {
  // Solid 4x4 blocks of pure colours survive BC1-BC3 exactly: red on top, blue below.
  img::Pixels p = Blank(8, 8);
  for (std::uint32_t y = 0; y < 8; ++y)
    for (std::uint32_t x = 0; x < 8; ++x) {
      std::uint8_t* q = At(p, x, y);
      q[0] = y < 4 ? 255 : 0;
      q[2] = y < 4 ? 0 : 255;
      q[3] = 255;
    }
  for (auto [cc, flags] : {std::pair{"DXT1", squish::kDxt1}, std::pair{"DXT3", squish::kDxt3},
                           std::pair{"DXT5", squish::kDxt5}}) {
    Dds d;
    d.width = d.height = 8;
    d.pf_flags = 0x4;
    d.fourcc = Cc(cc);
    d.data = Compress(p, flags);
    SCOPED_TRACE(cc);
    EXPECT_EQ(PixelDiff(MustDecode(MakeDds(d), "o.dds"), p), "");
  }
}

TEST(ImageDecode, BcBlocksEqualSquishAtOddSizes) {
  for (auto [w, h] : {std::pair{1u, 1u}, std::pair{3u, 5u}, std::pair{17u, 9u}})
    for (auto [cc, flags] : {std::pair{"DXT1", squish::kDxt1}, std::pair{"DXT3", squish::kDxt3},
                             std::pair{"DXT5", squish::kDxt5}}) {
      const img::Pixels p = Pattern(w, h, true);
      Dds d;
      d.width = w;
      d.height = h;
      d.pf_flags = 0x4;
      d.fourcc = Cc(cc);
      d.data = Compress(p, flags);
      SCOPED_TRACE(std::string(cc) + " " + std::to_string(w) + "x" + std::to_string(h));
      EXPECT_EQ(PixelDiff(MustDecode(MakeDds(d), "o.dds"), Decompress(d.data, w, h, flags)), "");
    }
}

TEST(ImageDecode, DdsMipsKeepLevelZeroWithANote) {
  for (const Fixture& f : Fixtures()) {
    if (f.name != "dxt5_mips.dds") continue;
    Diagnostics diag;
    EXPECT_EQ(PixelDiff(MustDecode(f.bytes, f.name, &diag), f.want), "");
    EXPECT_TRUE(HasMessage(diag, "3 mip level(s) after the first dropped", false))
        << Messages(diag);
    EXPECT_FALSE(diag.HasLoss()) << Messages(diag);
    // The note names the file.
    EXPECT_EQ(diag.warnings()[0].message.rfind("dxt5_mips.dds: ", 0), 0u);
  }
}

TEST(ImageDecode, CubeMapKeepsTheFirstFaceWithAWarning) {
  for (const Fixture& f : Fixtures()) {
    if (f.name != "cube.dds") continue;
    Diagnostics diag;
    EXPECT_EQ(PixelDiff(MustDecode(f.bytes, f.name, &diag), f.want), "");
    EXPECT_TRUE(HasMessage(diag, "cube map: face +X kept, 5 face(s) dropped", true))
        << Messages(diag);
  }
  // A partial cube map (-X and +Z only) starts with its first face present.
  Dds d = Rgba8(Solid(2, 2, {1, 2, 3, 255}));
  d.caps2 = 0x200 | 0x800 | 0x4000;
  Append(d.data, Raw(Solid(2, 2, {4, 5, 6, 255}), false));
  Diagnostics diag;
  EXPECT_EQ(PixelDiff(MustDecode(MakeDds(d), "c.dds", &diag), Solid(2, 2, {1, 2, 3, 255})), "");
  EXPECT_TRUE(HasMessage(diag, "face -X kept, 1 face(s) dropped", true)) << Messages(diag);
}

TEST(ImageDecode, VolumeKeepsTheFirstSlice) {
  Dds d = Rgba8(Solid(4, 2, {10, 20, 30, 40}));
  d.caps2 = 0x200000;
  d.depth = 3;
  d.mips = 2;
  Append(d.data, Raw(Solid(4, 2, {50, 60, 70, 80}), false));
  Append(d.data, Raw(Solid(4, 2, {90, 100, 110, 120}), false));
  Append(d.data, Raw(Solid(2, 1, {1, 1, 1, 1}), false));  // level 1: 2x1x1
  Diagnostics diag;
  EXPECT_EQ(PixelDiff(MustDecode(MakeDds(d), "v.dds", &diag), Solid(4, 2, {10, 20, 30, 40})), "");
  EXPECT_TRUE(HasMessage(diag, "volume texture: slice 1 of 3 kept", true)) << Messages(diag);
  EXPECT_TRUE(HasMessage(diag, "1 mip level(s)", false)) << Messages(diag);
  // One byte short of level 1: an error.
  Bytes short_file = MakeDds(d);
  short_file.pop_back();
  Diagnostics d2;
  EXPECT_FALSE(img::Decode(short_file, "v.dds", d2).ok());
}

TEST(ImageDecode, Dx10Headers) {
  const img::Pixels p = Pattern(6, 5, true);
  struct Case {
    std::uint32_t dxgi;
    Bytes data;
    img::Pixels want;
  };
  const Bytes bc1 = Compress(p, squish::kDxt1), bc2 = Compress(p, squish::kDxt3);
  const std::vector<Case> cases = {
      {28, Raw(p, false), p},
      {29, Raw(p, false), p},
      {87, Raw(p, true), p},
      {88, Raw(p, true), Opaque(p)},
      {71, bc1, Decompress(bc1, 6, 5, squish::kDxt1)},
      {72, bc1, Decompress(bc1, 6, 5, squish::kDxt1)},
      {74, bc2, Decompress(bc2, 6, 5, squish::kDxt3)},
  };
  for (const Case& c : cases) {
    Dds d;
    d.width = 6;
    d.height = 5;
    d.dx10 = true;
    d.dxgi = c.dxgi;
    d.data = c.data;
    SCOPED_TRACE("DXGI " + std::to_string(c.dxgi));
    EXPECT_EQ(PixelDiff(MustDecode(MakeDds(d), "x.dds"), c.want), "");
  }
  // A cube map array through the DX10 header: element 0, face +X.
  Dds d;
  d.width = d.height = 2;
  d.dx10 = true;
  d.dxgi = 28;
  d.misc = 0x4;
  d.array = 2;
  for (int i = 0; i < 12; ++i)
    Append(d.data, Raw(Solid(2, 2, {static_cast<std::uint8_t>(i), 0, 0, 255}), false));
  Diagnostics diag;
  EXPECT_EQ(PixelDiff(MustDecode(MakeDds(d), "a.dds", &diag), Solid(2, 2, {0, 0, 0, 255})), "");
  EXPECT_TRUE(HasMessage(diag, "cube map", true)) << Messages(diag);
  EXPECT_TRUE(HasMessage(diag, "texture array: element 1 of 2 kept", true)) << Messages(diag);
  // BC7 and BC6H: a clear refusal.
  for (std::uint32_t dxgi : {98u, 95u, 2u}) {
    Dds u;
    u.width = u.height = 4;
    u.dx10 = true;
    u.dxgi = dxgi;
    u.data.assign(64, 0);
    Diagnostics ud;
    Result<img::Pixels> r = img::Decode(MakeDds(u), "u.dds", ud);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.status().code(), ErrorCode::kUnsupported);
    EXPECT_NE(r.status().message().find("unsupported DDS format DXGI " + std::to_string(dxgi)),
              std::string::npos)
        << r.status().ToString();
  }
}

// BC4/BC5 reference: the BC3 alpha block's palette (truncating division, as libsquish).
std::uint8_t Bc4Texel(const std::uint8_t* block, int i) {
  const int a0 = block[0], a1 = block[1];
  std::uint64_t bits = 0;
  for (int k = 0; k < 6; ++k) bits |= std::uint64_t{block[2 + k]} << (8 * k);
  const int idx = static_cast<int>((bits >> (3 * i)) & 7);
  if (idx == 0) return static_cast<std::uint8_t>(a0);
  if (idx == 1) return static_cast<std::uint8_t>(a1);
  if (a0 > a1) return static_cast<std::uint8_t>(((8 - idx) * a0 + (idx - 1) * a1) / 7);
  if (idx == 6) return 0;
  if (idx == 7) return 255;
  return static_cast<std::uint8_t>(((6 - idx) * a0 + (idx - 1) * a1) / 5);
}

TEST(ImageDecode, Bc4AndBc5) {
  // One 4x4 block each way: 8-value and 6-value palettes, every index.
  const Bytes b8 = {200, 40, 0x88, 0xc6, 0xfa, 0x05, 0x39, 0x77};
  const Bytes b6 = {30, 220, 0xd1, 0x58, 0x1f, 0xfa, 0xc6, 0x88};
  Dds d;
  d.width = d.height = 4;
  d.pf_flags = 0x4;
  d.fourcc = Cc("ATI1");
  d.data = b8;
  Diagnostics diag;
  const img::Pixels g = MustDecode(MakeDds(d), "g.dds", &diag);
  ASSERT_EQ(g.rgba.size(), 64u);
  for (int i = 0; i < 16; ++i) {
    const std::uint8_t v = Bc4Texel(b8.data(), i);
    EXPECT_EQ(g.rgba[4 * i], v) << i;
    EXPECT_EQ(g.rgba[4 * i + 1], v);
    EXPECT_EQ(g.rgba[4 * i + 2], v);
    EXPECT_EQ(g.rgba[4 * i + 3], 255);
  }
  EXPECT_TRUE(HasMessage(diag, "grey", false)) << Messages(diag);

  d.fourcc = Cc("ATI2");
  d.data = b8;
  Append(d.data, b6);
  const img::Pixels n = MustDecode(MakeDds(d), "n.dds");
  ASSERT_EQ(n.rgba.size(), 64u);
  for (int i = 0; i < 16; ++i) {
    EXPECT_EQ(n.rgba[4 * i], Bc4Texel(b8.data(), i)) << i;
    EXPECT_EQ(n.rgba[4 * i + 1], Bc4Texel(b6.data(), i)) << i;
    // z = sqrt(1 - x^2 - y^2): never below the middle, full for a flat normal.
    EXPECT_GE(n.rgba[4 * i + 2], 127) << i;
  }
  // A flat normal (128, 128) has z = 1.
  Dds flat = d;
  flat.data = {128, 128, 0, 0, 0, 0, 0, 0, 128, 128, 0, 0, 0, 0, 0, 0};
  const img::Pixels f = MustDecode(MakeDds(flat), "f.dds");
  EXPECT_EQ(f.rgba[2], 255);
  // Signed BC4/BC5: refused.
  d.fourcc = Cc("BC5S");
  Diagnostics sd;
  Result<img::Pixels> s = img::Decode(MakeDds(d), "s.dds", sd);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.status().code(), ErrorCode::kUnsupported);
}

TEST(ImageDecode, DdsUncompressedLayouts) {
  // L8, A8L8, R5G6B5, 24-bit RGB and A8, from their masks.
  struct Case {
    const char* name;
    std::uint32_t flags, bits;
    std::array<std::uint32_t, 4> masks;
    Bytes data;
    Bytes want;  // RGBA of the 2x1 image
  };
  const std::vector<Case> cases = {
      {"L8", 0x20000, 8, {0xff, 0, 0, 0}, {7, 250}, {7, 7, 7, 255, 250, 250, 250, 255}},
      {"A8L8",
       0x20001,
       16,
       {0xff, 0, 0, 0xff00},
       {7, 100, 250, 3},
       {7, 7, 7, 100, 250, 250, 250, 3}},
      // 0xf800 = red 31, 0x07e0 = green 63; 0x001f = blue 31; 0x8410: 16, 32, 16.
      {"R5G6B5",
       0x40,
       16,
       {0xf800, 0x7e0, 0x1f, 0},
       {0x1f, 0xf8, 0x10, 0x84},
       {255, 0, 255, 255, 132, 130, 132, 255}},
      {"R8G8B8",
       0x40,
       24,
       {0xff0000, 0xff00, 0xff, 0},
       {1, 2, 3, 4, 5, 6},
       {3, 2, 1, 255, 6, 5, 4, 255}},
      {"A8", 0x2, 8, {0, 0, 0, 0xff}, {9, 200}, {0, 0, 0, 9, 0, 0, 0, 200}},
  };
  for (const Case& c : cases) {
    Dds d;
    d.width = 2;
    d.height = 1;
    d.pf_flags = c.flags;
    d.bits = c.bits;
    d.masks = c.masks;
    d.data = c.data;
    img::Pixels want = Blank(2, 1);
    want.rgba = c.want;
    SCOPED_TRACE(c.name);
    EXPECT_EQ(PixelDiff(MustDecode(MakeDds(d), "u.dds"), want), "");
  }
}

TEST(ImageDecode, PremultipliedDxt2IsDividedOut) {
  img::Pixels p = Solid(4, 4, {100, 50, 0, 128});
  for (std::size_t i = 0; i < p.rgba.size(); i += 4)  // premultiplied: 100 * 128 / 255 = 50
    p.rgba[i] = 50, p.rgba[i + 1] = 25;
  Dds d = Bc(p, "DXT2", squish::kDxt3);
  Diagnostics diag;
  const img::Pixels got = MustDecode(MakeDds(d), "p.dds", &diag);
  const img::Pixels blocks = Decompress(d.data, 4, 4, squish::kDxt3);
  for (std::size_t i = 0; i < got.rgba.size(); i += 4) {
    const unsigned a = blocks.rgba[i + 3];
    ASSERT_GT(a, 0u);
    EXPECT_EQ(got.rgba[i], std::min(255u, (blocks.rgba[i] * 255u + a / 2) / a));
    EXPECT_EQ(got.rgba[i + 3], a);
  }
  EXPECT_TRUE(HasMessage(diag, "premultiplied alpha divided out", true)) << Messages(diag);
}

TEST(ImageDecode, MaxPixelsIsALimit) {
  const Bytes tga = MakeTga(Pattern(16, 16, false), {});
  Diagnostics diag;
  Result<img::Pixels> small = img::Decode(tga, "a.tga", diag, 255);
  ASSERT_FALSE(small.ok());
  EXPECT_NE(small.status().message().find("larger than the limit of 255 pixels"), std::string::npos)
      << small.status().ToString();
  EXPECT_TRUE(img::Decode(tga, "a.tga", diag, 256).ok());
}

// ---- PNG and JPEG: byte for byte ----

TEST(ImageWeb, PngAndJpegPassThroughUnchanged) {
  const img::Pixels p = Pattern(21, 10, true);
  for (const auto& [bytes, name, mime, alpha] :
       {std::tuple{StbPng(p), "a.png", "image/png", true},
        // stb_image_write writes 4 channels as RGBA whatever the alpha: the header decides.
        std::tuple{StbPng(Opaque(p)), "b.png", "image/png", true},
        std::tuple{*img::EncodePng(Opaque(p)), "rgb.png", "image/png", false},
        std::tuple{StbJpeg(p), "c.jpg", "image/jpeg", false},
        std::tuple{StbJpeg(p), "renamed.png", "image/jpeg", false}}) {
    SCOPED_TRACE(name);
    Diagnostics diag;
    Result<img::WebImage> w = img::ToWebImage(bytes, name, diag);
    ASSERT_TRUE(w.ok()) << w.status().ToString();
    EXPECT_EQ(testing::FirstDifference(w->bytes, bytes), "");
    EXPECT_EQ(w->mime_type, mime);
    EXPECT_EQ(w->width, 21u);
    EXPECT_EQ(w->height, 10u);
    EXPECT_FALSE(w->converted);
    EXPECT_EQ(w->has_alpha, alpha);
    EXPECT_TRUE(diag.empty()) << Messages(diag);
  }
}

TEST(ImageWeb, DecodedPngAndJpegMatchStb) {
  const img::Pixels p = Pattern(21, 10, true);
  EXPECT_EQ(PixelDiff(MustDecode(StbPng(p), "a.png"), p), "");
  const Bytes jpg = StbJpeg(p);
  EXPECT_EQ(PixelDiff(MustDecode(jpg, "a.jpg"), StbDecode(jpg)), "");
}

TEST(ImageWeb, BrokenPngAndJpegAreRefused) {
  const Bytes png = StbPng(Pattern(5, 5, false));
  Bytes bad_crc = png;
  bad_crc[20] ^= 1;  // inside IHDR
  Diagnostics diag;
  Result<img::WebImage> r = img::ToWebImage(bad_crc, "a.png", diag);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("CRC"), std::string::npos) << r.status().ToString();
  // Apple's CgBI variant.
  Bytes cgbi(png.begin(), png.begin() + 8);
  PngChunk(cgbi, "CgBI", {0x50, 0, 0x20, 2});
  cgbi.insert(cgbi.end(), png.begin() + 8, png.end());
  r = img::ToWebImage(cgbi, "a.png", diag);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), ErrorCode::kUnsupported);
  // An arithmetic-coded JPEG frame (SOF9).
  Bytes jpg = StbJpeg(Pattern(5, 5, false));
  for (std::size_t i = 2; i + 1 < jpg.size(); ++i)
    if (jpg[i] == 0xff && jpg[i + 1] == 0xc0) {
      jpg[i + 1] = 0xc9;
      break;
    }
  r = img::ToWebImage(jpg, "a.jpg", diag);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), ErrorCode::kUnsupported);
  EXPECT_NE(r.status().message().find("0xffc9"), std::string::npos) << r.status().ToString();
}

// Found by fuzz_image: Huffman code counts adding up to more than 256 made Debian's
// stb_image 2.27 write past its tables (UBSan: index 257 out of bounds in stbi__build_huffman).
TEST(ImageWeb, JpegHuffmanTableOfMoreThan256Codes) {
  Bytes jpg = StbJpeg(Pattern(8, 8, false));
  bool patched = false;
  for (std::size_t i = 2; i + 21 < jpg.size() && !patched; ++i)
    if (jpg[i] == 0xff && jpg[i + 1] == 0xc4) {
      for (std::size_t k = 0; k < 16; ++k) jpg[i + 5 + k] = 17;  // 272 codes
      patched = true;
    }
  ASSERT_TRUE(patched);
  for (const char* name : {"h.jpg", "h.png"}) {
    Diagnostics diag;
    Result<img::Pixels> r = img::Decode(jpg, name, diag);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.status().message().find("272 codes (at most 256)"), std::string::npos)
        << r.status().ToString();
    EXPECT_FALSE(img::ToWebImage(jpg, name, diag).ok());
  }
}

TEST(ImageWeb, OtherTypesBecomePng) {
  const img::Pixels p = Pattern(13, 7, true);
  TgaOptions o;
  o.bits = 32;
  for (const auto& [bytes, name, alpha] :
       {std::tuple{MakeTga(p, o), "a.tga", true},
        std::tuple{MakeBmp(Opaque(p), 24, false), "b.bmp", false},
        std::tuple{MakeDds(Rgba8(p)), "c.dds", true}}) {
    SCOPED_TRACE(name);
    Diagnostics diag;
    Result<img::WebImage> w = img::ToWebImage(bytes, name, diag);
    ASSERT_TRUE(w.ok()) << w.status().ToString();
    EXPECT_EQ(w->mime_type, "image/png");
    EXPECT_TRUE(w->converted);
    EXPECT_EQ(w->has_alpha, alpha);
    EXPECT_EQ(w->width, 13u);
    EXPECT_EQ(w->height, 7u);
    EXPECT_EQ(PixelDiff(StbDecode(w->bytes), alpha ? p : Opaque(p)), "");
  }
}

// ---- EncodePng ----

TEST(ImagePng, RoundTripRgbWhenOpaque) {
  for (bool alpha : {false, true})
    for (auto [w, h] : {std::pair{1u, 1u}, std::pair{13u, 7u}, std::pair{64u, 3u}}) {
      const img::Pixels p = Pattern(w, h, alpha);
      Result<Bytes> png = img::EncodePng(p);
      ASSERT_TRUE(png.ok()) << png.status().ToString();
      ASSERT_GT(png->size(), 33u);
      EXPECT_EQ((*png)[25], alpha ? 6 : 2) << "IHDR colour type";  // RGBA or RGB
      EXPECT_EQ((*png)[24], 8) << "bit depth";
      EXPECT_EQ(PixelDiff(MustDecode(*png, "r.png"), p), "");
      EXPECT_EQ(PixelDiff(StbDecode(*png), p), "") << "Debian's stb_image";
      // No colour-space chunk: glTF fixes the colour space by the texture's role.
      const std::string text(png->begin(), png->end());
      for (const char* chunk : {"sRGB", "gAMA", "cHRM", "iCCP"})
        EXPECT_EQ(text.find(chunk), std::string::npos) << chunk;
    }
}

TEST(ImagePng, RefusesBadInput) {
  EXPECT_EQ(img::EncodePng({}).status().code(), ErrorCode::kInvalidInput);
  img::Pixels p = Pattern(3, 3, false);
  p.rgba.pop_back();
  Result<Bytes> r = img::EncodePng(p);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("35 bytes"), std::string::npos) << r.status().ToString();
}

// ---- robustness ----

// An error with a message, or pixels of the size announced.
void ExpectClean(const Bytes& bytes, const std::string& name, const std::string& what) {
  Diagnostics diag;
  Result<img::Pixels> p = img::Decode(bytes, name, diag);
  if (!p.ok()) {
    EXPECT_FALSE(p.status().message().empty()) << what;
    EXPECT_TRUE(p.status().code() == ErrorCode::kInvalidInput ||
                p.status().code() == ErrorCode::kUnsupported)
        << what << ": " << p.status().ToString();
  } else {
    EXPECT_EQ(p->rgba.size(), std::size_t{p->width} * p->height * 4) << what;
    EXPECT_LE(std::uint64_t{p->width} * p->height, std::uint64_t{1} << 26) << what;
  }
  Diagnostics wdiag;
  Result<img::WebImage> w = img::ToWebImage(bytes, name, wdiag);
  if (!w.ok()) {
    EXPECT_FALSE(w.status().message().empty()) << what;
  }
}

TEST(ImageRobustness, EveryPrefixIsAnError) {
  for (const Fixture& f : Fixtures()) {
    Diagnostics whole;
    ASSERT_TRUE(img::Decode(f.bytes, f.name, whole).ok()) << f.name;
    for (std::size_t n = 0; n < f.bytes.size(); ++n) {
      const Bytes prefix(f.bytes.begin(), f.bytes.begin() + static_cast<std::ptrdiff_t>(n));
      Diagnostics diag;
      Result<img::Pixels> p = img::Decode(prefix, f.name, diag);
      ASSERT_FALSE(p.ok()) << f.name << " prefix of " << n << " of " << f.bytes.size() << " bytes";
      EXPECT_FALSE(p.status().message().empty()) << f.name << " " << n;
      Result<img::WebImage> w = img::ToWebImage(prefix, f.name, diag);
      ASSERT_FALSE(w.ok()) << f.name << " prefix of " << n;
      EXPECT_FALSE(w.status().message().empty());
    }
  }
}

TEST(ImageRobustness, CorruptedHeaderBytes) {
  for (const Fixture& f : Fixtures()) {
    const std::size_t head = std::min<std::size_t>(f.bytes.size(), 160);
    for (std::size_t i = 0; i < head; ++i)
      for (int k = 0; k < 4; ++k) {
        Bytes b = f.bytes;
        b[i] = k == 0   ? 0x00
               : k == 1 ? 0xff
               : k == 2 ? b[i] ^ 0x80
                        : static_cast<std::uint8_t>(b[i] + 1);
        ExpectClean(b, f.name,
                    f.name + " byte " + std::to_string(i) + " variant " + std::to_string(k));
      }
  }
}

TEST(ImageRobustness, CorruptedHeaderFields) {
  const std::vector<std::uint32_t> values = {0,          1,      3,       4,           0x7fffffff,
                                             0xffffffff, 100000, 0x10000, 0x80000000u, 0xfffffff0};
  for (const Fixture& f : Fixtures()) {
    std::vector<std::pair<std::size_t, int>> fields;  // (offset, width in bytes)
    if (f.name.ends_with(".dds")) {
      for (std::size_t at : {4, 8, 12, 16, 20, 24, 28, 76, 80, 84, 88, 92, 96, 100, 104, 108, 112})
        fields.push_back({at, 4});
      if (f.name.starts_with("dx10"))
        for (std::size_t at : {128, 132, 136, 140, 144}) fields.push_back({at, 4});
    } else if (f.name.ends_with(".tga")) {
      for (std::size_t at : {3, 5, 8, 10, 12, 14}) fields.push_back({at, 2});
    } else if (f.name.ends_with(".bmp")) {
      for (std::size_t at : {2, 10, 14, 18, 22, 30, 34}) fields.push_back({at, 4});
      for (std::size_t at : {26, 28}) fields.push_back({at, 2});
    }
    for (auto [at, width] : fields)
      for (std::uint32_t v : values) {
        Bytes b = f.bytes;
        if (width == 4)
          Put32(b, at, v);
        else
          Put16(b, at, v & 0xffff);
        ExpectClean(b, f.name,
                    f.name + " field at " + std::to_string(at) + " = " + std::to_string(v));
      }
    // Data cut short: an error.
    if (f.bytes.size() > 1) {
      Bytes cut = f.bytes;
      cut.pop_back();
      Diagnostics diag;
      EXPECT_FALSE(img::Decode(cut, f.name, diag).ok()) << f.name;
    }
  }
}

TEST(ImageRobustness, DdsHugeOrZeroFieldsAreErrors) {
  const Bytes good = MakeDds(Bc(Pattern(8, 8, true), "DXT1", squish::kDxt1));
  struct Case {
    std::size_t at;
    std::uint32_t value;
    const char* says;
  };
  for (const Case& c : {Case{12, 0, "empty"}, Case{16, 0, "empty"}, Case{16, 10000000, "limit"},
                        Case{12, 0xffffffff, "longer than"}, Case{28, 5, "mip count 5"},
                        Case{28, 0xffffffff, "mip count"}, Case{4, 100, "header size"},
                        Case{76, 0, "pixel format size"}, Case{84, Cc("DXT9"), "'DXT9'"},
                        Case{84, 113, "code 113"}}) {
    Bytes b = good;
    Put32(b, c.at, c.value);
    Diagnostics diag;
    Result<img::Pixels> r = img::Decode(b, "h.dds", diag);
    ASSERT_FALSE(r.ok()) << c.at << " = " << c.value;
    EXPECT_NE(r.status().message().find(c.says), std::string::npos) << r.status().ToString();
    EXPECT_TRUE(r.status().location().starts_with("offset 0x")) << r.status().ToString();
  }
  // The pitch field is not trusted: a wrong one changes nothing.
  Bytes b = good;
  Put32(b, 20, 0xffffffff);
  Diagnostics diag;
  EXPECT_TRUE(img::Decode(b, "p.dds", diag).ok());
}

// Headers that claim 100000x100000 pixels (TGA: 65535x65535, JPEG: 65535x65535) over a few
// bytes: refused before anything of that size is allocated.
TEST(ImageRobustness, HugeHeadersAllocateNothing) {
  std::vector<std::pair<std::string, Bytes>> cases;
  {
    Dds d;
    d.width = d.height = 100000;
    d.pf_flags = 0x4;
    d.fourcc = Cc("DXT1");
    d.data.assign(64, 0);
    cases.push_back({"huge.dds", MakeDds(d)});
    Dds r = Rgba8(Pattern(2, 2, true));
    r.width = r.height = 100000;
    cases.push_back({"huge_rgba.dds", MakeDds(r)});
  }
  {
    Bytes b = MakeBmp(Pattern(2, 2, false), 24, false);
    Put32(b, 18, 100000);
    Put32(b, 22, 100000);
    cases.push_back({"huge.bmp", b});
  }
  {
    Bytes b = MakeTga(Pattern(2, 2, false), {});
    Put16(b, 12, 0xffff);
    Put16(b, 14, 0xffff);
    cases.push_back({"huge.tga", b});
  }
  {
    Bytes b = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    Bytes ihdr(13, 0);
    PutBe32(ihdr, 0, 100000);
    PutBe32(ihdr, 4, 100000);
    ihdr[8] = 8;
    ihdr[9] = 6;
    PngChunk(b, "IHDR", ihdr);
    PngChunk(b, "IDAT", {0x78, 0x9c, 0x03, 0x00, 0x00, 0x00, 0x00, 0x01});
    PngChunk(b, "IEND", {});
    cases.push_back({"huge.png", b});
  }
  {
    // SOI, SOF0 65535x65535 with 3 components, SOS, two bytes of scan, EOI.
    Bytes b = {0xff, 0xd8, 0xff, 0xc0, 0, 17,   8,    0xff, 0xff, 0xff, 0xff, 3,    1,
               0x11, 0,    2,    0x11, 0, 3,    0x11, 0,    0xff, 0xda, 0,    12,   3,
               1,    0,    2,    0x11, 3, 0x11, 0,    63,   0,    0x12, 0x34, 0xff, 0xd9};
    cases.push_back({"huge.jpg", b});
  }
  for (const auto& [name, bytes] : cases) {
    Diagnostics diag;
    g_largest = 0;
    g_tracking = true;
    Result<img::Pixels> r = img::Decode(bytes, name, diag);
    g_tracking = false;
    ASSERT_FALSE(r.ok()) << name;
    EXPECT_NE(r.status().message().find("limit"), std::string::npos)
        << name << ": " << r.status().ToString();
    EXPECT_LT(g_largest.load(), std::size_t{1} << 20) << name;
  }
#ifdef MESHPRESS_TEST_ASAN
  EXPECT_EQ(kHooksInstalled, 1);
#endif
  // The tracker sees a real decode's allocations.
  const Bytes tga = MakeTga(Pattern(64, 64, false), {});
  Diagnostics diag;
  g_largest = 0;
  g_tracking = true;
  const bool decoded = img::Decode(tga, "t.tga", diag).ok();
  g_tracking = false;
  EXPECT_TRUE(decoded);
  EXPECT_GE(g_largest.load(), std::size_t{64 * 64 * 4});
}

// ---- the corpus ----

bool IsImage(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".tga" || ext == ".dds" ||
         ext == ".bmp";
}

// An uncompressed 24/32-bit TGA's pixels read here, by the header's origin bit.
img::Pixels RawTga(const Bytes& b) {
  const std::uint32_t w = b[12] | b[13] << 8, h = b[14] | b[15] << 8, n = b[16] / 8u;
  const bool top = (b[17] & 0x20) != 0;
  std::size_t pos = 18 + b[0];
  img::Pixels p = Blank(w, h);
  for (std::uint32_t r = 0; r < h; ++r)
    for (std::uint32_t x = 0; x < w; ++x, pos += n) {
      std::uint8_t* q = At(p, x, top ? r : h - 1 - r);
      q[0] = b[pos + 2];
      q[1] = b[pos + 1];
      q[2] = b[pos];
      q[3] = n == 4 ? b[pos + 3] : 255;
    }
  return p;
}

TEST(ImageCorpus, EveryOgreMediaImagePublishes) {
  const fs::path root = testing::CorpusDir() / "ogre-media";
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file() && IsImage(e.path())) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  ASSERT_FALSE(files.empty()) << "no images under " << root;
  std::map<std::string, int> by_type;
  std::printf("%-60s %-5s %-10s %-9s %-5s %9s %9s  %s\n", "file", "type", "size", "output", "alpha",
              "in", "out", "notes and warnings");
  for (const fs::path& path : files) {
    const std::string rel = fs::relative(path, root).string();
    SCOPED_TRACE(rel);
    const Bytes bytes = testing::ReadBytes(path);
    const img::ImageType type = img::Sniff(bytes, path.filename().string());
    ++by_type[img::TypeName(type)];
    Diagnostics diag;
    Result<img::WebImage> w = img::ToWebImage(bytes, path.filename().string(), diag);
    ASSERT_TRUE(w.ok()) << w.status().ToString();
    std::string notes;
    for (const Warning& m : diag.warnings())
      notes += (m.loss ? "[warn] " : "[note] ") + m.message + " ";
    std::printf("%-60s %-5s %-10s %-9s %-5s %9zu %9zu  %s\n", rel.c_str(), img::TypeName(type),
                (std::to_string(w->width) + "x" + std::to_string(w->height)).c_str(),
                w->converted ? "PNG" : "unchanged", w->has_alpha ? "yes" : "no", bytes.size(),
                w->bytes.size(), notes.c_str());

    int sw = 0, sh = 0, sn = 0;
    ASSERT_EQ(
        stbi_info_from_memory(w->bytes.data(), static_cast<int>(w->bytes.size()), &sw, &sh, &sn),
        1);
    EXPECT_EQ(std::uint32_t(sw), w->width);
    EXPECT_EQ(std::uint32_t(sh), w->height);
    if (!w->converted) {
      EXPECT_EQ(testing::FirstDifference(w->bytes, bytes), "");
      continue;
    }
    Diagnostics ddiag;
    const img::Pixels ours = MustDecode(bytes, path.filename().string(), &ddiag);
    EXPECT_EQ(PixelDiff(StbDecode(w->bytes), ours), "") << "the PNG written holds our pixels";
    if (type == img::ImageType::kTga) {
      EXPECT_EQ(PixelDiff(ours, StbDecode(bytes)), "") << "Debian's stb_image";
      if (bytes[2] == 2 && (bytes[16] == 24 || bytes[16] == 32)) {
        EXPECT_EQ(PixelDiff(ours, RawTga(bytes)), "") << "rows read by the origin bit";
      }
    }
    if (type == img::ImageType::kDds) {
      const std::uint32_t fourcc = Le32(bytes, 84);
      const int flags = fourcc == Cc("DXT1")   ? squish::kDxt1
                        : fourcc == Cc("DXT3") ? squish::kDxt3
                        : fourcc == Cc("DXT5") ? squish::kDxt5
                                               : 0;
      if (flags != 0) {
        const Bytes blocks(bytes.begin() + 128, bytes.end());
        EXPECT_EQ(PixelDiff(ours, Decompress(blocks, Le32(bytes, 16), Le32(bytes, 12), flags)), "")
            << "libsquish on the level-0 blocks";
      }
    }
  }
  for (const auto& [type, count] : by_type) std::printf("%s: %d\n", type.c_str(), count);
}

}  // namespace
}  // namespace meshpress
