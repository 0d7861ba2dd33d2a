// SPDX-License-Identifier: GPL-3.0-or-later
// The binary .skeleton plug-in: every corpus skeleton reads into the counts of the spec's
// table 8.1 and rewrites byte-identically; version and byte-order conversions are exact and
// OgreXMLConverter reads them as the original; synthetic files exercise every reader rule and
// every writer refusal.
#include "formats/ogre_skeleton/ogre_skeleton.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <tuple>

#include "src/base/byte_io.h"
#include "src/model/skeleton.h"
#include "tests/skeleton_corpus.h"
#include "tests/test_util.h"

namespace meshpress {
namespace {

namespace fs = std::filesystem;
namespace os = formats::ogre_skeleton;
using model::Skeleton;
using testing::CorpusSkeleton;

// --- the corpus ------------------------------------------------------------------------------

Skeleton ReadOrDie(const std::vector<std::uint8_t>& bytes, Diagnostics& diag,
                   bool ignore_lengths = false) {
  os::ReadOptions o;
  o.ignore_lengths = ignore_lengths;
  Result<Skeleton> s = os::Read(bytes, diag, o);
  if (!s.ok()) {
    ADD_FAILURE() << s.status().ToString();
    return {};
  }
  return std::move(s).value();
}

std::vector<std::uint8_t> WriteOrDie(const Skeleton& s, Diagnostics& diag,
                                     const std::string& version = "",
                                     std::optional<ByteOrder> order = std::nullopt) {
  os::WriteOptions o;
  o.version = version;
  o.byte_order = order;
  Result<std::vector<std::uint8_t>> b = os::Write(s, o, diag);
  if (!b.ok()) {
    ADD_FAILURE() << b.status().ToString();
    return {};
  }
  return std::move(b).value();
}

std::string BoneName(const Skeleton& s, std::uint16_t handle) {
  const int i = s.BoneIndex(handle);
  return i < 0 ? "?" : s.bones[static_cast<std::size_t>(i)].name;
}

class SkeletonCorpus : public ::testing::TestWithParam<CorpusSkeleton> {};

TEST_P(SkeletonCorpus, CountsEqualTheSpecTable) {
  const CorpusSkeleton& c = GetParam();
  std::vector<std::uint8_t> bytes = testing::ReadCorpusSkeleton(c.path);
  ASSERT_FALSE(bytes.empty());
  EXPECT_EQ(bytes.size(), c.bytes);
  Diagnostics diag;
  Skeleton s = ReadOrDie(bytes, diag);
  EXPECT_TRUE(diag.empty()) << diag.warnings()[0].part << ": " << diag.warnings()[0].message;
  EXPECT_EQ(s.source.format, "ogre-skeleton");
  EXPECT_EQ(s.source.version, model::kSkeletonVersion110);
  EXPECT_EQ(s.source.byte_order, ByteOrder::kLittle);
  EXPECT_FALSE(s.blend_mode);
  EXPECT_TRUE(s.links.empty());
  EXPECT_TRUE(s.opaque_chunks.empty());
  EXPECT_TRUE(s.chunk_order.empty()) << "all corpus files are in Ogre's order";
  const model::SkeletonStats st = model::ComputeStats(s);
  EXPECT_EQ(st.bones, c.bones);
  EXPECT_EQ(st.roots, c.roots.size());
  EXPECT_EQ(st.animations, c.animations);
  EXPECT_EQ(st.tracks, c.tracks);
  EXPECT_EQ(st.keyframes, c.keyframes);
  EXPECT_EQ(st.bone_scales, c.bone_scales);
  EXPECT_EQ(st.keyframe_scales, c.keyframe_scales);
  std::vector<std::string> roots;
  for (std::uint16_t h : model::RootBones(s)) roots.push_back(BoneName(s, h));
  EXPECT_EQ(roots, c.roots);
  ASSERT_EQ(s.animations.size(), c.per_animation.size());
  for (std::size_t a = 0; a < s.animations.size(); ++a) {
    const model::SkeletonAnimation& anim = s.animations[a];
    EXPECT_EQ(anim.name, c.per_animation[a].name);
    EXPECT_FALSE(anim.base_info);
    std::size_t keys = 0;
    for (const model::BoneTrack& t : anim.tracks) keys += t.keyframes.size();
    EXPECT_EQ(anim.tracks.size(), c.per_animation[a].tracks) << anim.name;
    EXPECT_EQ(keys, c.per_animation[a].keyframes) << anim.name;
  }
  // Nothing carries a length of its own: every chunk length is Ogre's.
  for (const model::Bone& b : s.bones) EXPECT_FALSE(b.declared_length) << b.name;
  for (const model::BoneParent& p : s.parents) EXPECT_FALSE(p.declared_length);
  for (const model::SkeletonAnimation& anim : s.animations) {
    EXPECT_FALSE(anim.declared_length) << anim.name;
    for (const model::BoneTrack& t : anim.tracks) {
      EXPECT_FALSE(t.declared_length);
      for (const model::BoneKeyframe& k : t.keyframes) EXPECT_FALSE(k.declared_length);
    }
  }
}

TEST_P(SkeletonCorpus, RewritesByteIdentically) {
  std::vector<std::uint8_t> bytes = testing::ReadCorpusSkeleton(GetParam().path);
  ASSERT_FALSE(bytes.empty());
  Diagnostics diag;
  Skeleton s = ReadOrDie(bytes, diag);
  std::vector<std::uint8_t> out = WriteOrDie(s, diag);
  EXPECT_EQ(testing::FirstDifference(bytes, out), "");
  EXPECT_TRUE(diag.empty());
  // Named explicitly, the same version and byte order give the same bytes too.
  EXPECT_EQ(testing::FirstDifference(
                bytes, WriteOrDie(s, diag, model::kSkeletonVersion110, ByteOrder::kLittle)),
            "");
  // The lenient reading sees the same skeleton in these exact files.
  Diagnostics lenient;
  EXPECT_EQ(ReadOrDie(bytes, lenient, true), s);
  EXPECT_TRUE(lenient.empty());
}

// v1.10 -> v1.80 adds the 8-byte blend-mode chunk (2.2) at offset 21 and changes nothing else;
// v1.80 -> v1.10 gives the original back.
TEST_P(SkeletonCorpus, Version180AddsTheBlendModeAndGoesBack) {
  std::vector<std::uint8_t> bytes = testing::ReadCorpusSkeleton(GetParam().path);
  ASSERT_FALSE(bytes.empty());
  Diagnostics diag;
  Skeleton s = ReadOrDie(bytes, diag);
  std::vector<std::uint8_t> v180 = WriteOrDie(s, diag, model::kSkeletonVersion180);
  EXPECT_TRUE(diag.empty()) << "adding the default blend mode is no loss";
  ASSERT_EQ(v180.size(), bytes.size() + 8);
  std::vector<std::uint8_t> expected(bytes.begin(), bytes.begin() + 21);
  std::copy_n(model::kSkeletonVersion180, 18, expected.begin() + 2);
  for (int b : {0x10, 0x10, 0x08, 0x00, 0x00, 0x00, 0x00, 0x00})
    expected.push_back(static_cast<std::uint8_t>(b));
  expected.insert(expected.end(), bytes.begin() + 21, bytes.end());
  EXPECT_EQ(testing::FirstDifference(v180, expected), "");

  Diagnostics diag180;
  Skeleton t = ReadOrDie(v180, diag180);
  EXPECT_TRUE(diag180.empty());
  EXPECT_EQ(t.source.version, model::kSkeletonVersion180);
  EXPECT_EQ(t.blend_mode, std::optional<std::uint16_t>(0));
  EXPECT_TRUE(t.chunk_order.empty());
  EXPECT_EQ(t.bones, s.bones);
  EXPECT_EQ(t.parents, s.parents);
  EXPECT_EQ(t.animations, s.animations);
  // Its own rewrite is identical, and v1.10 drops the blend mode (0: nothing lost).
  EXPECT_EQ(testing::FirstDifference(WriteOrDie(t, diag180), v180), "");
  Diagnostics back;
  EXPECT_EQ(testing::FirstDifference(WriteOrDie(t, back, model::kSkeletonVersion110), bytes), "");
  EXPECT_FALSE(back.HasLoss());
  EXPECT_TRUE(back.Names("blend_mode"));
}

TEST_P(SkeletonCorpus, BigEndianAndBackIsIdentical) {
  std::vector<std::uint8_t> bytes = testing::ReadCorpusSkeleton(GetParam().path);
  ASSERT_FALSE(bytes.empty());
  Diagnostics diag;
  Skeleton s = ReadOrDie(bytes, diag);
  std::vector<std::uint8_t> big = WriteOrDie(s, diag, "", ByteOrder::kBig);
  ASSERT_EQ(big.size(), bytes.size());
  EXPECT_EQ(big[0], 0x10);
  EXPECT_EQ(big[1], 0x00);
  EXPECT_NE(big, bytes);
  Skeleton b = ReadOrDie(big, diag);
  EXPECT_EQ(b.source.byte_order, ByteOrder::kBig);
  b.source.byte_order = ByteOrder::kLittle;
  EXPECT_EQ(b, s);
  EXPECT_EQ(testing::FirstDifference(WriteOrDie(ReadOrDie(big, diag), diag), big), "");
  EXPECT_EQ(testing::FirstDifference(WriteOrDie(ReadOrDie(big, diag), diag, "", ByteOrder::kLittle),
                                     bytes),
            "");
  EXPECT_TRUE(diag.empty());
}

// OgreXMLConverter (Debian's ogre-1.12-tools) as the reader of what we write: the XML it makes
// of our other-version and big-endian files is the XML it makes of the original, text equal.
std::string OgreXml(const fs::path& skeleton, const testing::TempDir& dir) {
  const fs::path xml = skeleton.string() + ".xml";
  const fs::path log = dir / "converter.log";
  testing::CommandResult r = testing::Run(
      {"OgreXMLConverter", "-q", "-log", log.string(), skeleton.string(), xml.string()},
      dir.path());
  if (r.exit_code != 0 || !fs::exists(xml)) {
    ADD_FAILURE() << "OgreXMLConverter failed on " << skeleton << " (exit " << r.exit_code << ")\n"
                  << (fs::exists(log) ? testing::ReadText(log) : r.err);
    return "";
  }
  std::string text = testing::ReadText(xml);
  fs::remove(xml);
  return text;
}

TEST_P(SkeletonCorpus, OgreXmlConverterReadsEveryVersionAndByteOrderWeWrite) {
  ASSERT_TRUE(testing::HaveProgram("OgreXMLConverter"))
      << "OgreXMLConverter missing: run tools/install-deps.sh";
  std::vector<std::uint8_t> bytes = testing::ReadCorpusSkeleton(GetParam().path);
  ASSERT_FALSE(bytes.empty());
  testing::TempDir dir;
  testing::WriteBytes(dir / "original.skeleton", bytes);
  const std::string expected = OgreXml(dir / "original.skeleton", dir);
  ASSERT_FALSE(expected.empty());
  Diagnostics diag;
  Skeleton s = ReadOrDie(bytes, diag);
  Skeleton v180 = ReadOrDie(WriteOrDie(s, diag, model::kSkeletonVersion180), diag);
  const std::vector<std::tuple<const char*, const Skeleton*, const char*, ByteOrder>> cases = {
      {"v1.80 little", &s, model::kSkeletonVersion180, ByteOrder::kLittle},
      {"v1.80 big", &s, model::kSkeletonVersion180, ByteOrder::kBig},
      {"v1.10 big", &s, model::kSkeletonVersion110, ByteOrder::kBig},
      {"v1.10 from our v1.80, big", &v180, model::kSkeletonVersion110, ByteOrder::kBig},
  };
  for (const auto& [what, skel, version, order] : cases) {
    SCOPED_TRACE(what);
    const fs::path out = dir / "ours.skeleton";
    testing::WriteBytes(out, WriteOrDie(*skel, diag, version, order));
    EXPECT_EQ(OgreXml(out, dir), expected);
  }
  EXPECT_FALSE(diag.HasLoss());
}

// Files Ogre itself writes ([Serializer_v1.80], blend mode first, its own order and lengths;
// OgreXMLConverter XML -> binary with -o, in both byte orders) read and rewrite identically,
// with the bones, animations, tracks and keyframe counts of the original (8.2).
TEST_P(SkeletonCorpus, FilesOgreWritesRewriteByteIdentically) {
  ASSERT_TRUE(testing::HaveProgram("OgreXMLConverter"))
      << "OgreXMLConverter missing: run tools/install-deps.sh";
  std::vector<std::uint8_t> bytes = testing::ReadCorpusSkeleton(GetParam().path);
  ASSERT_FALSE(bytes.empty());
  testing::TempDir dir;
  testing::WriteBytes(dir / "original.skeleton", bytes);
  const fs::path log = dir / "converter.log";
  testing::CommandResult x = testing::Run({"OgreXMLConverter", "-q", "-log", log.string(),
                                           "original.skeleton", "original.skeleton.xml"},
                                          dir.path());
  ASSERT_EQ(x.exit_code, 0) << x.err;
  Diagnostics diag;
  const Skeleton original = ReadOrDie(bytes, diag);
  for (const char* endian : {"little", "big"}) {
    SCOPED_TRACE(endian);
    const fs::path out = dir / (std::string(endian) + ".skeleton");
    testing::CommandResult r = testing::Run({"OgreXMLConverter", "-q", "-log", log.string(), "-E",
                                             endian, "-o", "original.skeleton.xml", out.string()},
                                            dir.path());
    ASSERT_EQ(r.exit_code, 0) << testing::ReadText(log);
    std::vector<std::uint8_t> ogre = testing::ReadBytes(out);
    Diagnostics odiag;
    Skeleton s = ReadOrDie(ogre, odiag);
    EXPECT_TRUE(odiag.empty()) << odiag.warnings()[0].message;
    EXPECT_EQ(s.source.version, model::kSkeletonVersion180);
    EXPECT_EQ(s.source.byte_order,
              std::string(endian) == "big" ? ByteOrder::kBig : ByteOrder::kLittle);
    EXPECT_EQ(s.blend_mode, std::optional<std::uint16_t>(0));
    EXPECT_TRUE(s.chunk_order.empty());
    EXPECT_EQ(testing::FirstDifference(WriteOrDie(s, odiag), ogre), "");
    const model::SkeletonStats a = model::ComputeStats(original), b = model::ComputeStats(s);
    EXPECT_EQ(b.bones, a.bones);
    EXPECT_EQ(b.animations, a.animations);
    EXPECT_EQ(b.tracks, a.tracks);
    EXPECT_EQ(b.keyframes, a.keyframes);
    for (std::size_t i = 0; i < s.bones.size() && i < original.bones.size(); ++i)
      EXPECT_EQ(s.bones[i].name, original.bones[i].name);
  }
}

std::string Name(const ::testing::TestParamInfo<CorpusSkeleton>& p) {
  std::string n = fs::path(p.param.path).filename().string();
  return n.substr(0, n.find('.'));
}
INSTANTIATE_TEST_SUITE_P(All, SkeletonCorpus, ::testing::ValuesIn(testing::CorpusSkeletons()),
                         Name);

TEST(SkeletonCorpusFacts, FishRootIsHandleOneAndSinbadTracksAreNotInHandleOrder) {
  Diagnostics diag;
  Skeleton fish = ReadOrDie(testing::ReadCorpusSkeleton("models/fish.skeleton"), diag);
  EXPECT_EQ(model::RootBones(fish), std::vector<std::uint16_t>{1});
  ASSERT_EQ(fish.parents.size(), 4u);
  EXPECT_EQ(fish.parents[0].child, 0);
  EXPECT_EQ(fish.parents[0].parent, 1);
  ASSERT_EQ(fish.bones.size(), 5u);
  EXPECT_EQ(fish.bones[0].name, "zzwxy");
  EXPECT_EQ(fish.animations[0].length, Float32(2.0f));
  std::vector<std::size_t> keys;
  for (const model::BoneTrack& t : fish.animations[0].tracks) keys.push_back(t.keyframes.size());
  EXPECT_EQ(keys, (std::vector<std::size_t>{1, 1, 3, 3, 1}));

  Skeleton sinbad = ReadOrDie(testing::ReadCorpusSkeleton("packs/Sinbad/Sinbad.skeleton"), diag);
  ASSERT_FALSE(sinbad.animations.empty());
  const model::SkeletonAnimation& dance = sinbad.animations[0];
  ASSERT_EQ(dance.name, "Dance");
  ASSERT_GE(dance.tracks.size(), 4u);
  EXPECT_EQ(dance.tracks[0].bone, 52);
  EXPECT_EQ(dance.tracks[1].bone, 68);
  EXPECT_EQ(dance.tracks[2].bone, 53);
  EXPECT_EQ(dance.tracks[3].bone, 64);

  // spine's root bone stores a scale that prints as 1 (3.3).
  Skeleton spine = ReadOrDie(testing::ReadCorpusSkeleton("models/spine.mesh.skeleton"), diag);
  ASSERT_TRUE(spine.bones[0].scale);
  EXPECT_EQ(spine.bones[0].name, "RootBone");
  EXPECT_NE((*spine.bones[0].scale)[0], Float32(1.0f));
  EXPECT_TRUE(diag.empty());
}

// --- synthetic files ---------------------------------------------------------------------------

// Builds .skeleton bytes chunk by chunk with its own code (not the writer under test); every
// length is Ogre's unless a test says otherwise.
class FileBuilder {
 public:
  explicit FileBuilder(const std::string& version = model::kSkeletonVersion110,
                       ByteOrder order = ByteOrder::kLittle)
      : s_(order) {
    s_.U16(0x1000);
    Str(version);
  }
  std::size_t offset() const { return s_.size(); }
  // Where the last chunk opened by the builder started.
  std::size_t last() const { return last_; }

  FileBuilder& Open(std::uint16_t id) {
    last_ = s_.size();
    open_.push_back(s_.size());
    s_.U16(id);
    s_.U32(0);
    return *this;
  }
  // Patches the innermost chunk's length: `length`, or its size less `uncounted`.
  FileBuilder& Close(std::optional<std::uint32_t> length = {}, std::size_t uncounted = 0) {
    const std::size_t at = open_.back();
    open_.pop_back();
    s_.PatchU32(at + 2, length.value_or(static_cast<std::uint32_t>(s_.size() - at - uncounted)));
    return *this;
  }
  FileBuilder& Str(const std::string& s) {
    s_.Text(s);
    s_.U8('\n');
    return *this;
  }
  FileBuilder& F(float v) {
    s_.F32(v);
    return *this;
  }
  FileBuilder& U16(std::uint16_t v) {
    s_.U16(v);
    return *this;
  }
  FileBuilder& BlendMode(std::uint16_t mode) { return Open(0x1010).U16(mode).Close(); }
  FileBuilder& Bone(const std::string& name, std::uint16_t handle, float x = 0, bool scale = false,
                    std::optional<std::uint32_t> length = {}) {
    Open(0x2000).Str(name).U16(handle).F(x).F(0).F(0).F(0).F(0).F(0).F(1);
    if (scale) F(2).F(2).F(2);
    return Close(length ? length : std::optional<std::uint32_t>(scale ? 48 : 36));
  }
  FileBuilder& Parent(std::uint16_t child, std::uint16_t parent) {
    return Open(0x3000).U16(child).U16(parent).Close();
  }
  FileBuilder& Animation(const std::string& name, float length = 1) {
    return Open(0x4000).Str(name).F(length);
  }
  FileBuilder& BaseInfo(const std::string& base, float time) {
    return Open(0x4010).Str(base).F(time).Close();
  }
  FileBuilder& Track(std::uint16_t bone) { return Open(0x4100).U16(bone); }
  FileBuilder& Key(float time, float tx = 0, bool scale = false,
                   std::optional<std::uint32_t> length = {}) {
    Open(0x4110).F(time).F(0).F(0).F(0).F(1).F(tx).F(0).F(0);
    if (scale) F(1).F(3).F(1);
    return Close(length);
  }
  FileBuilder& Link(const std::string& skeleton, float scale) {
    return Open(0x5000).Str(skeleton).F(scale).Close();
  }
  // A chunk with any id and payload.
  FileBuilder& Raw(std::uint16_t id, std::size_t payload,
                   std::optional<std::uint32_t> length = {}) {
    Open(id);
    for (std::size_t i = 0; i < payload; ++i) s_.U8(static_cast<std::uint8_t>(i + 1));
    return Close(length);
  }
  std::vector<std::uint8_t> bytes() {
    EXPECT_TRUE(open_.empty()) << "unclosed chunk in the test's file";
    return s_.bytes();
  }

 private:
  ByteSink s_;
  std::vector<std::size_t> open_;
  std::size_t last_ = 0;
};

// Two bones (root "root" 0, "arm" 1 its child): the frame most tests add to.
FileBuilder TwoBones(const std::string& version = model::kSkeletonVersion110) {
  FileBuilder f(version);
  f.Bone("root", 0).Bone("arm", 1, 2.5f).Parent(1, 0);
  return f;
}

Result<Skeleton> ReadSynthetic(const std::vector<std::uint8_t>& bytes, Diagnostics& diag,
                               bool ignore_lengths = false) {
  os::ReadOptions o;
  o.ignore_lengths = ignore_lengths;
  return os::Read(bytes, diag, o);
}

// The file is refused: InvalidInput, the message has `message`, the location `location`.
void ExpectError(const std::vector<std::uint8_t>& bytes, const std::string& message,
                 const std::string& location, bool ignore_lengths = false) {
  Diagnostics diag;
  Result<Skeleton> s = ReadSynthetic(bytes, diag, ignore_lengths);
  ASSERT_FALSE(s.ok()) << "accepted; expected: " << message;
  EXPECT_EQ(s.status().code(), ErrorCode::kInvalidInput);
  EXPECT_NE(s.status().message().find(message), std::string::npos) << s.status().ToString();
  EXPECT_EQ(s.status().location().rfind("offset 0x", 0), 0u) << s.status().ToString();
  EXPECT_NE(s.status().location().find(location), std::string::npos)
      << s.status().ToString() << "\nexpected location: " << location;
}

// Accepted, and the rewrite (own version and byte order) is byte-identical.
Skeleton ExpectRoundTrip(const std::vector<std::uint8_t>& bytes, Diagnostics& diag,
                         bool ignore_lengths = false) {
  Result<Skeleton> s = ReadSynthetic(bytes, diag, ignore_lengths);
  if (!s.ok()) {
    ADD_FAILURE() << s.status().ToString();
    return {};
  }
  Diagnostics wdiag;
  EXPECT_EQ(testing::FirstDifference(WriteOrDie(*s, wdiag), bytes), "");
  EXPECT_TRUE(wdiag.empty());
  return std::move(s).value();
}

bool NoteSays(const Diagnostics& diag, const std::string& part, const std::string& text) {
  for (const Warning& w : diag.warnings())
    if (w.part == part && !w.loss && w.message.find(text) != std::string::npos) return true;
  return false;
}

std::string At(std::size_t offset) { return "offset " + HexOffset(offset); }

TEST(SkeletonSynthetic, EverythingTheFormatHoldsRoundTrips) {
  FileBuilder f(model::kSkeletonVersion180);
  f.BlendMode(1).Bone("root", 0).Bone("arm", 1, 2.5f, true).Parent(1, 0);
  f.Animation("walk", 2).BaseInfo("", 0.5f).Track(1).Key(0).Key(1, 3, true).Close().Close();
  f.Animation("empty", 0).Close();
  f.Link("other.skeleton", 0.5f);
  std::vector<std::uint8_t> bytes = f.bytes();
  Diagnostics diag;
  Skeleton s = ExpectRoundTrip(bytes, diag);
  EXPECT_TRUE(diag.empty());
  EXPECT_EQ(s.source.version, model::kSkeletonVersion180);
  EXPECT_EQ(s.blend_mode, std::optional<std::uint16_t>(1));
  ASSERT_EQ(s.bones.size(), 2u);
  EXPECT_EQ(s.bones[1].name, "arm");
  EXPECT_EQ(s.bones[1].position[0], Float32(2.5f));
  EXPECT_EQ(s.bones[1].orientation[3], Float32(1.0f));
  ASSERT_TRUE(s.bones[1].scale);
  EXPECT_EQ((*s.bones[1].scale)[2], Float32(2.0f));
  EXPECT_FALSE(s.bones[0].scale);
  ASSERT_EQ(s.animations.size(), 2u);
  ASSERT_TRUE(s.animations[0].base_info);
  EXPECT_EQ(s.animations[0].base_info->time, Float32(0.5f));
  ASSERT_EQ(s.animations[0].tracks.size(), 1u);
  const model::BoneTrack& t = s.animations[0].tracks[0];
  ASSERT_EQ(t.keyframes.size(), 2u);
  EXPECT_EQ(t.keyframes[1].time, Float32(1.0f));
  EXPECT_EQ(t.keyframes[1].translation[0], Float32(3.0f));
  ASSERT_TRUE(t.keyframes[1].scale);
  EXPECT_EQ((*t.keyframes[1].scale)[1], Float32(3.0f));
  EXPECT_FALSE(t.keyframes[0].scale);
  ASSERT_EQ(s.links.size(), 1u);
  EXPECT_EQ(s.links[0].skeleton, "other.skeleton");
  EXPECT_TRUE(s.chunk_order.empty());
  EXPECT_TRUE(s.animations[1].tracks.empty());

  // The same in big-endian: the same skeleton, but for the byte order.
  FileBuilder g(model::kSkeletonVersion180, ByteOrder::kBig);
  g.BlendMode(1).Bone("root", 0).Bone("arm", 1, 2.5f, true).Parent(1, 0);
  g.Animation("walk", 2).BaseInfo("", 0.5f).Track(1).Key(0).Key(1, 3, true).Close().Close();
  g.Animation("empty", 0).Close();
  g.Link("other.skeleton", 0.5f);
  Skeleton b = ExpectRoundTrip(g.bytes(), diag);
  EXPECT_EQ(b.source.byte_order, ByteOrder::kBig);
  b.source.byte_order = ByteOrder::kLittle;
  EXPECT_EQ(b, s);
}

// Found by the header sweep: Ogre's readers take a blend mode and base infos in a v1.10 file
// too (one parser for both versions), and the same version keeps them; v1.80 adds nothing to
// such a file.
TEST(SkeletonSynthetic, Version110WithBlendModeAndBaseInfoRoundTrips) {
  FileBuilder f = TwoBones(model::kSkeletonVersion110);
  f.Animation("Walk").BaseInfo("Idle", 0.25f).Track(1).Key(0).Close().Close().BlendMode(1);
  std::vector<std::uint8_t> bytes = f.bytes();
  Diagnostics diag;
  Skeleton s = ExpectRoundTrip(bytes, diag);
  EXPECT_EQ(s.blend_mode, std::optional<std::uint16_t>(1));
  EXPECT_TRUE(s.animations[0].base_info);
  std::vector<std::uint8_t> v180 = WriteOrDie(s, diag, model::kSkeletonVersion180);
  EXPECT_EQ(v180.size(), bytes.size());
  EXPECT_TRUE(diag.empty());
  Skeleton t = ReadOrDie(v180, diag);
  EXPECT_EQ(t.blend_mode, s.blend_mode);
  EXPECT_EQ(t.animations, s.animations);
  EXPECT_EQ(t.chunk_order, s.chunk_order);
  // Back to v1.10 from v1.80, they are dropped, with a warning each.
  WriteOrDie(t, diag, model::kSkeletonVersion110);
  EXPECT_TRUE(diag.Names("blend_mode"));
  EXPECT_TRUE(diag.Names("base_info"));
  EXPECT_TRUE(diag.HasLoss());
}

TEST(SkeletonSynthetic, HandleGapIsAnError) {
  FileBuilder f;
  f.Bone("a", 0);
  const std::size_t second = f.offset();
  f.Bone("b", 2);
  ExpectError(f.bytes(), "bone handles are not 0..1 (largest 2)",
              At(second) + " in SKELETON_BONE 'b'");
}

TEST(SkeletonSynthetic, DuplicateHandleIsAnError) {
  FileBuilder f;
  f.Bone("a", 0);
  const std::size_t second = f.offset();
  f.Bone("b", 0);
  ExpectError(f.bytes(), "repeats handle 0", At(second) + " in SKELETON_BONE 'b'");
}

TEST(SkeletonSynthetic, DuplicateNameIsAnError) {
  FileBuilder f;
  f.Bone("a", 0);
  const std::size_t second = f.offset();
  f.Bone("a", 1);
  ExpectError(f.bytes(), "two bones are named 'a'", At(second) + " in SKELETON_BONE 'a'");
  // Ogre drops one trailing CR: "a\r" is "a" to it.
  FileBuilder g;
  g.Bone("a", 0).Bone("a\r", 1);
  ExpectError(g.bytes(), "two bones are named 'a'", "SKELETON_BONE 'a'");
}

TEST(SkeletonSynthetic, BadParentRecordsAreErrors) {
  {
    FileBuilder f;
    f.Bone("a", 0).Bone("b", 1);
    const std::size_t at = f.offset();
    f.Parent(1, 7);
    ExpectError(f.bytes(), "names a bone that does not exist",
                At(at) + " in SKELETON_BONE_PARENT #0");
  }
  {
    FileBuilder f;
    f.Bone("a", 0).Bone("b", 1);
    const std::size_t at = f.offset();
    f.Parent(1, 1);
    ExpectError(f.bytes(), "bone 'b' is its own parent", At(at) + " in SKELETON_BONE_PARENT #0");
  }
  {
    FileBuilder f;
    f.Bone("a", 0).Bone("b", 1).Bone("c", 2).Parent(1, 0);
    const std::size_t at = f.offset();
    f.Parent(1, 2);
    ExpectError(f.bytes(), "bone 'b' gets a second parent 'c'",
                At(at) + " in SKELETON_BONE_PARENT #1");
  }
  {
    FileBuilder f;
    f.Bone("a", 0).Bone("b", 1).Bone("c", 2);
    const std::size_t first = f.offset();
    f.Parent(1, 2);
    const std::size_t second = f.offset();
    f.Parent(2, 1);
    Diagnostics diag;
    Result<Skeleton> s = ReadSynthetic(f.bytes(), diag);
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.status().message().find("make a cycle through bone"), std::string::npos);
    const std::string& loc = s.status().location();
    EXPECT_TRUE(loc == At(first) + " in SKELETON_BONE_PARENT #0" ||
                loc == At(second) + " in SKELETON_BONE_PARENT #1")
        << loc;
  }
}

TEST(SkeletonSynthetic, BadTracksAreErrors) {
  {
    FileBuilder f = TwoBones();
    f.Animation("Walk");
    const std::size_t at = f.offset();
    f.Track(9).Key(0).Close().Close();
    ExpectError(f.bytes(), "track for bone handle 9, which does not exist",
                At(at) + " in SKELETON_ANIMATION 'Walk' > SKELETON_ANIMATION_TRACK #0");
  }
  {
    FileBuilder f = TwoBones();
    f.Animation("Walk").Track(1).Key(0).Close();
    const std::size_t at = f.offset();
    f.Track(1).Close().Close();
    ExpectError(f.bytes(), "second track for bone 'arm'",
                At(at) + " in SKELETON_ANIMATION 'Walk' > SKELETON_ANIMATION_TRACK #1");
  }
  {
    FileBuilder f = TwoBones();
    f.Animation("Walk").Close();
    const std::size_t at = f.offset();
    f.Animation("Walk").Close();
    ExpectError(f.bytes(), "two animations are named 'Walk'",
                At(at) + " in SKELETON_ANIMATION 'Walk'");
  }
}

TEST(SkeletonSynthetic, NonFiniteValuesAreErrors) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  {
    FileBuilder f;
    f.Bone("a", 0);
    const std::size_t at = f.offset();
    f.Bone("b", 1, inf);
    ExpectError(f.bytes(), "bone 'b' has a non-finite value", At(at) + " in SKELETON_BONE 'b'");
  }
  {
    FileBuilder f = TwoBones();
    f.Animation("Walk").Track(0).Key(0);
    const std::size_t at = f.offset();
    f.Key(0.5f, nan).Close().Close();
    ExpectError(f.bytes(), "keyframe 1 has a non-finite value",
                At(at) +
                    " in SKELETON_ANIMATION 'Walk' > SKELETON_ANIMATION_TRACK #0 > "
                    "SKELETON_ANIMATION_TRACK_KEYFRAME #1");
  }
  {
    FileBuilder f = TwoBones();
    const std::size_t at = f.offset();
    f.Animation("Walk", nan).Close();
    ExpectError(f.bytes(), "non-finite length", At(at) + " in SKELETON_ANIMATION 'Walk'");
  }
  {
    FileBuilder f = TwoBones();
    const std::size_t at = f.offset();
    f.Link("x", -inf);
    ExpectError(f.bytes(), "non-finite scale", At(at) + " in SKELETON_ANIMATION_LINK 'x'");
  }
}

std::vector<std::uint8_t> Bytes(std::string_view s) { return {s.begin(), s.end()}; }

TEST(SkeletonSynthetic, BadHeadersAreErrors) {
  ExpectError({}, "empty file", "offset 0x0");
  ExpectError(Bytes(std::string_view("\x00", 1)), "too short", "offset 0x0");
  ExpectError(Bytes(std::string_view("\x01\x10[Serializer_v1.10]\n", 21)), "neither 0x1000",
              "offset 0x0");
  ExpectError(Bytes("PK\x03\x04"), "neither 0x1000", "offset 0x0");
  ExpectError(Bytes(std::string_view("\x00\x10[Serializer_v1.90]\n", 21)),
              "unknown skeleton version '[Serializer_v1.90]'", "offset 0x2");
  ExpectError(Bytes(std::string_view("\x00\x10[Serializer_v1.00]\n", 21)), "'[Serializer_v1.00]'",
              "offset 0x2");
  ExpectError(Bytes(std::string_view("\x00\x10[MeshSerializer_v1.100]\n", 26)), "an Ogre mesh",
              "offset 0x2");
  ExpectError(Bytes(std::string_view("\x00\x10[Serializer_v1.10]", 20)), "no version string",
              "offset 0x2");
  // A header alone is an empty skeleton.
  Diagnostics diag;
  Skeleton s = ExpectRoundTrip(Bytes(std::string_view("\x10\x00[Serializer_v1.80]\n", 21)), diag);
  EXPECT_EQ(s.source.byte_order, ByteOrder::kBig);
  EXPECT_TRUE(s.bones.empty());
  // A version string with a CR, which Ogre drops, is kept as it is.
  Skeleton cr =
      ExpectRoundTrip(Bytes(std::string_view("\x00\x10[Serializer_v1.10]\r\n", 22)), diag);
  EXPECT_EQ(cr.source.version, std::string(model::kSkeletonVersion110) + "\r");
  EXPECT_TRUE(diag.Names("version"));
}

TEST(SkeletonSynthetic, TruncationIsAnErrorAtItsOffset) {
  FileBuilder f = TwoBones();
  f.Animation("Walk").Track(1).Key(0).Close().Close();
  std::vector<std::uint8_t> bytes = f.bytes();
  // Cut inside the last keyframe: its chunk says 38 bytes that are not there.
  std::vector<std::uint8_t> cut(bytes.begin(), bytes.end() - 7);
  ExpectError(cut, "truncated: SKELETON_ANIMATION stores length", "SKELETON_ANIMATION #0");
  // Read as Ogre does, the missing floats are still missing.
  ExpectError(cut, "truncated: keyframe translation needs 4 bytes, 1 left",
              "SKELETON_ANIMATION_TRACK #0 > SKELETON_ANIMATION_TRACK_KEYFRAME #0", true);
  // A piece of a header after the last chunk.
  std::vector<std::uint8_t> tail = bytes;
  tail.push_back(0x00);
  tail.push_back(0x20);
  ExpectError(tail, "2 bytes left, fewer than a chunk header", At(bytes.size()));
  // A name without its line feed.
  FileBuilder g;
  g.Open(0x2000).U16(0x4141);
  std::vector<std::uint8_t> name = g.Close(36).bytes();
  ExpectError(name, "bone name has no line feed", At(27) + " in SKELETON_BONE #0", true);
}

TEST(SkeletonSynthetic, SecondBlendModeIsAnError) {
  FileBuilder f(model::kSkeletonVersion180);
  f.BlendMode(0);
  const std::size_t at = f.offset();
  f.BlendMode(1);
  ExpectError(f.bytes(), "a second SKELETON_BLENDMODE", At(at));
}

// Ogre 1.8 and 1.9 did not count the base info in the animation's length (Appendix A).
TEST(SkeletonSynthetic, ShortAnimationLengthOfOgre18IsAccepted) {
  FileBuilder f = TwoBones(model::kSkeletonVersion180);
  f.BlendMode(0);
  const std::size_t at = f.offset();
  f.Animation("Walk").BaseInfo("Idle", 0.25f).Track(1).Key(0).Close();
  const std::uint32_t exact = static_cast<std::uint32_t>(f.offset() - at);
  const std::uint32_t base = 6 + 5 + 4;
  f.Close(exact - base);
  Diagnostics diag;
  Skeleton s = ExpectRoundTrip(f.bytes(), diag);
  ASSERT_EQ(s.animations.size(), 1u);
  EXPECT_EQ(s.animations[0].declared_length, std::optional<std::uint32_t>(exact - base));
  EXPECT_EQ(s.animations[0].base_info->animation, "Idle");
  EXPECT_TRUE(NoteSays(diag, "chunk_lengths", "Ogre 1.8 and 1.9")) << diag.warnings().size();
  EXPECT_TRUE(NoteSays(diag, "chunk_lengths", At(at)));
  EXPECT_FALSE(diag.HasLoss());
  // Any other short length is an error.
  FileBuilder g = TwoBones(model::kSkeletonVersion180);
  const std::size_t gat = g.offset();
  g.Animation("Walk").BaseInfo("Idle", 0.25f).Track(1).Key(0).Close();
  g.Close(static_cast<std::uint32_t>(g.offset() - gat) - base + 1);
  ExpectError(g.bytes(), "SKELETON_ANIMATION stores length",
              At(gat) + " in SKELETON_ANIMATION 'Walk'");
}

TEST(SkeletonSynthetic, OddKeyframeLengthIsAnErrorUnlessLengthsAreIgnored) {
  // Length 40 over a keyframe that holds a scale (50 bytes): Ogre reads the scale (40 > 38).
  FileBuilder f = TwoBones();
  f.Animation("Walk").Track(1);
  const std::size_t at = f.offset();
  f.Key(0, 1, true, 40).Key(1).Close().Close();
  std::vector<std::uint8_t> bytes = f.bytes();
  Diagnostics strict;
  Result<Skeleton> r = ReadSynthetic(bytes, strict);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().setting(), Setting::kIgnoreLengths);
  ExpectError(bytes, "stores length 40: Ogre writes 38 (no scale) or 50 (with scale)",
              At(at) +
                  " in SKELETON_ANIMATION 'Walk' > SKELETON_ANIMATION_TRACK #0 > "
                  "SKELETON_ANIMATION_TRACK_KEYFRAME #0");
  Diagnostics diag;
  Skeleton s = ExpectRoundTrip(bytes, diag, true);
  const model::BoneTrack& t = s.animations[0].tracks[0];
  ASSERT_EQ(t.keyframes.size(), 2u);
  ASSERT_TRUE(t.keyframes[0].scale);
  EXPECT_EQ((*t.keyframes[0].scale)[1], Float32(3.0f));
  EXPECT_EQ(t.keyframes[0].declared_length, std::optional<std::uint32_t>(40));
  EXPECT_FALSE(t.keyframes[1].declared_length);
  EXPECT_FALSE(t.declared_length);
  EXPECT_TRUE(NoteSays(diag, "chunk_lengths", At(at)));

  // Length 40 over a keyframe without a scale: Ogre reads 12 bytes of what follows as the
  // scale and loses its way (3.8). Read the same way, the rest is an error here.
  FileBuilder g = TwoBones();
  g.Animation("Walk").Track(1).Key(0, 0, false, 40).Key(1).Key(2).Close().Close();
  Diagnostics gdiag;
  Result<Skeleton> lost = ReadSynthetic(g.bytes(), gdiag, true);
  if (lost.ok()) {
    Diagnostics w;
    EXPECT_EQ(testing::FirstDifference(WriteOrDie(*lost, w), g.bytes()), "");
    EXPECT_TRUE(gdiag.Names("chunk_lengths"));
  } else {
    EXPECT_EQ(lost.status().location().rfind("offset 0x", 0), 0u);
  }
}

TEST(SkeletonSynthetic, OddBoneLengthIsAnErrorUnlessLengthsAreIgnored) {
  FileBuilder f;
  f.Bone("a", 0);
  const std::size_t at = f.offset();
  f.Bone("b", 1, 0, true, 40);
  std::vector<std::uint8_t> bytes = f.bytes();
  ExpectError(bytes, "SKELETON_BONE stores length 40", At(at) + " in SKELETON_BONE #1");
  Diagnostics diag;
  Skeleton s = ExpectRoundTrip(bytes, diag, true);
  ASSERT_TRUE(s.bones[1].scale);
  EXPECT_EQ(s.bones[1].declared_length, std::optional<std::uint32_t>(40));
  EXPECT_TRUE(NoteSays(diag, "chunk_lengths", At(at) + " in SKELETON_BONE 'b'"));
}

TEST(SkeletonSynthetic, WrongTrackLengthIsAnErrorUnlessLengthsAreIgnored) {
  FileBuilder f = TwoBones();
  f.Animation("Walk");
  const std::size_t at = f.offset();
  f.Track(1).Key(0).Close(40).Close();
  ExpectError(f.bytes(), "SKELETON_ANIMATION_TRACK stores length 40, Ogre's for its content is 46",
              At(at) + " in SKELETON_ANIMATION 'Walk' > SKELETON_ANIMATION_TRACK #0");
  Diagnostics diag;
  Skeleton s = ExpectRoundTrip(f.bytes(), diag, true);
  EXPECT_EQ(s.animations[0].tracks[0].declared_length, std::optional<std::uint32_t>(40));
  EXPECT_TRUE(NoteSays(diag, "chunk_lengths", At(at)));
}

TEST(SkeletonSynthetic, UnknownTopLevelChunkIsKept) {
  FileBuilder f;
  f.Bone("a", 0).Bone("b", 1);
  const std::size_t at = f.offset();
  f.Raw(0x7777, 10).Parent(1, 0);
  const std::size_t end = f.offset();
  f.Raw(0x4110, 3);  // a keyframe outside a track, at the end
  Diagnostics diag;
  Skeleton s = ExpectRoundTrip(f.bytes(), diag);
  ASSERT_EQ(s.opaque_chunks.size(), 2u);
  EXPECT_EQ(s.opaque_chunks[0].id, 0x7777);
  EXPECT_EQ(s.opaque_chunks[0].bytes.size(), 16u);
  EXPECT_EQ(s.opaque_chunks[1].id, 0x4110);
  EXPECT_EQ(s.chunk_order, (std::vector<std::uint16_t>{0x2000, 0x2000, model::kSkeletonOpaqueMarker,
                                                       0x3000, model::kSkeletonOpaqueMarker}));
  EXPECT_TRUE(NoteSays(diag, "chunks", At(at) + ": unknown chunk id 0x7777 (16 bytes) kept"));
  EXPECT_TRUE(
      NoteSays(diag, "chunks", At(end) + ": SKELETON_ANIMATION_TRACK_KEYFRAME at the top level"));
  EXPECT_FALSE(diag.HasLoss());

  // Its length must delimit it: end where a known chunk starts or at the end of the file.
  FileBuilder g;
  g.Bone("a", 0);
  const std::size_t gat = g.offset();
  g.Raw(0x7777, 10, 15).Bone("b", 1);
  ExpectError(g.bytes(), "does not end where a known top-level chunk starts", At(gat));
  FileBuilder h;
  h.Bone("a", 0);
  const std::size_t hat = h.offset();
  h.Raw(0x7777, 10, 5).Bone("b", 1);
  ExpectError(h.bytes(), "less than a chunk header", At(hat), true);
  FileBuilder k;
  k.Bone("a", 0);
  const std::size_t kat = k.offset();
  k.Raw(0x7777, 10, 17);
  ExpectError(k.bytes(), "only 16 bytes are left", At(kat));
}

// A second base info, or one after a track, ends the animation (Ogre's walk) and is then an
// unknown top-level chunk.
TEST(SkeletonSynthetic, LateBaseInfoEndsTheAnimation) {
  FileBuilder f = TwoBones(model::kSkeletonVersion180);
  f.Animation("Walk").BaseInfo("", 0).Track(1).Key(0).Close().Close();
  const std::size_t at = f.offset();
  f.BaseInfo("x", 1).Animation("Run").Close();
  Diagnostics diag;
  Skeleton s = ExpectRoundTrip(f.bytes(), diag);
  ASSERT_EQ(s.animations.size(), 2u);
  ASSERT_EQ(s.opaque_chunks.size(), 1u);
  EXPECT_EQ(s.opaque_chunks[0].id, 0x4010);
  EXPECT_TRUE(NoteSays(diag, "chunks", At(at) + ": SKELETON_ANIMATION_BASEINFO at the top level"));
}

TEST(SkeletonSynthetic, ParentRecordOrTrackBeforeItsBoneIsAcceptedWithANote) {
  FileBuilder f;
  f.Bone("a", 0);
  const std::size_t at = f.offset();
  f.Parent(1, 0).Bone("b", 1);
  Diagnostics diag;
  Skeleton s = ExpectRoundTrip(f.bytes(), diag);
  EXPECT_EQ(s.chunk_order, (std::vector<std::uint16_t>{0x2000, 0x3000, 0x2000}));
  EXPECT_TRUE(NoteSays(diag, "hierarchy", "1 parent records name a bone stored later"));
  EXPECT_TRUE(NoteSays(diag, "hierarchy", At(at) + " in SKELETON_BONE_PARENT #0"));
  EXPECT_FALSE(diag.HasLoss());

  FileBuilder g;
  g.Animation("Walk");
  const std::size_t track = g.offset();
  g.Track(0).Key(0).Close().Close().Bone("a", 0);
  Diagnostics gdiag;
  ExpectRoundTrip(g.bytes(), gdiag);
  EXPECT_TRUE(NoteSays(gdiag, "animations",
                       At(track) + " in SKELETON_ANIMATION 'Walk' > SKELETON_ANIMATION_TRACK #0"));
}

TEST(SkeletonSynthetic, PermutedHandlesAreAcceptedWithAWarning) {
  FileBuilder f;
  f.Bone("b", 1).Bone("a", 0).Parent(1, 0);
  Diagnostics diag;
  Skeleton s = ExpectRoundTrip(f.bytes(), diag);
  EXPECT_EQ(s.bones[0].handle, 1);
  EXPECT_TRUE(NoteSays(diag, "bones", "not stored in handle order"));
  EXPECT_FALSE(diag.HasLoss());
}

// --- the writer
// -----------------------------------------------------------------------------------

// A skeleton made in code (no chunk order, no kept lengths): Ogre's layout and lengths.
Skeleton NewSkeleton() {
  Skeleton s;
  s.source.version = model::kSkeletonVersion180;
  s.blend_mode = 0;
  for (std::uint16_t h = 0; h < 3; ++h) {
    model::Bone& b = s.bones.emplace_back();
    b.name = "bone" + std::to_string(h);
    b.handle = h;
    b.orientation = {0, 0, 0, 1};
    if (h == 2) b.scale = model::Vec3{2, 2, 2};
  }
  s.parents = {{1, 0, {}}, {2, 1, {}}};
  model::SkeletonAnimation& a = s.animations.emplace_back();
  a.name = "Walk";
  a.length = 1;
  a.base_info = model::SkeletonBaseInfo{"", 0.5f, {}};
  for (std::uint16_t h = 0; h < 2; ++h) {
    model::BoneTrack& t = a.tracks.emplace_back();
    t.bone = h;
    t.keyframes.push_back({0, {0, 0, 0, 1}, {0, 0, 0}, {}, {}});
    t.keyframes.push_back({1, {0, 0, 0, 1}, {1, 0, 0}, model::Vec3{1, 1, 2}, {}});
  }
  s.links.push_back({"other.skeleton", 1, {}});
  return s;
}

TEST(SkeletonWriter, NewContentGetsOgresLayout) {
  Skeleton s = NewSkeleton();
  Diagnostics diag;
  std::vector<std::uint8_t> bytes = WriteOrDie(s, diag);
  EXPECT_TRUE(diag.empty());
  // Appendix A: 21 + 8 + bones (36 or 48, + name) + 10 per parent + animations + links.
  const std::size_t bones = (36 + 6) + (36 + 6) + (48 + 6);
  const std::size_t tracks = 2 * (8 + 38 + 50);
  const std::size_t animation = 6 + 5 + 4 + (6 + 1 + 4) + tracks;
  const std::size_t link = 6 + 15 + 4;
  EXPECT_EQ(bytes.size(), 21 + 8 + bones + 2 * 10 + animation + link);
  EXPECT_EQ(LoadUnsigned<std::uint16_t>(bytes.data() + 21, ByteOrder::kLittle), 0x1010);
  EXPECT_EQ(LoadUnsigned<std::uint16_t>(bytes.data() + 29, ByteOrder::kLittle), 0x2000);
  EXPECT_EQ(LoadUnsigned<std::uint32_t>(bytes.data() + 31, ByteOrder::kLittle), 36u);
  Diagnostics rdiag;
  Skeleton back = ReadOrDie(bytes, rdiag);
  back.source.format.clear();
  EXPECT_EQ(back, s);
  EXPECT_TRUE(rdiag.empty());
}

// A v1.80 skeleton without the blend-mode chunk (Ogre always writes one, a hand-made file may
// not) is in Ogre's order all the same: it reads back with no chunk order of its own, exactly
// as it was written (the fuzzer found the reader keeping an order the XML reader did not).
TEST(SkeletonWriter, Version180WithoutBlendModeKeepsNoChunkOrder) {
  Skeleton s = NewSkeleton();
  s.blend_mode.reset();
  Diagnostics diag;
  std::vector<std::uint8_t> bytes = WriteOrDie(s, diag);
  EXPECT_EQ(LoadUnsigned<std::uint16_t>(bytes.data() + 21, ByteOrder::kLittle), 0x2000);
  Diagnostics rdiag;
  Skeleton back = ReadOrDie(bytes, rdiag);
  EXPECT_TRUE(back.chunk_order.empty());
  EXPECT_FALSE(back.blend_mode.has_value());
  back.source.format.clear();
  EXPECT_EQ(back, s);
}

TEST(SkeletonWriter, Version110DropsWhatItCannotHold) {
  Skeleton s = NewSkeleton();
  s.blend_mode = 1;
  Diagnostics diag;
  std::vector<std::uint8_t> bytes = WriteOrDie(s, diag, model::kSkeletonVersion110);
  EXPECT_TRUE(diag.HasLoss());
  std::set<std::string> parts;
  for (const Warning& w : diag.warnings()) {
    EXPECT_TRUE(w.loss) << w.message;
    parts.insert(w.part);
  }
  EXPECT_EQ(parts, (std::set<std::string>{"blend_mode", "base_info"}));
  EXPECT_EQ(diag.warnings().size(), 2u) << "one warning per kind";
  Diagnostics rdiag;
  Skeleton back = ReadOrDie(bytes, rdiag);
  EXPECT_FALSE(back.blend_mode);
  EXPECT_FALSE(back.animations[0].base_info);
  EXPECT_EQ(back.animations[0].tracks, s.animations[0].tracks);
  EXPECT_EQ(back.bones, s.bones);
  // Blend mode 0 is what its absence means: dropping it is a note, not a loss.
  s.blend_mode = 0;
  s.animations[0].base_info.reset();
  Diagnostics zero;
  WriteOrDie(s, zero, model::kSkeletonVersion110);
  EXPECT_FALSE(zero.HasLoss());
  EXPECT_TRUE(zero.Names("blend_mode"));
}

TEST(SkeletonWriter, RefusesWhatOgreCannotRead) {
  Diagnostics diag;
  auto expect = [&](const Skeleton& s, ErrorCode code, const std::string& text,
                    const std::string& version = "") {
    os::WriteOptions o;
    o.version = version;
    Result<std::vector<std::uint8_t>> r = os::Write(s, o, diag);
    ASSERT_FALSE(r.ok()) << text;
    EXPECT_EQ(r.status().code(), code);
    EXPECT_NE(r.status().message().find(text), std::string::npos) << r.status().ToString();
  };
  Skeleton many = NewSkeleton();
  many.parents.clear();
  many.animations.clear();
  for (std::uint16_t h = 3; h < 257; ++h)
    many.bones.push_back({"b" + std::to_string(h), h, {}, {0, 0, 0, 1}, {}, {}});
  expect(many, ErrorCode::kProcessing, "257 bones");
  many.bones.pop_back();
  EXPECT_TRUE(os::Write(many, {}, diag).ok()) << "256 bones are fine";

  Skeleton lf = NewSkeleton();
  lf.bones[1].name = "a\nb";
  expect(lf, ErrorCode::kProcessing, "contains a line feed");
  lf = NewSkeleton();
  lf.animations[0].name = "\n";
  expect(lf, ErrorCode::kProcessing, "contains a line feed");
  lf = NewSkeleton();
  lf.links[0].skeleton = "x\n";
  expect(lf, ErrorCode::kProcessing, "contains a line feed");

  expect(NewSkeleton(), ErrorCode::kUnsupported, "unknown Ogre skeleton version",
         "[Serializer_v1.90]");

  // Kept unknown chunks must stay readable chunks of their own.
  Skeleton op = NewSkeleton();
  op.opaque_chunks.push_back({0x7777, {0x77, 0x77, 9, 0, 0, 0, 1, 2, 3}});
  EXPECT_TRUE(os::Write(op, {}, diag).ok());
  op.opaque_chunks[0].bytes.pop_back();
  expect(op, ErrorCode::kProcessing, "do not start with its own id and length");
  op.opaque_chunks[0] = {0x2000, {0x00, 0x20, 6, 0, 0, 0}};
  expect(op, ErrorCode::kProcessing, "the id of a known chunk");
  op.opaque_chunks = {{0x7777, {0x77, 0x77, 6, 0, 0, 0}}, {0x7778, {0x78, 0x77, 6, 0, 0, 0}}};
  expect(op, ErrorCode::kProcessing, "followed by another unknown chunk");
  op.opaque_chunks = {{0x4100, {0x00, 0x41, 6, 0, 0, 0}}};
  op.links.clear();  // the unknown chunk then follows the animation
  expect(op, ErrorCode::kProcessing, "which would read it as its own child");
}

TEST(SkeletonWriter, LengthsThatContradictTheScaleAreNotWritten) {
  Skeleton s = NewSkeleton();
  s.bones[0].declared_length = 48;  // says "scale", there is none
  Diagnostics diag;
  std::vector<std::uint8_t> bytes = WriteOrDie(s, diag);
  EXPECT_TRUE(diag.Names("chunk_lengths"));
  Diagnostics rdiag;
  Skeleton back = ReadOrDie(bytes, rdiag);
  EXPECT_FALSE(back.bones[0].declared_length);
  EXPECT_FALSE(back.bones[0].scale);
}

TEST(SkeletonWriter, KeepsTheFileOrderOnlyWhileItFitsTheContent) {
  Skeleton s = NewSkeleton();
  s.chunk_order = {0x2000, 0x3000, 0x2000, 0x2000, 0x3000, 0x1010, 0x4000, 0x5000};
  Diagnostics diag;
  Skeleton back = ReadOrDie(WriteOrDie(s, diag), diag);
  EXPECT_EQ(back.chunk_order, s.chunk_order);
  s.chunk_order.pop_back();  // no longer the skeleton's content: Ogre's order
  back = ReadOrDie(WriteOrDie(s, diag), diag);
  EXPECT_TRUE(back.chunk_order.empty());
}

TEST(SkeletonApi, VersionNamesChunkNamesAndProbe) {
  EXPECT_STREQ(os::FindVersionByName("1.8"), model::kSkeletonVersion180);
  EXPECT_STREQ(os::FindVersionByName("1.80"), model::kSkeletonVersion180);
  EXPECT_STREQ(os::FindVersionByName("1.0"), model::kSkeletonVersion110);
  EXPECT_STREQ(os::FindVersionByName("1.1"), model::kSkeletonVersion110);
  EXPECT_STREQ(os::FindVersionByName("1.10"), model::kSkeletonVersion110);
  EXPECT_STREQ(os::FindVersionByName("[Serializer_v1.80]"), model::kSkeletonVersion180);
  EXPECT_EQ(os::FindVersionByName("1.9"), nullptr);
  EXPECT_EQ(os::FindVersionByName(""), nullptr);
  EXPECT_EQ(os::FindVersionByName("1.100"), nullptr);
  EXPECT_EQ(os::ChunkName(0x4110), "SKELETON_ANIMATION_TRACK_KEYFRAME");
  EXPECT_EQ(os::ChunkName(0x2000), "SKELETON_BONE");
  EXPECT_EQ(os::ChunkName(0x6000), "");

  EXPECT_EQ(os::Probe(Bytes(std::string_view("\x00\x10[Serializer_v1.10]\n\x00\x20", 23))), 100);
  EXPECT_EQ(os::Probe(Bytes(std::string_view("\x10\x00[Serializer_v1.80]\n", 21))), 100);
  EXPECT_EQ(os::Probe(Bytes(std::string_view("\x00\x10[Serializer_v1.90]\n", 21))), 50);
  EXPECT_EQ(os::Probe(Bytes(std::string_view("\x00\x10[Serializer_v1", 16))), 50);
  EXPECT_EQ(os::Probe(Bytes(std::string_view("\x00\x10[MeshSerializer_v1.100]\n", 26))), 0);
  EXPECT_EQ(os::Probe(Bytes("<skeleton>")), 0);
  EXPECT_EQ(os::Probe({}), 0);
  Diagnostics diag;
  EXPECT_EQ(os::Probe(testing::ReadCorpusSkeleton("models/fish.skeleton")), 100);
}

}  // namespace
}  // namespace meshpress
