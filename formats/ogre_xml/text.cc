// SPDX-License-Identifier: GPL-3.0-or-later
// Number formatting and parsing of the XML plug-in.
#include "formats/ogre_xml/text.h"

#include <fast_float/fast_float.h>

#include <algorithm>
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

// What Ogre reads from text we printed: a double parse rounded to float.
float OgreParsedFloat(const char* begin, const char* end) {
  double d = 0;
  fast_float::from_chars(begin, end, d);
  return static_cast<float>(d);
}

// isspace in the C locale, what strtod and strtol skip.
bool IsCSpace(char c) { return c == ' ' || (c >= '\t' && c <= '\r'); }

int DigitValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'z') return c - 'a' + 10;
  if (c >= 'A' && c <= 'Z') return c - 'A' + 10;
  return 99;
}

}  // namespace

std::size_t FormatFloat(char* buf, float v) {
  if (!std::isfinite(v))
    return static_cast<std::size_t>(
        std::snprintf(buf, 32, "bits:%08x", std::bit_cast<std::uint32_t>(v)));
  // The shortest text is exact through a float parse; Ogre parses as double and rounds that
  // to float, which differs for 0x15ae43fd and 0x95ae43fd (ogre-skeleton-format.md 4.6). Nine
  // significant digits are within 0.1 ulp of the float, so both parses give it back.
  // Integers below 2^24 print as their exact digits, which every parse gives back: not checked.
  char* end = std::to_chars(buf, buf + 32, v).ptr;
  if ((std::fabs(v) < 16777216.0f && v == std::trunc(v)) ||
      std::bit_cast<std::uint32_t>(OgreParsedFloat(buf, end)) == std::bit_cast<std::uint32_t>(v))
    return static_cast<std::size_t>(end - buf);
  return static_cast<std::size_t>(
      std::to_chars(buf, buf + 32, v, std::chars_format::general, 9).ptr - buf);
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

std::size_t ParseOgreFloat(std::string_view s, float& v) {
  const char* const begin = s.data();
  const char* const end = begin + s.size();
  const char* p = begin;
  while (p != end && IsCSpace(*p)) ++p;
  bool negative = false;
  if (p != end && (*p == '+' || *p == '-')) negative = *p++ == '-';
  double d = 0;
  const char* used = nullptr;
  const bool hex = end - p > 2 && p[0] == '0' && (p[1] == 'x' || p[1] == 'X') &&
                   (DigitValue(p[2]) < 16 || (p[2] == '.' && end - p > 3 && DigitValue(p[3]) < 16));
  if (hex) {
    auto r = std::from_chars(p + 2, end, d, std::chars_format::hex);
    if (r.ec == std::errc::result_out_of_range) {
      // strtod's overflow and underflow: decide by the sign of the binary exponent.
      const char* e = p + 2;
      while (e != r.ptr && *e != 'p' && *e != 'P') ++e;
      d = (e != r.ptr && e + 1 != r.ptr && e[1] == '-') ? 0.0 : HUGE_VAL;
    }
    used = r.ptr;
  } else {
    auto r = fast_float::from_chars(p, end, d);  // also inf, infinity, nan, nan(...)
    if (r.ec == std::errc()) used = r.ptr;
  }
  if (used == nullptr || used == p) return 0;
  v = static_cast<float>(negative ? -d : d);
  return static_cast<std::size_t>(used - begin);
}

std::size_t ParseOgreInt(std::string_view s, std::int64_t& v) {
  const char* const begin = s.data();
  const char* const end = begin + s.size();
  const char* p = begin;
  while (p != end && IsCSpace(*p)) ++p;
  bool negative = false;
  if (p != end && (*p == '+' || *p == '-')) negative = *p++ == '-';
  int base = 10;
  if (end - p > 2 && p[0] == '0' && (p[1] == 'x' || p[1] == 'X') && DigitValue(p[2]) < 16) {
    base = 16;
    p += 2;
  } else if (p != end && *p == '0') {
    base = 8;
  }
  const char* digits = p;
  std::uint64_t u = 0;
  constexpr std::uint64_t kMax = std::uint64_t{1} << 62;  // saturates: callers check ranges
  while (p != end && DigitValue(*p) < base) {
    u = std::min(kMax,
                 u * static_cast<std::uint64_t>(base) + static_cast<std::uint64_t>(DigitValue(*p)));
    ++p;
  }
  if (p == digits) return 0;
  v = negative ? -static_cast<std::int64_t>(u) : static_cast<std::int64_t>(u);
  return static_cast<std::size_t>(p - begin);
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
