// SPDX-License-Identifier: GPL-3.0-or-later
// Number <-> text for the XML plug-in: shortest round-trip floats (std::to_chars), exact
// parsing (fast_float), and the "bits:" form for values that have no decimal text.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace meshpress::formats::ogre_xml {

// Write into `buf` (at least 32 bytes) and return the length: the shortest decimal text that
// parses back to `v` both as a float and the way Ogre parses it ((float)strtod: a double,
// rounded to float), else (0x15ae43fd and 0x95ae43fd only) `v` with 9 significant digits;
// non-finite values as "bits:XXXXXXXX" (hex of the bit pattern).
std::size_t FormatFloat(char* buf, float v);
std::size_t FormatDouble(char* buf, double v);
std::size_t FormatUInt(char* buf, std::uint64_t v);

// The same, appended to anything with append(const char*, const char*): std::string or the
// writer's byte buffer.
template <typename Out>
void AppendFloat(Out& out, float v) {
  char buf[40];
  out.append(buf, buf + FormatFloat(buf, v));
}
template <typename Out>
void AppendDouble(Out& out, double v) {
  char buf[40];
  out.append(buf, buf + FormatDouble(buf, v));
}
template <typename Out>
void AppendUInt(Out& out, std::uint64_t v) {
  char buf[24];
  out.append(buf, buf + FormatUInt(buf, v));
}

// Parse the whole of `s` (leading/trailing blanks allowed). Plain "nan"/"inf" are refused: a
// non-finite value is accepted only in the "bits:" form.
bool ParseFloat(std::string_view s, float& v);
bool ParseDouble(std::string_view s, double& v);
// Numbers as OgreXMLConverter 1.12 reads them (StringConverter: strtod then a cast to float,
// strtoul base 0): white space skipped, then the longest prefix that is a number; hex floats,
// inf and nan as strtod takes them; overflow to inf, underflow to 0. Returns the characters
// used, 0 when `s` does not start with a number (`v` is then untouched; Ogre reads 0).
// Integers saturate at 2^62 in magnitude; the caller checks the range.
std::size_t ParseOgreFloat(std::string_view s, float& v);
std::size_t ParseOgreInt(std::string_view s, std::int64_t& v);
// Integers as Ogre reads them (strtoul base 0): decimal, 0x hex, leading-0 octal; whole
// string, no sign for unsigned, range checked.
bool ParseUInt(std::string_view s, std::uint64_t max, std::uint64_t& v);
bool ParseInt(std::string_view s, std::int64_t& v);
// Ogre's booleans: true/yes/1/on and false/no/0/off, case-insensitive, by prefix.
bool ParseBool(std::string_view s, bool& v);

// Splits off the next blank-separated token of `s` (advancing it); empty when none is left.
std::string_view NextToken(std::string_view& s);

std::string ToHex(const std::uint8_t* p, std::size_t n);
bool FromHex(std::string_view s, std::string& out);

}  // namespace meshpress::formats::ogre_xml
