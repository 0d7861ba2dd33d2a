// SPDX-License-Identifier: GPL-3.0-or-later
// What the .skeleton.xml reader and writer agree on: Ogre's float recipes for angle/axis
// rotations, the text our writer prints for names and rotations (the reader's precedence rule
// compares with it), and blend-mode words. See SKELETON.md beside this file.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "src/model/skeleton.h"

namespace meshpress::formats::ogre_xml {

// An angle (radians) and an axis as Ogre's XML writes them.
struct AngleAxis {
  float angle = 0;
  std::array<float, 3> axis{};
};

// Ogre's Quaternion::normalise in float: len = w*w + x*x + y*y + z*z, q *= 1 / sqrt(len)
// (a zero quaternion becomes NaN, as in Ogre).
model::Quat OgreNormalised(const model::Quat& q);

// Ogre's Quaternion::FromAngleAxis in float: half = 0.5f * angle, w = cos(half),
// xyz = sin(half) * axis. OgreXMLConverter builds every rotation and rotate this way and then
// normalises bone orientations (OgreNormalised), not keyframe rotations.
model::Quat OgreFromAngleAxis(float angle, float x, float y, float z);

// The angle/axis our writer prints for `q`: the rotation q stands for (of any length, as
// Ogre's interpolation normalises), computed in double and rounded to float:
// angle = 2 atan2(|xyz|, w) in [0, 2 pi], axis = xyz / |xyz|; (1, 0, 0) when xyz is zero, with
// angle 2 pi for w < 0. Unlike Ogre's own writer (angle = 2 acosf(w) in float), this keeps
// small rotations (acosf loses every angle below about 5e-4 rad, spec 4.6) and the sign of w,
// so OgreXMLConverter builds a rotation within a few 1e-8 of q from our text.
AngleAxis OurAngleAxis(const model::Quat& q);

// The text our writer prints for a name of raw bytes: the name as Ogre sees it (one trailing
// 0x0D dropped), with every byte that is not part of XML 1.0 text in strict UTF-8 (C0 controls
// but tab, line feed and carriage return; bytes of invalid or overlong sequences, surrogates,
// U+FFFE, U+FFFF) written as the four characters \xHH. The raw bytes go into mp:rawname (or
// mp:rawbase, mp:rawskel) exactly when this differs from them.
std::string PrintedName(const std::string& raw);

// skeleton@blendmode as Ogre's writer prints a raw value: "cumulative" for 1, "average" for
// anything else or when there is no blend-mode chunk.
const char* BlendModeWord(std::optional<std::uint16_t> raw);

// The attribute prefix of the extensions in the documents we write (bound to kNamespace).
inline constexpr const char* kPrefix = "mp";

}  // namespace meshpress::formats::ogre_xml
