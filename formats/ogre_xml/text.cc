// SPDX-License-Identifier: GPL-3.0-or-later
// Number formatting and parsing of the XML plug-in.
#include "formats/ogre_xml/text.h"

#include <fast_float/fast_float.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace meshpress::formats::ogre_xml {
namespace {

bool IsBlank(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

std::string_view Trim(std::string_view s) {
  while (!s.empty() && IsBlank(s.front())) s.remove_prefix(1);
  while (!s.empty() && IsBlank(s.back())) s.remove_suffix(1);
  return s;
}

template <typename Bits>
bool ParseBits(std::string_view s, Bits& out) {
  if (!s.starts_with("bits:")) return false;
  s.remove_prefix(5);
  if (s.empty() || s.size() > 2 * sizeof(Bits)) return false;
  auto r = std::from_chars(s.data(), s.data() + s.size(), out, 16);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

template <typename T>
bool ParseReal(std::string_view s, T& v) {
  s = Trim(s);
  if (s.empty()) return false;
  if (s[0] == 'b') {
    using Bits = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;
    Bits bits;
    if (!ParseBits(s, bits)) return false;
    v = std::bit_cast<T>(bits);
    return true;
  }
  const char* begin = s.data();
  if (*begin == '+') ++begin;  // strtod accepts it, fast_float does not
  auto r = fast_float::from_chars(begin, s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size() && std::isfinite(v);
}

}  // namespace

std::size_t FormatFloat(char* buf, float v) {
  if (!std::isfinite(v))
    return static_cast<std::size_t>(
        std::snprintf(buf, 32, "bits:%08x", std::bit_cast<std::uint32_t>(v)));
  return static_cast<std::size_t>(std::to_chars(buf, buf + 32, v).ptr - buf);
}

std::size_t FormatDouble(char* buf, double v) {
  if (!std::isfinite(v))
    return static_cast<std::size_t>(std::snprintf(
        buf, 32, "bits:%016llx", static_cast<unsigned long long>(std::bit_cast<std::uint64_t>(v))));
  return static_cast<std::size_t>(std::to_chars(buf, buf + 32, v).ptr - buf);
}

std::size_t FormatUInt(char* buf, std::uint64_t v) {
  return static_cast<std::size_t>(std::to_chars(buf, buf + 24, v).ptr - buf);
}

bool ParseFloat(std::string_view s, float& v) { return ParseReal(s, v); }
bool ParseDouble(std::string_view s, double& v) { return ParseReal(s, v); }

bool ParseUInt(std::string_view s, std::uint64_t max, std::uint64_t& v) {
  s = Trim(s);
  if (s.starts_with('+')) s.remove_prefix(1);
  int base = 10;
  if (s.size() > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) {
    base = 16;
    s.remove_prefix(2);
  } else if (s.size() > 1 && s[0] == '0') {
    base = 8;
    s.remove_prefix(1);
  }
  if (s.empty()) return false;
  auto r = std::from_chars(s.data(), s.data() + s.size(), v, base);
  return r.ec == std::errc() && r.ptr == s.data() + s.size() && v <= max;
}

bool ParseInt(std::string_view s, std::int64_t& v) {
  s = Trim(s);
  bool negative = s.starts_with('-');
  if (negative || s.starts_with('+')) s.remove_prefix(1);
  std::uint64_t u = 0;
  if (!ParseUInt(s, negative ? (1ull << 63) : (1ull << 63) - 1, u)) return false;
  v = negative ? static_cast<std::int64_t>(0 - u) : static_cast<std::int64_t>(u);
  return true;
}

bool ParseBool(std::string_view s, bool& v) {
  s = Trim(s);
  auto starts = [&](std::string_view word) {
    if (s.size() < word.size()) return false;
    for (std::size_t i = 0; i < word.size(); ++i)
      if (std::tolower(static_cast<unsigned char>(s[i])) != word[i]) return false;
    return true;
  };
  if (starts("true") || starts("yes") || starts("1") || starts("on")) {
    v = true;
    return true;
  }
  if (starts("false") || starts("no") || starts("0") || starts("off")) {
    v = false;
    return true;
  }
  return false;
}

std::string_view NextToken(std::string_view& s) {
  std::size_t i = 0;
  while (i < s.size() && IsBlank(s[i])) ++i;
  std::size_t j = i;
  while (j < s.size() && !IsBlank(s[j])) ++j;
  std::string_view token = s.substr(i, j - i);
  s.remove_prefix(j);
  return token;
}

std::string ToHex(const std::uint8_t* p, std::size_t n) {
  static const char kDigits[] = "0123456789abcdef";
  std::string out(2 * n, '0');
  for (std::size_t i = 0; i < n; ++i) {
    out[2 * i] = kDigits[p[i] >> 4];
    out[2 * i + 1] = kDigits[p[i] & 15];
  }
  return out;
}

bool FromHex(std::string_view s, std::string& out) {
  s = Trim(s);
  out.clear();
  auto digit = [](char c) -> int {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
  };
  std::string_view rest = s;
  for (std::string_view tok = NextToken(rest); !tok.empty(); tok = NextToken(rest)) {
    if (tok.size() % 2) return false;
    for (std::size_t i = 0; i < tok.size(); i += 2) {
      int hi = digit(tok[i]), lo = digit(tok[i + 1]);
      if (hi < 0 || lo < 0) return false;
      out.push_back(static_cast<char>(hi * 16 + lo));
    }
  }
  return true;
}

}  // namespace meshpress::formats::ogre_xml
