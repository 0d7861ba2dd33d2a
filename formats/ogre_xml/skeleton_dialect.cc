// SPDX-License-Identifier: GPL-3.0-or-later
// Ogre's float rotation recipes and the printed forms shared by the .skeleton.xml plug-in.
#include "formats/ogre_xml/skeleton_dialect.h"

#include <cmath>
#include <numbers>

namespace meshpress::formats::ogre_xml {
namespace {

// Length of the strict UTF-8 sequence at p[0..n) that is XML 1.0 text, or 0.
std::size_t XmlCharLength(const unsigned char* p, std::size_t n) {
  const unsigned char c = p[0];
  if (c < 0x80) return (c >= 0x20 || c == '\t' || c == '\n' || c == '\r') ? 1 : 0;
  auto cont = [&](std::size_t i, unsigned char lo = 0x80, unsigned char hi = 0xBF) {
    return i < n && p[i] >= lo && p[i] <= hi;
  };
  if (c >= 0xC2 && c <= 0xDF) return cont(1) ? 2 : 0;
  if (c == 0xE0) return cont(1, 0xA0) && cont(2) ? 3 : 0;
  if (c == 0xED) return cont(1, 0x80, 0x9F) && cont(2) ? 3 : 0;  // no surrogates
  if (c == 0xEF) {
    if (!cont(1) || !cont(2)) return 0;
    return (p[1] == 0xBF && p[2] >= 0xBE) ? 0 : 3;  // U+FFFE, U+FFFF
  }
  if (c >= 0xE1 && c <= 0xEE) return cont(1) && cont(2) ? 3 : 0;
  if (c == 0xF0) return cont(1, 0x90) && cont(2) && cont(3) ? 4 : 0;
  if (c >= 0xF1 && c <= 0xF3) return cont(1) && cont(2) && cont(3) ? 4 : 0;
  if (c == 0xF4) return cont(1, 0x80, 0x8F) && cont(2) && cont(3) ? 4 : 0;
  return 0;
}

}  // namespace

model::Quat OgreNormalised(const model::Quat& q) {
  const float x = q[0], y = q[1], z = q[2], w = q[3];
  const float len = w * w + x * x + y * y + z * z;
  const float f = 1.0f / std::sqrt(len);
  return {f * x, f * y, f * z, f * w};
}

model::Quat OgreFromAngleAxis(float angle, float x, float y, float z) {
  const float half = 0.5f * angle;
  const float s = std::sin(half);
  return {s * x, s * y, s * z, std::cos(half)};
}

AngleAxis OurAngleAxis(const model::Quat& q) {
  const double x = q[0], y = q[1], z = q[2], w = q[3];
  const double n = std::sqrt(x * x + y * y + z * z);
  AngleAxis out;
  if (n > 0) {
    out.angle = static_cast<float>(2 * std::atan2(n, w));
    out.axis = {static_cast<float>(x / n), static_cast<float>(y / n), static_cast<float>(z / n)};
  } else {
    // 2 pi keeps the sign of w = -1 (Ogre's writer prints 0 and turns it into +1).
    out.angle = w < 0 ? static_cast<float>(2 * std::numbers::pi) : 0.0f;
    out.axis = {1, 0, 0};
  }
  return out;
}

std::string PrintedName(const std::string& raw) {
  const std::string name = model::OgreName(raw);
  const auto* p = reinterpret_cast<const unsigned char*>(name.data());
  const std::size_t n = name.size();
  std::string out;
  out.reserve(n);
  for (std::size_t i = 0; i < n;) {
    if (std::size_t len = XmlCharLength(p + i, n - i)) {
      out.append(name, i, len);
      i += len;
      continue;
    }
    static const char kHex[] = "0123456789abcdef";
    out += "\\x";
    out += kHex[p[i] >> 4];
    out += kHex[p[i] & 15];
    ++i;
  }
  return out;
}

const char* BlendModeWord(std::optional<std::uint16_t> raw) {
  return raw && *raw == 1 ? "cumulative" : "average";
}

}  // namespace meshpress::formats::ogre_xml
