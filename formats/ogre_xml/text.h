// SPDX-License-Identifier: GPL-3.0-or-later
// Number <-> text for the XML plug-in: shortest round-trip floats (std::to_chars), exact
// parsing (fast_float), and the "bits:" form for values that have no decimal text.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace meshpress::formats::ogre_xml {

// Appends the shortest decimal text that parses back to `v`; non-finite values as
// "bits:XXXXXXXX" (hex of the bit pattern).
void AppendFloat(std::string& out, float v);
void AppendDouble(std::string& out, double v);
void AppendUInt(std::string& out, std::uint64_t v);
void AppendInt(std::string& out, std::int64_t v);

// Parse the whole of `s` (leading/trailing blanks allowed). Plain "nan"/"inf" are refused: a
// non-finite value is accepted only in the "bits:" form.
bool ParseFloat(std::string_view s, float& v);
bool ParseDouble(std::string_view s, double& v);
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
