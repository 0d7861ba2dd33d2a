// SPDX-License-Identifier: GPL-3.0-or-later
// The .skeleton.xml plug-in: .skeleton -> XML -> .skeleton is byte-identical on every corpus
// skeleton; OgreXMLConverter reads our XML as the original; we read OgreXMLConverter's XML as
// OgreXMLConverter itself does (bit for bit); every printed float parses back the way Ogre
// parses it; the reader's quirks (Ogre's defaults, precedence, names) one by one.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <map>
#include <numbers>
#include <random>

#include "formats/ogre_binary/ogre_binary.h"
#include "formats/ogre_skeleton/ogre_skeleton.h"
#include "formats/ogre_xml/ogre_xml.h"
#include "formats/ogre_xml/skeleton_dialect.h"
#include "formats/ogre_xml/text.h"
#include "src/model/vertex_format.h"
#include "tests/test_util.h"

namespace meshpress {
namespace {

namespace fs = std::filesystem;
namespace ox = formats::ogre_xml;
namespace os = formats::ogre_skeleton;

std::vector<std::uint8_t> Bytes(std::string_view s) { return {s.begin(), s.end()}; }
std::string Text(const std::vector<std::uint8_t>& b) { return {b.begin(), b.end()}; }

// What Ogre reads from a number's text: strtod, then a cast to float.
float OgreParse(const std::string& s) {
  return static_cast<float>(std::strtod(s.c_str(), nullptr));
}
std::string Formatted(float v) {
  char buf[40];
  return std::string(buf, ox::FormatFloat(buf, v));
}

// The source format differs by design (the file a Skeleton came from); all else must not.
model::Skeleton WithFormat(model::Skeleton s, const std::string& format) {
  s.source.format = format;
  return s;
}

std::vector<std::uint8_t> WriteXml(const model::Skeleton& s) {
  Diagnostics diag;
  Result<std::vector<std::uint8_t>> r = ox::WriteSkeleton(s, diag);
  if (!r.ok()) ADD_FAILURE() << r.status().ToString();
  return r.ok() ? std::move(r).value() : std::vector<std::uint8_t>{};
}

// Every reading here is also checked against the tinyxml2-only path (skeleton_scan.h): the
// same skeleton, diagnostics and error.
Result<model::Skeleton> ReadChecked(const std::vector<std::uint8_t>& xml, Diagnostics& diag) {
  Diagnostics fast_diag, slow_diag;
  ox::SkeletonXmlReadOptions slow;
  slow.fast_path = false;
  Result<model::Skeleton> fast = ox::ReadSkeleton(xml, fast_diag);
  const Result<model::Skeleton> tiny = ox::ReadSkeleton(xml, slow_diag, slow);
  EXPECT_EQ(fast.ok(), tiny.ok());
  if (fast.ok() && tiny.ok()) {
    EXPECT_TRUE(*fast == *tiny) << "the fast path reads otherwise";
  } else if (!fast.ok() && !tiny.ok()) {
    EXPECT_EQ(fast.status().ToString(), tiny.status().ToString());
  }
  EXPECT_TRUE(fast_diag.warnings() == slow_diag.warnings());
  for (const Warning& w : fast_diag.warnings())
    w.loss ? diag.Warn(w.part, w.message) : diag.Note(w.part, w.message);
  return fast;
}

Result<model::Skeleton> ReadXml(std::string_view xml, Diagnostics& diag) {
  return ReadChecked(Bytes(xml), diag);
}

model::Skeleton ReadXmlOrDie(std::string_view xml, Diagnostics& diag) {
  Result<model::Skeleton> r = ReadXml(xml, diag);
  if (!r.ok()) ADD_FAILURE() << r.status().ToString();
  return r.ok() ? std::move(r).value() : model::Skeleton{};
}

bool Warned(const Diagnostics& diag, const std::string& part, const std::string& words, bool loss) {
  for (const Warning& w : diag.warnings())
    if (w.part == part && w.loss == loss && w.message.find(words) != std::string::npos) return true;
  return false;
}

std::string Warnings(const Diagnostics& diag) {
  std::string s;
  for (const Warning& w : diag.warnings())
    s += (w.loss ? "warn " : "note ") + w.part + ": " + w.message + "\n";
  return s;
}

int LineOf(const std::string& s, const std::string& needle) {
  const std::size_t at = s.find(needle);
  if (at == std::string::npos) return -1;
  return 1 + static_cast<int>(std::count(s.begin(), s.begin() + static_cast<long>(at), '\n'));
}

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  const std::size_t at = s.find(from);
  if (at == std::string::npos) {
    ADD_FAILURE() << "'" << from << "' not in the document";
    return s;
  }
  return s.replace(at, from.size(), to);
}

// --- floats -----------------------------------------------------------------------------------

TEST(FloatText, TheTwoTrapValuesParseBackTheOgreWay) {
  for (std::uint32_t bits : {0x15ae43fdu, 0x95ae43fdu}) {
    const float v = std::bit_cast<float>(bits);
    char shortest[40];
    shortest[std::to_chars(shortest, shortest + 40, v).ptr - shortest] = 0;
    // The trap: the shortest text is off by one ulp through (float)strtod...
    EXPECT_EQ(std::bit_cast<std::uint32_t>(OgreParse(shortest)), bits + 1) << shortest;
    // ...so FormatFloat prints 9 digits, which both parses give back.
    const std::string text = Formatted(v);
    EXPECT_NE(text, shortest);
    EXPECT_EQ(std::bit_cast<std::uint32_t>(OgreParse(text)), bits) << text;
    EXPECT_EQ(std::bit_cast<std::uint32_t>(std::strtof(text.c_str(), nullptr)), bits) << text;
    float ours = 0;
    ASSERT_TRUE(ox::ParseFloat(text, ours));
    EXPECT_EQ(std::bit_cast<std::uint32_t>(ours), bits);
    ASSERT_EQ(ox::ParseOgreFloat(text, ours), text.size());
    EXPECT_EQ(std::bit_cast<std::uint32_t>(ours), bits);
  }
}

TEST(FloatText, TwentyMillionRandomFloatsParseBackBothWays) {
  std::mt19937 random(20260817);
  std::size_t checked = 0, nine_digits = 0;
  for (std::size_t i = 0; i < 20'000'000; ++i) {
    const std::uint32_t bits = static_cast<std::uint32_t>(random());
    const float v = std::bit_cast<float>(bits);
    if (!std::isfinite(v)) continue;
    char buf[40];
    const std::size_t n = ox::FormatFloat(buf, v);
    buf[n] = 0;
    ++checked;
    if (n > 0 && std::count_if(buf, buf + n, [](char c) { return c >= '0' && c <= '9'; }) >= 9)
      ++nine_digits;
    const float ogre = static_cast<float>(std::strtod(buf, nullptr));
    const float exact = std::strtof(buf, nullptr);
    if (std::bit_cast<std::uint32_t>(ogre) != bits || std::bit_cast<std::uint32_t>(exact) != bits)
      FAIL() << "bits " << std::hex << bits << " print as " << buf;
  }
  EXPECT_GT(checked, 19'000'000u);
  EXPECT_GT(nine_digits, 0u);  // shortest forms have up to 9 digits too
}

TEST(FloatText, OgreNumberParsingIsStrtodsPrefix) {
  struct Case {
    const char* text;
    std::size_t used;
    float value;
  } cases[] = {{" 1.5abc", 4, 1.5f},   {"+2", 2, 2.0f},     {"-0", 2, -0.0f},
               {"0x1p3", 5, 8.0f},     {"1e", 1, 1.0f},     {".5", 2, 0.5f},
               {"1e400", 5, INFINITY}, {"1e-400", 6, 0.0f}, {"0x", 1, 0.0f}};
  for (const Case& c : cases) {
    float v = 42;
    EXPECT_EQ(ox::ParseOgreFloat(c.text, v), c.used) << c.text;
    EXPECT_EQ(std::bit_cast<std::uint32_t>(v), std::bit_cast<std::uint32_t>(c.value)) << c.text;
    char* end = nullptr;
    const float strtod_value = static_cast<float>(std::strtod(c.text, &end));
    EXPECT_EQ(static_cast<std::size_t>(end - c.text), c.used) << c.text;
    EXPECT_EQ(std::bit_cast<std::uint32_t>(strtod_value), std::bit_cast<std::uint32_t>(v));
  }
  float untouched = 42;
  EXPECT_EQ(ox::ParseOgreFloat("abc", untouched), 0u);
  EXPECT_EQ(ox::ParseOgreFloat("", untouched), 0u);
  EXPECT_EQ(untouched, 42.0f);
  std::int64_t i = 0;
  EXPECT_EQ(ox::ParseOgreInt("0x1f", i), 4u);
  EXPECT_EQ(i, 31);
  EXPECT_EQ(ox::ParseOgreInt("010", i), 3u);
  EXPECT_EQ(i, 8);
  EXPECT_EQ(ox::ParseOgreInt(" -7z", i), 3u);
  EXPECT_EQ(i, -7);
  EXPECT_EQ(ox::ParseOgreInt("08", i), 1u);  // octal 0, then '8' stops it, as in strtol
  EXPECT_EQ(i, 0);
}

// The mesh XML writer prints its floats with the same FormatFloat: a trap value in a position
// comes out of OgreXMLConverter's XML import with its exact bits.
TEST(FloatText, MeshXmlCarriesTheTrapValueThroughOgre) {
  ASSERT_TRUE(testing::HaveProgram("OgreXMLConverter")) << "run tools/install-deps.sh";
  const fs::path mesh = testing::CorpusFile("ogre", "models_knot.mesh");
  ASSERT_TRUE(fs::exists(mesh)) << mesh << " missing";
  Diagnostics diag;
  Result<model::Asset> a = formats::ogre_binary::Read(testing::ReadBytes(mesh), diag);
  ASSERT_TRUE(a.ok()) << a.status().ToString();
  model::VertexData* g = a->shared_geometry ? &*a->shared_geometry : &*a->submeshes.at(0).geometry;
  const model::VertexElement* pos = g->FindElement(model::kPosition);
  ASSERT_NE(pos, nullptr);
  model::VertexBuffer* buffer = g->FindBuffer(pos->source);
  ASSERT_NE(buffer, nullptr);
  const std::uint32_t trap = 0x15ae43fd;
  std::memcpy(buffer->data.data() + pos->offset, &trap, 4);
  Result<std::vector<std::uint8_t>> xml = ox::Write(*a, diag);
  ASSERT_TRUE(xml.ok()) << xml.status().ToString();
  EXPECT_NE(Text(*xml).find("x=\"" + Formatted(std::bit_cast<float>(trap)) + "\""),
            std::string::npos);
  testing::TempDir dir;
  testing::WriteBytes(dir / "in.mesh.xml", *xml);
  testing::CommandResult r =
      testing::Run({"OgreXMLConverter", "-q", "-log", (dir / "log").string(),
                    (dir / "in.mesh.xml").string(), (dir / "out.mesh").string()},
                   dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  Result<model::Asset> back =
      formats::ogre_binary::Read(testing::ReadBytes(dir / "out.mesh"), diag);
  ASSERT_TRUE(back.ok()) << back.status().ToString();
  const model::VertexData* bg =
      back->shared_geometry ? &*back->shared_geometry : &*back->submeshes.at(0).geometry;
  const model::VertexElement* bpos = bg->FindElement(model::kPosition);
  ASSERT_NE(bpos, nullptr);
  std::uint32_t got = 0;
  std::memcpy(&got, bg->FindBuffer(bpos->source)->data.data() + bpos->offset, 4);
  EXPECT_EQ(got, trap) << std::hex << got;
}

// --- in-memory round trips (no binary reader needed) ------------------------------------------

model::Vec3 V(float x, float y, float z) { return {x, y, z}; }
model::Quat Q(float x, float y, float z, float w) { return {x, y, z, w}; }

// Everything the model can hold that the XML must carry: both extremes of every extension.
model::Skeleton Everything() {
  model::Skeleton s;
  s.source = {"ogre-skeleton", model::kSkeletonVersion110, ByteOrder::kBig};
  s.blend_mode = 7;
  s.blend_mode_declared_length = 9;
  const float trap = std::bit_cast<float>(0x15ae43fdu);
  s.bones.push_back({"root", 0, V(1.5f, -0.0f, 1e-40f), Q(0, 0, 0, 1), {}, {}});
  s.bones.push_back({"child\r", 1, V(0.1f, 0.2f, 0.3f), Q(0, 1, 0, 1), V(1, 1, 1), 40u});
  s.bones.push_back(
      {"b\xff\x01"
       "ad",
       2,
       V(trap, -trap, 3),
       Q(1e-5f, 0, 0, 1),
       V(2, 0.5f, trap),
       {}});
  s.bones.push_back({"tab\tname \"&<>", 3, V(0, 0, 0), Q(0, 0, 0, -1), {}, {}});
  s.bones.push_back({"zero", 4, V(0, 0, 0), Q(-0.0f, 0, 0, 1), {}, {}});
  s.parents = {{1, 0, {}}, {2, 1, 11u}, {3, 0, {}}, {4, 3, {}}};
  model::SkeletonAnimation walk;
  walk.name = "Walk";
  walk.length = 1.25f;
  walk.base_info = model::SkeletonBaseInfo{"Idle\xfe", 0.5f, 17u};
  walk.declared_length = 12345;
  model::BoneTrack t2{2, {}, 99u};
  t2.keyframes.push_back({0.5f, Q(0.1f, 0.2f, 0.3f, 0.9f), V(1, 2, 3), V(1, 1, 1), {}});
  t2.keyframes.push_back({0.0f, Q(0, 0, 0, -1), V(-0.0f, 0, trap), {}, 40u});
  t2.keyframes.push_back({0.0f, Q(0, 1, 0, 1), V(0, 0, 0), V(0.5f, 0.5f, 0.5f), {}});
  walk.tracks.push_back(t2);
  walk.tracks.push_back({0, {}, {}});
  s.animations.push_back(walk);
  model::SkeletonAnimation idle;
  idle.name = "Idle\xfe";
  idle.length = 0;
  s.animations.push_back(idle);
  s.links.push_back({"other.skeleton", 0.5f, {}});
  s.links.push_back({"other.skeleton", 2.0f, 40u});
  s.links.push_back({"raw\r", 1.0f, {}});
  s.opaque_chunks.push_back({0x7777, {0x77, 0x77, 0, 0, 0, 8, 1, 2}});
  s.chunk_order = {
      model::kSkeletonBone,          model::kSkeletonOpaqueMarker, model::kSkeletonBone,
      model::kSkeletonBone,          model::kSkeletonBone,         model::kSkeletonBone,
      model::kSkeletonBlendMode,     model::kSkeletonBoneParent,   model::kSkeletonBoneParent,
      model::kSkeletonBoneParent,    model::kSkeletonBoneParent,   model::kSkeletonAnimation,
      model::kSkeletonAnimationLink, model::kSkeletonAnimation,    model::kSkeletonAnimationLink,
      model::kSkeletonAnimationLink};
  return s;
}

TEST(SkeletonXmlRoundTrip, EveryExtensionComesBackExactly) {
  const model::Skeleton s = Everything();
  Diagnostics diag;
  const std::vector<model::SkeletonFinding> findings = model::CheckSkeleton(s);
  ASSERT_TRUE(std::none_of(findings.begin(), findings.end(),
                           [](const auto& f) { return f.severity == model::Severity::kError; }));
  const std::vector<std::uint8_t> xml = WriteXml(s);
  model::Skeleton back = ReadXmlOrDie(Text(xml), diag);
  EXPECT_TRUE(WithFormat(back, s.source.format) == s) << Text(xml);
  EXPECT_FALSE(diag.HasLoss()) << Warnings(diag);
  // And again: our XML of what we read is the same text.
  EXPECT_EQ(Text(WriteXml(back)), Text(xml));
}

TEST(SkeletonXmlRoundTrip, WhatTheTextSays) {
  const std::string xml = Text(WriteXml(Everything()));
  // Ogre's dialect first: standard attributes in Ogre's order, always bone@id.
  EXPECT_EQ(xml.rfind("<?xml version=\"1.0\"?>\n<skeleton blendmode=\"average\" xmlns:mp=\"", 0),
            0u)
      << xml;
  EXPECT_NE(xml.find("mp:version=\"[Serializer_v1.10]\" mp:endian=\"big\" mp:blendmode=\"7\" "
                     "mp:blendlen=\"9\" mp:order=\"2000 0000 2000"),
            std::string::npos);
  EXPECT_NE(xml.find("<bone id=\"0\" name=\"root\">"), std::string::npos);
  EXPECT_NE(xml.find("<position x=\"1.5\" y=\"-0\" z=\"1e-40\" />"), std::string::npos);
  // A name ending in CR prints as Ogre sees it, the raw bytes beside it; tab, quotes and the
  // markup characters are references.
  EXPECT_NE(xml.find("name=\"child\" mp:rawname=\"6368696c640d\" mp:len=\"40\""),
            std::string::npos);
  EXPECT_NE(xml.find("name=\"b\\xff\\x01ad\" mp:rawname=\"62ff016164\""), std::string::npos);
  EXPECT_NE(xml.find("name=\"tab&#9;name &quot;&amp;&lt;&gt;\">"), std::string::npos);
  EXPECT_EQ(xml.find("\t\"", 0), std::string::npos);
  // Scale presence is the element, with all three components, never factor.
  EXPECT_NE(xml.find("<scale x=\"1\" y=\"1\" z=\"1\" />"), std::string::npos);
  EXPECT_EQ(xml.find("factor"), std::string::npos);
  // Exact quaternions on every rotation; w = -1 keeps its sign through angle 2 pi.
  EXPECT_NE(xml.find("<rotation angle=\"0\" mp:q=\"0 0 0 1\">"), std::string::npos);
  EXPECT_NE(xml.find("<rotation angle=\"" + Formatted(static_cast<float>(2 * std::numbers::pi)) +
                     "\" mp:q=\"0 0 0 -1\">"),
            std::string::npos);
  EXPECT_NE(xml.find("<bonehierarchy>"), std::string::npos);
  EXPECT_NE(xml.find("<baseinfo baseanimationname=\"Idle\\xfe\" basekeyframetime=\"0.5\" "
                     "mp:rawbase=\"49646c65fe\" mp:len=\"17\" />"),
            std::string::npos);
  EXPECT_NE(xml.find("<tracks />"), std::string::npos);
  EXPECT_NE(xml.find("<track bone=\"b\\xff\\x01ad\" mp:len=\"99\">"), std::string::npos);
  EXPECT_NE(xml.find("<animationlink skeletonName=\"raw\" scale=\"1\" mp:rawskel=\"7261770d\" />"),
            std::string::npos);
  EXPECT_NE(xml.find("<mp:chunk index=\"1\" id=\"0x7777\" hex=\"7777000000080102\" />"),
            std::string::npos);
  // No extension element inside <bones> or <bonehierarchy>.
  const std::string bones =
      xml.substr(xml.find("<bones>"), xml.find("</bonehierarchy>") - xml.find("<bones>"));
  EXPECT_EQ(bones.find("<mp:"), std::string::npos);
  EXPECT_EQ(xml.substr(xml.size() - 12), "</skeleton>\n");
}

TEST(SkeletonXmlRoundTrip, AnEmptySkeletonHasTheThreeContainers) {
  model::Skeleton s;
  const std::string xml = Text(WriteXml(s));
  EXPECT_NE(xml.find("<bones />"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<bonehierarchy />"), std::string::npos);
  EXPECT_NE(xml.find("<animations />"), std::string::npos);
  EXPECT_EQ(xml.find("animationlinks"), std::string::npos);
  Diagnostics diag;
  EXPECT_TRUE(WithFormat(ReadXmlOrDie(xml, diag), "") == s);
}

TEST(SkeletonXmlRoundTrip, InvalidSkeletonsAreRefused) {
  model::Skeleton s = Everything();
  s.bones[1].name = "root";  // two bones with one name: the references would be ambiguous
  Diagnostics diag;
  Result<std::vector<std::uint8_t>> r = ox::WriteSkeleton(s, diag);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), ErrorCode::kProcessing);
  s = Everything();
  s.animations[0].tracks[0].keyframes[0].time = NAN;
  EXPECT_FALSE(ox::WriteSkeleton(s, diag).ok());
}

TEST(SkeletonXmlRoundTrip, EveryPrefixOfADocumentIsRejected) {
  const std::vector<std::uint8_t> xml = WriteXml(Everything());
  Diagnostics diag;
  for (std::size_t len = 0; len + 1 < xml.size(); ++len) {
    std::vector<std::uint8_t> prefix(xml.begin(), xml.begin() + static_cast<long>(len));
    Result<model::Skeleton> r = ReadChecked(prefix, diag);
    ASSERT_FALSE(r.ok()) << "prefix " << len << " accepted";
    EXPECT_EQ(r.status().code(), ErrorCode::kInvalidInput);
    EXPECT_EQ(r.status().location().rfind("line ", 0), 0u) << r.status().ToString();
  }
}

TEST(SkeletonXmlProbe, RootElementDecides) {
  auto probe = [](std::string_view s) { return ox::ProbeSkeleton(Bytes(s)); };
  EXPECT_EQ(probe("<?xml version=\"1.0\"?>\n<!-- c -->\n<skeleton blendmode=\"average\">"), 100);
  EXPECT_EQ(probe("\xEF\xBB\xBF<skeleton/>"), 100);
  EXPECT_EQ(probe("<skeleton>"), 100);
  EXPECT_EQ(probe("<skeletons>"), 0);
  EXPECT_EQ(probe("<mesh>"), 0);
  EXPECT_EQ(probe("<?xml version=\"1.0\"?>"), 0);
  EXPECT_EQ(ox::Probe(Bytes("<skeleton>")), 0);
}

// --- reading Ogre's dialect: the quirks one by one --------------------------------------------

// A small exporter-style document: no namespace.
const char* const kPlain = R"(<?xml version="1.0" encoding="UTF-8"?>
<skeleton blendmode="cumulative">
	<bones>
		<bone id="0" name="Root">
			<position x="1" y="2" z="3" />
			<rotation angle="1.5708">
				<axis x="0" y="0" z="1" />
			</rotation>
		</bone>
		<bone id="0x1" name="Arm">
			<position x="0.5" y="0" z="0" />
			<rotation angle="0.25">
				<axis x="1" y="0" z="0" />
			</rotation>
			<scale x="2" />
		</bone>
	</bones>
	<bonehierarchy>
		<boneparent bone="Arm" parent="Root" />
	</bonehierarchy>
	<animations>
		<animation name="Wave" length="1">
			<tracks>
				<track bone="Arm">
					<keyframes>
						<keyframe time="0">
							<translate x="0" y="0" z="0" />
							<rotate angle="0.5">
								<axis x="0" y="1" z="0" />
							</rotate>
							<scale x="1" y="1" z="1" />
						</keyframe>
						<keyframe time="0.5">
							<rotate angle="1">
								<axis x="0" y="1" z="0" />
							</rotate>
							<scale factor="3" />
						</keyframe>
					</keyframes>
				</track>
			</tracks>
		</animation>
	</animations>
	<animationlinks>
		<animationlink skeletonName="a.skeleton" />
		<animationlink skeletonName="a.skeleton" scale="2" />
	</animationlinks>
</skeleton>
)";

TEST(SkeletonXmlOgreDialect, ReadsAsOgreXmlConverterBuildsIt) {
  Diagnostics diag;
  const model::Skeleton s = ReadXmlOrDie(kPlain, diag);
  EXPECT_EQ(s.source.format, "ogre-skeleton-xml");
  EXPECT_EQ(s.source.version, model::kSkeletonVersion180);
  EXPECT_EQ(s.source.byte_order, ByteOrder::kLittle);
  EXPECT_EQ(s.blend_mode, std::optional<std::uint16_t>(1));
  ASSERT_EQ(s.bones.size(), 2u);
  EXPECT_EQ(s.bones[1].handle, 1);  // strtol base 0
  // Ogre's recipe: float parse, FromAngleAxis in float, bones normalised in float.
  const model::Quat root =
      ox::OgreNormalised(ox::OgreFromAngleAxis(OgreParse("1.5708"), 0.0f, 0.0f, 1.0f));
  EXPECT_TRUE(s.bones[0].orientation == root);
  EXPECT_FALSE(s.bones[0].scale.has_value());
  // <scale x="2"/>: y and z are 0 to Ogre (it reads them whether they are there or not).
  ASSERT_TRUE(s.bones[1].scale.has_value());
  EXPECT_TRUE(*s.bones[1].scale == V(2, 0, 0));
  EXPECT_TRUE(Warned(diag, "numbers", "<scale> without y: read as 0", true)) << Warnings(diag);
  ASSERT_EQ(s.parents.size(), 1u);
  EXPECT_EQ(s.parents[0].child, 1);
  EXPECT_EQ(s.parents[0].parent, 0);
  ASSERT_EQ(s.animations.size(), 1u);
  const model::BoneTrack& t = s.animations[0].tracks.at(0);
  EXPECT_EQ(t.bone, 1);
  ASSERT_EQ(t.keyframes.size(), 2u);
  // Keyframe rotations are not normalised; a unit scale is not stored (Ogre's binary writer
  // omits it); a missing translate is zero; factor is uniform.
  EXPECT_TRUE(t.keyframes[0].rotation == ox::OgreFromAngleAxis(0.5f, 0, 1, 0));
  EXPECT_FALSE(t.keyframes[0].scale.has_value());
  EXPECT_TRUE(t.keyframes[1].translation == V(0, 0, 0));
  EXPECT_TRUE(t.keyframes[1].scale == std::optional<model::Vec3>(V(3, 3, 3)));
  // A second link to the same skeleton is ignored by Ogre; a missing scale is 1.
  ASSERT_EQ(s.links.size(), 1u);
  EXPECT_EQ(s.links[0].scale.value, 1.0f);
  EXPECT_TRUE(Warned(diag, "links", "second <animationlink>", true));
  EXPECT_TRUE(s.chunk_order.empty());
}

TEST(SkeletonXmlOgreDialect, MissingNumbersAreZeroAndTextAfterANumberIsIgnored) {
  std::string xml =
      Replace(kPlain, "<position x=\"1\" y=\"2\" z=\"3\" />", "<position x=\"1.5abc\" />");
  xml = Replace(xml, "length=\"1\"", "");
  Diagnostics diag;
  const model::Skeleton s = ReadXmlOrDie(xml, diag);
  EXPECT_TRUE(s.bones[0].position == V(1.5f, 0, 0));
  EXPECT_EQ(s.animations[0].length.value, 0.0f);
  EXPECT_TRUE(Warned(diag, "numbers", "<position> without y: read as 0", false)) << Warnings(diag);
  EXPECT_TRUE(Warned(diag, "numbers", "<animation> without length: read as 0", false));
  EXPECT_TRUE(Warned(diag, "numbers",
                     "<position> x: the text after the number is ignored, as Ogre does "
                     "(x=\"1.5abc\") (line ",
                     true))
      << Warnings(diag);
}

TEST(SkeletonXmlOgreDialect, WithoutBoneHierarchyIsAnErrorSayingWhy) {
  std::string xml = Replace(
      kPlain,
      "<bonehierarchy>\n\t\t<boneparent bone=\"Arm\" parent=\"Root\" />\n\t</bonehierarchy>", "");
  Diagnostics diag;
  Result<model::Skeleton> r = ReadXml(xml, diag);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().location(), "line " + std::to_string(LineOf(xml, "<bones>")));
  EXPECT_NE(r.status().message().find("no <bonehierarchy>"), std::string::npos);
  EXPECT_NE(r.status().message().find("drop everything else"), std::string::npos);
  // An empty one is what a skeleton without parents needs.
  xml = Replace(xml, "\t<animations>", "\t<bonehierarchy />\n\t<animations>");
  EXPECT_TRUE(ReadXml(xml, diag).ok());
}

TEST(SkeletonXmlOgreDialect, ExtensionElementsInBonesOrHierarchyFailAsInOgre) {
  for (const char* where : {"\t\t<bone id=\"0\"", "\t\t<boneparent"}) {
    const std::string xml = Replace(kPlain, where, std::string("\t\t<x:extra />\n") + where);
    Diagnostics diag;
    Result<model::Skeleton> r = ReadXml(xml, diag);
    ASSERT_FALSE(r.ok()) << where;
    EXPECT_EQ(r.status().location(), "line " + std::to_string(LineOf(xml, "<x:extra")));
    EXPECT_NE(r.status().message().find("OgreXMLConverter"), std::string::npos);
  }
  // Elsewhere Ogre ignores them, and so do we.
  const std::string xml = Replace(kPlain, "\t\t\t<tracks>", "\t\t\t<x:extra />\n\t\t\t<tracks>");
  Diagnostics diag;
  EXPECT_TRUE(ReadXml(xml, diag).ok());
}

TEST(SkeletonXmlOgreDialect, ErrorsNameTheLine) {
  struct Case {
    std::string from, to, line_of, words;
  } cases[] = {
      {"<track bone=\"Arm\">", "<track bone=\"Leg\">", "<track bone=\"Leg\">", "no bone"},
      {"<boneparent bone=\"Arm\" parent=\"Root\" />", "<boneparent bone=\"Arm\" parent=\"Hand\" />",
       "<boneparent", "no bone"},
      {"<bone id=\"0x1\" name=\"Arm\">", "<bone id=\"0\" name=\"Arm\">",
       "<bone id=\"0\" name=\"Arm\">", "repeats handle 0"},
      {"<bone id=\"0x1\" name=\"Arm\">", "<bone id=\"0x1\" name=\"Root\">",
       "<bone id=\"0x1\" name=\"Root\">", "two bones are named"},
      {"<bone id=\"0x1\"", "<bone id=\"70000\"", "<bone id=\"70000\"", "0 to 65535"},
      {"<rotate angle=\"1\">\n\t\t\t\t\t\t\t\t<axis x=\"0\" y=\"1\" z=\"0\" />",
       "<rotate angle=\"1\">", "<rotate angle=\"1\">", "axis"},
      {"<keyframe time=\"0.5\">", "<keyframe time=\"nan\">", "<keyframe time=\"nan\">",
       "non-finite"},
      {"<skeleton blendmode", "<mesh blendmode", "<mesh", "not <skeleton>"},
      {"</animations>", "</animation>", "</animation>\n", "malformed"},
  };
  for (const Case& c : cases) {
    std::string xml = Replace(kPlain, c.from, c.to);
    if (c.from == "<skeleton blendmode") xml = Replace(xml, "</skeleton>", "</mesh>");
    Diagnostics diag;
    Result<model::Skeleton> r = ReadXml(xml, diag);
    ASSERT_FALSE(r.ok()) << c.to;
    EXPECT_EQ(r.status().code(), ErrorCode::kInvalidInput);
    EXPECT_NE(r.status().message().find(c.words), std::string::npos) << r.status().ToString();
    if (c.words != "malformed") {
      EXPECT_EQ(r.status().location(), "line " + std::to_string(LineOf(xml, c.line_of)))
          << r.status().ToString();
    }
  }
}

// --- our documents: precedence of the standard attributes ---------------------------------------

TEST(SkeletonXmlPrecedence, EditedAngleAxisWinsOverMpQWithAWarning) {
  const model::Skeleton s = Everything();
  const std::string xml = Text(WriteXml(s));
  // Bone 2 ("b\xff..."): its rotation is the third <rotation>; edit its angle.
  std::size_t at = 0;
  for (int i = 0; i < 3; ++i) at = xml.find("<rotation angle=\"", at) + 1;
  const std::size_t value = at - 1 + std::strlen("<rotation angle=\"");
  std::string edited = xml;
  edited.replace(value, xml.find('"', value) - value, "0.5");
  Diagnostics diag;
  const model::Skeleton back = ReadXmlOrDie(edited, diag);
  const std::size_t axis = edited.find("<axis", value);
  const std::string ax = edited.substr(axis, edited.find("/>", axis) - axis);
  auto attr = [&](const char* n) {
    const std::size_t p = ax.find(std::string(n) + "=\"") + 3;
    return OgreParse(ax.substr(p, ax.find('"', p) - p));
  };
  EXPECT_TRUE(back.bones[2].orientation ==
              ox::OgreNormalised(ox::OgreFromAngleAxis(0.5f, attr("x"), attr("y"), attr("z"))));
  EXPECT_TRUE(Warned(diag, "bones", "mp:q is ignored", true)) << Warnings(diag);
  // Untouched ones still come back exactly.
  EXPECT_TRUE(back.bones[1].orientation == s.bones[1].orientation);
  EXPECT_TRUE(back.bones[3].orientation == s.bones[3].orientation);
}

TEST(SkeletonXmlPrecedence, ARespelledNumberIsNotAnEdit) {
  const model::Skeleton s = Everything();
  const std::string xml = Text(WriteXml(s));
  // Bone 1's angle is pi/2 as a float: 1.5707964 and 1.57079637 are the same float.
  const std::string edited = Replace(xml, "<rotation angle=\"1.5707964\" mp:q=\"0 1 0 1\">",
                                     "<rotation angle=\"1.57079637 \" mp:q=\"0 1 0 1\">");
  Diagnostics diag;
  EXPECT_TRUE(ReadXmlOrDie(edited, diag).bones[1].orientation == s.bones[1].orientation);
  EXPECT_FALSE(diag.HasLoss()) << Warnings(diag);
}

TEST(SkeletonXmlPrecedence, EditedNamesAndBlendModeWinWithAWarning) {
  const std::string xml = Text(WriteXml(Everything()));
  std::string edited = Replace(xml, "name=\"child\" mp:rawname", "name=\"kid\" mp:rawname");
  edited = Replace(edited, "<boneparent bone=\"child\"", "<boneparent bone=\"kid\"");
  edited = Replace(edited, "parent=\"child\"", "parent=\"kid\"");
  edited = Replace(edited, "blendmode=\"average\"", "blendmode=\"cumulative\"");
  Diagnostics diag;
  const model::Skeleton back = ReadXmlOrDie(edited, diag);
  EXPECT_EQ(back.bones[1].name, "kid");
  EXPECT_EQ(back.blend_mode, std::optional<std::uint16_t>(1));
  EXPECT_TRUE(Warned(diag, "bones", "the name attribute wins", true)) << Warnings(diag);
  EXPECT_TRUE(Warned(diag, "blend_mode", "the blendmode attribute wins", true));
}

TEST(SkeletonXmlPrecedence, RawNamesEndingInCarriageReturnAndTabsSurvive) {
  model::Skeleton s;
  s.bones.push_back({"a\r", 0, V(0, 0, 0), Q(0, 0, 0, 1), {}, {}});
  s.bones.push_back({"b\tc\rd", 1, V(0, 0, 0), Q(0, 0, 0, 1), {}, {}});
  s.bones.push_back({"e\r\r", 2, V(0, 0, 0), Q(0, 0, 0, 1), {}, {}});
  s.parents = {{1, 0, {}}, {2, 1, {}}};
  const std::string xml = Text(WriteXml(s));
  EXPECT_NE(xml.find("name=\"a\" mp:rawname=\"610d\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("name=\"b&#9;c&#13;d\">"), std::string::npos);  // valid text: no raw twin
  EXPECT_NE(xml.find("name=\"e&#13;\" mp:rawname=\"650d0d\""), std::string::npos);
  EXPECT_NE(xml.find("<boneparent bone=\"b&#9;c&#13;d\" parent=\"a\" />"), std::string::npos);
  Diagnostics diag;
  EXPECT_TRUE(WithFormat(ReadXmlOrDie(xml, diag), "") == s);
  // Without our namespace the name is what the attribute says, as for Ogre.
  const std::string plain = Replace(xml, "xmlns:mp", "xmlns:other");
  const model::Skeleton p = ReadXmlOrDie(plain, diag);
  EXPECT_EQ(p.bones[0].name, "a");
  EXPECT_EQ(p.bones[1].name, "b\tc\rd");
}

TEST(SkeletonXmlPrecedence, ChunkIndexAndOrderMustAgree) {
  const std::string xml = Text(WriteXml(Everything()));
  Diagnostics diag;
  Result<model::Skeleton> r =
      ReadXml(Replace(xml, "<mp:chunk index=\"1\"", "<mp:chunk index=\"3\""), diag);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("index must be 1"), std::string::npos);
  r = ReadXml(Replace(xml, "mp:order=\"2000 0000 2000", "mp:order=\"2000 0000"), diag);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("mp:order"), std::string::npos);
}

// --- the corpus, with the binary plug-in and OgreXMLConverter -------------------------------

std::vector<fs::path> CorpusSkeletons() {
  std::vector<fs::path> files;
  for (const fs::path& p : testing::CorpusFiles("ogre-media/models"))
    if (p.extension() == ".skeleton") files.push_back(p);
  files.push_back(testing::CorpusFile("ogre-media", "packs/Sinbad/Sinbad.skeleton"));
  return files;
}

TEST(SkeletonXmlCorpus, AllSevenSkeletonsAreThere) {
  const std::vector<fs::path> files = CorpusSkeletons();
  EXPECT_EQ(files.size(), 7u);
  for (const fs::path& p : files) EXPECT_TRUE(fs::exists(p)) << p << " missing";
}

model::Skeleton ReadBinary(const std::vector<std::uint8_t>& bytes) {
  Diagnostics diag;
  Result<model::Skeleton> s = os::Read(bytes, diag);
  if (!s.ok()) ADD_FAILURE() << s.status().ToString();
  return s.ok() ? std::move(s).value() : model::Skeleton{};
}

// Where two skeletons first differ ("" when they are equal), for readable failures.
std::string FirstDifference(const model::Skeleton& a, const model::Skeleton& b) {
  if (a == b) return "";
  if (!(a.source == b.source)) return "source";
  if (a.blend_mode != b.blend_mode || a.blend_mode_declared_length != b.blend_mode_declared_length)
    return "blend mode";
  if (a.bones.size() != b.bones.size()) return "bone count";
  for (std::size_t i = 0; i < a.bones.size(); ++i)
    if (!(a.bones[i] == b.bones[i]))
      return "bone " + std::to_string(i) + " '" + a.bones[i].name + "'";
  if (a.parents != b.parents) return "parents";
  if (a.animations.size() != b.animations.size()) return "animation count";
  for (std::size_t i = 0; i < a.animations.size(); ++i) {
    const auto &x = a.animations[i], &y = b.animations[i];
    if (x.name != y.name || !(x.length == y.length) || x.base_info != y.base_info ||
        x.declared_length != y.declared_length || x.tracks.size() != y.tracks.size())
      return "animation " + x.name;
    for (std::size_t t = 0; t < x.tracks.size(); ++t) {
      if (x.tracks[t].bone != y.tracks[t].bone ||
          x.tracks[t].keyframes.size() != y.tracks[t].keyframes.size())
        return "animation " + x.name + " track " + std::to_string(t);
      for (std::size_t k = 0; k < x.tracks[t].keyframes.size(); ++k)
        if (!(x.tracks[t].keyframes[k] == y.tracks[t].keyframes[k]))
          return "animation " + x.name + " track " + std::to_string(t) + " keyframe " +
                 std::to_string(k);
    }
  }
  if (a.links != b.links) return "links";
  if (a.opaque_chunks != b.opaque_chunks) return "opaque chunks";
  return "chunk order";
}

// OgreXMLConverter, in `dir`; its log on failure.
bool Convert(const fs::path& in, const fs::path& out, bool xml_to_binary,
             const testing::TempDir& dir) {
  std::vector<std::string> argv = {"OgreXMLConverter", "-q"};
  if (xml_to_binary) argv.push_back("-o");  // no animation optimiser (spec 4.5)
  for (const std::string& a :
       {std::string("-log"), (dir / "converter.log").string(), in.string(), out.string()})
    argv.push_back(a);
  testing::CommandResult r = testing::Run(argv, dir.path());
  if (r.exit_code != 0 || !fs::exists(out)) {
    ADD_FAILURE() << "OgreXMLConverter " << in << " -> " << out << " failed (exit " << r.exit_code
                  << ")\n"
                  << (fs::exists(dir / "converter.log") ? testing::ReadText(dir / "converter.log")
                                                        : r.err);
    return false;
  }
  return true;
}

class SkeletonXmlCorpus : public ::testing::TestWithParam<fs::path> {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(GetParam())) << GetParam() << " missing: the corpus is ../shared";
  }
};

// How many floats of a skeleton need the 9-digit form (the shortest text fails Ogre's parse).
std::size_t NineDigitFloats(const model::Skeleton& s) {
  std::size_t n = 0;
  auto count = [&](float v) {
    char buf[40];
    char* end = std::to_chars(buf, buf + 40, v).ptr;
    *end = 0;
    n += std::bit_cast<std::uint32_t>(OgreParse(buf)) != std::bit_cast<std::uint32_t>(v);
  };
  auto all = [&](const auto& arr) {
    for (Float32 f : arr) count(f);
  };
  for (const model::Bone& b : s.bones) {
    all(b.position);
    all(b.orientation);
    if (b.scale) all(*b.scale);
    all(ox::OurAngleAxis(b.orientation).axis);
    count(ox::OurAngleAxis(b.orientation).angle);
  }
  for (const model::SkeletonAnimation& a : s.animations) {
    count(a.length);
    for (const model::BoneTrack& t : a.tracks)
      for (const model::BoneKeyframe& k : t.keyframes) {
        count(k.time);
        all(k.rotation);
        all(k.translation);
        if (k.scale) all(*k.scale);
        all(ox::OurAngleAxis(k.rotation).axis);
        count(ox::OurAngleAxis(k.rotation).angle);
      }
  }
  return n;
}

// Acceptance 1: binary -> XML -> binary gives the file's own bytes.
TEST_P(SkeletonXmlCorpus, BinaryToXmlToBinaryIsByteIdentical) {
  const std::vector<std::uint8_t> original = testing::ReadBytes(GetParam());
  const model::Skeleton s = ReadBinary(original);
  const std::vector<std::uint8_t> xml = WriteXml(s);
  Diagnostics diag;
  Result<model::Skeleton> back = ReadChecked(xml, diag);
  ASSERT_TRUE(back.ok()) << back.status().ToString();
  EXPECT_FALSE(diag.HasLoss()) << Warnings(diag);
  EXPECT_EQ(FirstDifference(WithFormat(*back, s.source.format), s), "");
  Result<std::vector<std::uint8_t>> bytes = os::Write(*back, {}, diag);
  ASSERT_TRUE(bytes.ok()) << bytes.status().ToString();
  EXPECT_EQ(testing::FirstDifference(*bytes, original), "");
  std::cout << GetParam().filename().string() << ": " << NineDigitFloats(s)
            << " printed floats needed 9 digits\n";
}

double RotationAngle(const model::Quat& a, const model::Quat& b) {
  double dot = 0, na = 0, nb = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    dot += static_cast<double>(a[i]) * b[i];
    na += static_cast<double>(a[i]) * a[i];
    nb += static_cast<double>(b[i]) * b[i];
  }
  return 2 * std::acos(std::min(1.0, std::abs(dot) / std::sqrt(na * nb)));
}

double Largest(const model::Vec3& a, const model::Vec3& b) {
  double d = 0;
  for (std::size_t i = 0; i < 3; ++i) d = std::max(d, std::abs(double(a[i]) - double(b[i])));
  return d;
}

// Ogre's view of a skeleton: animations by name, keyframes stably by time, unset scales as 1.
std::vector<const model::SkeletonAnimation*> ByName(const model::Skeleton& s) {
  std::vector<const model::SkeletonAnimation*> v;
  for (const auto& a : s.animations) v.push_back(&a);
  std::sort(v.begin(), v.end(),
            [](auto* x, auto* y) { return ox::PrintedName(x->name) < ox::PrintedName(y->name); });
  return v;
}
std::vector<model::BoneKeyframe> ByTime(std::vector<model::BoneKeyframe> k) {
  std::stable_sort(k.begin(), k.end(),
                   [](const auto& x, const auto& y) { return x.time < y.time; });
  return k;
}
model::Vec3 ScaleOf(const std::optional<model::Vec3>& s) { return s.value_or(V(1, 1, 1)); }

// Acceptance 2, one way: OgreXMLConverter reads our XML into the original skeleton, within
// 1e-5 (rotations: the angle between them, up to sign).
// What OgreXMLConverter (-o) makes of our XML of `o` has o's bones (names as printed,
// handles, parents), animations, tracks and keyframe counts, and o's values within 1e-5
// (rotations: the angle between them, up to sign), compared after Ogre's sorting. Returns a
// line with the numbers.
std::string ExpectOgreReadsOurXmlAs(const model::Skeleton& o) {
  if (!testing::HaveProgram("OgreXMLConverter")) {
    ADD_FAILURE() << "OgreXMLConverter missing: run tools/install-deps.sh";
    return "";
  }
  testing::TempDir dir;
  testing::WriteBytes(dir / "ours.skeleton.xml", WriteXml(o));
  if (!Convert(dir / "ours.skeleton.xml", dir / "ogre.skeleton", true, dir)) return "";
  const model::Skeleton r = ReadBinary(testing::ReadBytes(dir / "ogre.skeleton"));
  constexpr double kTolerance = 1e-5;
  double worst_rotation = 0, worst_value = 0;
  std::size_t rotations = 0, exact_rotations = 0;
  auto rotation = [&](const model::Quat& a, const model::Quat& b, const std::string& what) {
    const double angle = RotationAngle(a, b);
    worst_rotation = std::max(worst_rotation, angle);
    ++rotations;
    exact_rotations += a == b;
    EXPECT_LT(angle, kTolerance) << what;
  };
  auto value = [&](double d, const std::string& what) {
    worst_value = std::max(worst_value, d);
    EXPECT_LT(d, kTolerance) << what;
  };

  EXPECT_EQ(r.bones.size(), o.bones.size());
  EXPECT_EQ(r.parents.size(), o.parents.size());
  std::map<std::uint16_t, std::uint16_t> parents_o, parents_r;
  for (const auto& p : o.parents) parents_o[p.child] = p.parent;
  for (const auto& p : r.parents) parents_r[p.child] = p.parent;
  EXPECT_EQ(parents_o, parents_r);
  for (const model::Bone& b : o.bones) {
    const int i = r.BoneIndex(b.handle);
    if (i < 0) {
      ADD_FAILURE() << "Ogre lost bone " << b.handle;
      return "";
    }
    const model::Bone& rb = r.bones[static_cast<std::size_t>(i)];
    const std::string what = "bone " + b.name;
    EXPECT_EQ(rb.name, ox::PrintedName(b.name));
    value(Largest(rb.position, b.position), what);
    rotation(b.orientation, rb.orientation, what);
    value(Largest(ScaleOf(rb.scale), ScaleOf(b.scale)), what);
  }
  const auto anims_o = ByName(o), anims_r = ByName(r);
  if (anims_r.size() != anims_o.size()) {
    ADD_FAILURE() << anims_r.size() << " animations, not " << anims_o.size();
    return "";
  }
  for (std::size_t a = 0; a < anims_o.size(); ++a) {
    const model::SkeletonAnimation &x = *anims_o[a], &y = *anims_r[a];
    EXPECT_EQ(y.name, ox::PrintedName(x.name));
    value(std::abs(double(x.length) - double(y.length)), x.name + " length");
    EXPECT_EQ(y.tracks.size(), x.tracks.size()) << x.name;
    for (const model::BoneTrack& tx : x.tracks) {
      auto ty = std::find_if(y.tracks.begin(), y.tracks.end(),
                             [&](const auto& t) { return t.bone == tx.bone; });
      if (ty == y.tracks.end()) {
        ADD_FAILURE() << x.name << ": Ogre lost the track of bone " << tx.bone;
        continue;
      }
      const auto kx = ByTime(tx.keyframes), ky = ByTime(ty->keyframes);
      if (ky.size() != kx.size()) {
        ADD_FAILURE() << x.name << " bone " << tx.bone << ": " << ky.size() << " keyframes, not "
                      << kx.size();
        continue;
      }
      for (std::size_t k = 0; k < kx.size(); ++k) {
        const std::string what =
            x.name + " bone " + std::to_string(tx.bone) + " key " + std::to_string(k);
        value(std::abs(double(kx[k].time) - double(ky[k].time)), what);
        value(Largest(kx[k].translation, ky[k].translation), what);
        value(Largest(ScaleOf(kx[k].scale), ScaleOf(ky[k].scale)), what);
        rotation(kx[k].rotation, ky[k].rotation, what);
      }
    }
  }
  // Ogre keeps the first link to a skeleton.
  std::vector<model::AnimationLink> links;
  for (const model::AnimationLink& l : o.links)
    if (std::none_of(links.begin(), links.end(),
                     [&](const auto& x) { return x.skeleton == ox::PrintedName(l.skeleton); }))
      links.push_back({ox::PrintedName(l.skeleton), l.scale, {}});
  EXPECT_EQ(r.links, links);
  char numbers[160];
  std::snprintf(numbers, sizeof numbers,
                "%zu rotations, %zu bit for bit, largest angle %.3g rad; largest other "
                "difference %.3g",
                rotations, exact_rotations, worst_rotation, worst_value);
  return numbers;
}

TEST_P(SkeletonXmlCorpus, OgreReadsOurXmlAsTheOriginal) {
  const std::string numbers = ExpectOgreReadsOurXmlAs(ReadBinary(testing::ReadBytes(GetParam())));
  std::cout << GetParam().filename().string() << ": " << numbers << "\n";
}

// Every extension we write leaves Ogre's reading alone (and the hand-built skeleton's odd
// values: w = -1, non-unit quaternions, unit scales, raw names, an unknown chunk).
TEST(SkeletonXmlRoundTrip, OgreReadsEveryExtension) { ExpectOgreReadsOurXmlAs(Everything()); }

// Acceptance 2, the other way: OgreXMLConverter's XML of a skeleton reads into exactly what
// OgreXMLConverter itself makes of that XML (bit for bit).
TEST_P(SkeletonXmlCorpus, WeReadOgresXmlAsOgreReadsIt) {
  ASSERT_TRUE(testing::HaveProgram("OgreXMLConverter")) << "run tools/install-deps.sh";
  testing::TempDir dir;
  fs::copy_file(GetParam(), dir / "in.skeleton");
  ASSERT_TRUE(Convert(dir / "in.skeleton", dir / "ogre.skeleton.xml", false, dir));
  ASSERT_TRUE(Convert(dir / "ogre.skeleton.xml", dir / "ogre.skeleton", true, dir));
  Diagnostics diag;
  Result<model::Skeleton> ours = ReadChecked(testing::ReadBytes(dir / "ogre.skeleton.xml"), diag);
  ASSERT_TRUE(ours.ok()) << ours.status().ToString();
  EXPECT_FALSE(diag.HasLoss()) << Warnings(diag);
  const model::Skeleton ogre = ReadBinary(testing::ReadBytes(dir / "ogre.skeleton"));
  EXPECT_EQ(FirstDifference(WithFormat(*ours, ogre.source.format), ogre), "");
  std::size_t rotations = ogre.bones.size();
  for (const auto& a : ogre.animations)
    for (const auto& t : a.tracks) rotations += t.keyframes.size();
  std::cout << GetParam().filename().string() << ": " << rotations
            << " rotations read as Ogre builds them\n";
}

std::string SkeletonName(const ::testing::TestParamInfo<fs::path>& info) {
  std::string n = info.param.filename().string();
  std::replace_if(
      n.begin(), n.end(), [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); }, '_');
  return n;
}
INSTANTIATE_TEST_SUITE_P(Corpus, SkeletonXmlCorpus, ::testing::ValuesIn(CorpusSkeletons()),
                         SkeletonName);

}  // namespace
}  // namespace meshpress
