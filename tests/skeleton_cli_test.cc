// SPDX-License-Identifier: GPL-3.0-or-later
// Skeletons through the command line and the pipeline: `info --json` against the spec's table
// of the corpus skeletons (ogre-skeleton-format.md 8.1), `diff` of skeletons, a mesh's link to
// its skeleton (found, missing, overridden, not fitting), --strict on a lossy version, errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "formats/ogre_skeleton/ogre_skeleton.h"
#include "src/model/skeleton.h"
#include "tests/skeleton_corpus.h"
#include "tests/test_util.h"

namespace meshpress {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::Run;

testing::CommandResult Meshpress(const std::vector<std::string>& args) {
  std::vector<std::string> argv{testing::MeshpressBinary()};
  argv.insert(argv.end(), args.begin(), args.end());
  return Run(argv);
}

fs::path Media(const std::string& path) { return testing::CorpusFile("ogre-media", path); }

bool HaveMedia() { return fs::exists(Media("models/robot.skeleton")); }

#define REQUIRE_MEDIA()                                         \
  if (!HaveMedia())                                             \
  GTEST_SKIP() << "the corpus is not at " << Media("").string() \
               << " (../shared beside the checkout)"

json InfoJson(const fs::path& file, const std::vector<std::string>& more = {}) {
  std::vector<std::string> args{"info", "--json", file.string()};
  args.insert(args.end(), more.begin(), more.end());
  testing::CommandResult r = Meshpress(args);
  EXPECT_EQ(r.exit_code, 0) << file << "\n" << r.err;
  if (r.exit_code != 0) return json::object();
  return json::parse(r.out);
}

TEST(SkeletonCli, InfoCountsEqualTheSpecTable) {
  REQUIRE_MEDIA();
  for (const testing::CorpusSkeleton& e : testing::CorpusSkeletons()) {
    SCOPED_TRACE(e.path);
    const fs::path file = Media(e.path);
    EXPECT_EQ(fs::file_size(file), e.bytes);
    json j = InfoJson(file);
    EXPECT_EQ(j["format"], "ogre-skeleton");
    EXPECT_EQ(j["version"], "[Serializer_v1.10]");
    EXPECT_EQ(j["endian"], "little");
    EXPECT_EQ(j["bones"], e.bones);
    EXPECT_EQ(j["roots"].get<std::vector<std::string>>(), e.roots);
    EXPECT_EQ(j["blend_mode"], "average");
    EXPECT_EQ(j["blend_mode_chunk"], false);
    EXPECT_EQ(j["animations"].size(), e.animations);
    EXPECT_EQ(j["tracks"], e.tracks);
    EXPECT_EQ(j["keyframes"], e.keyframes);
    EXPECT_EQ(j["bone_scales"], e.bone_scales);
    std::size_t tracks = 0, keyframes = 0, scales = 0;
    for (const json& a : j["animations"]) {
      tracks += a["tracks"].get<std::size_t>();
      keyframes += a["keyframes"].get<std::size_t>();
      scales += a["keyframe_scales"].get<std::size_t>();
    }
    ASSERT_EQ(j["animations"].size(), e.per_animation.size());
    for (std::size_t i = 0; i < e.per_animation.size(); ++i) {
      const json& a = j["animations"][i];
      EXPECT_EQ(a["name"], e.per_animation[i].name);
      EXPECT_EQ(a["tracks"], e.per_animation[i].tracks);
      EXPECT_EQ(a["keyframes"], e.per_animation[i].keyframes);
    }
    EXPECT_EQ(tracks, e.tracks);
    EXPECT_EQ(keyframes, e.keyframes);
    EXPECT_EQ(scales, e.keyframe_scales);
    EXPECT_TRUE(j["links"].empty());
  }
}

// The animation lengths section 8.1 names (the counts are the table's, checked above).
TEST(SkeletonCli, InfoAnimationLengthsEqualTheSpecList) {
  REQUIRE_MEDIA();
  struct Anim {
    const char* file;
    const char* name;
    double length;
  };
  const Anim kAnims[] = {
      {"models/ninja.skeleton", "Attack2", 1.16667},
      {"models/ninja.skeleton", "Stealth", 1.25},
      {"models/robot.skeleton", "Slump", 0.75},
      {"models/fish.skeleton", "swim", 2},
      {"models/penguin.skeleton", "amuse", 6.66667},
      {"packs/Sinbad/Sinbad.skeleton", "HandsClosed", 0},
  };
  for (const Anim& a : kAnims) {
    SCOPED_TRACE(std::string(a.file) + " " + a.name);
    json j = InfoJson(Media(a.file));
    const json* found = nullptr;
    for (const json& x : j["animations"])
      if (x["name"] == a.name) found = &x;
    ASSERT_NE(found, nullptr);
    EXPECT_NEAR((*found)["length"].get<double>(), a.length, 1e-5);
  }
}

// ninja's HighJump stores unsorted and equal keyframe times (spec 3.8): info reports it, the
// file is kept as it is.
TEST(SkeletonCli, InfoReportsWhatGltfWillNotTake) {
  REQUIRE_MEDIA();
  json j = InfoJson(Media("models/ninja.skeleton"));
  bool unsorted = false;
  for (const json& f : j["findings"])
    if (f["message"].get<std::string>().find("'HighJump'") != std::string::npos &&
        f["message"].get<std::string>().find("out of time order") != std::string::npos)
      unsorted = true;
  EXPECT_TRUE(unsorted) << j["findings"].dump(1);
}

TEST(SkeletonCli, DiffOfAFileAndItsXmlRoundTripIsZero) {
  REQUIRE_MEDIA();
  testing::TempDir dir;
  for (const char* name : {"models/jaiqua.skeleton", "packs/Sinbad/Sinbad.skeleton"}) {
    SCOPED_TRACE(name);
    const fs::path in = Media(name);
    const fs::path xml = dir / "s.skeleton.xml", back = dir / "s.skeleton";
    ASSERT_EQ(Meshpress({"convert", in.string(), xml.string()}).exit_code, 0);
    ASSERT_EQ(Meshpress({"convert", xml.string(), back.string()}).exit_code, 0);
    EXPECT_EQ(testing::ReadBytes(back), testing::ReadBytes(in));
    for (const fs::path& other : {xml, back}) {
      testing::CommandResult r = Meshpress({"diff", "--json", in.string(), other.string()});
      EXPECT_EQ(r.exit_code, 0) << r.err;
      json j = json::parse(r.out);
      EXPECT_EQ(j["equivalent"], true);
      EXPECT_EQ(j["position"]["value"], 0.0);
      EXPECT_EQ(j["orientation"]["value"], 0.0);
      EXPECT_GT(j["samples"].get<std::size_t>(), 100u);
      for (const json& c : j["structure"]) EXPECT_FALSE(c["significant"].get<bool>()) << c;
    }
  }
}

// One keyframe of one track of a leaf bone turned by 10 degrees: diff names that bone, that
// animation and that time, with a deviation of 10 degrees.
TEST(SkeletonCli, DiffFindsARotatedBone) {
  REQUIRE_MEDIA();
  const fs::path in = Media("models/robot.skeleton");
  Diagnostics diag;
  Result<model::Skeleton> read = formats::ogre_skeleton::Read(testing::ReadBytes(in), diag);
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  model::Skeleton s = std::move(read).value();
  std::set<std::uint16_t> parents;
  for (const model::BoneParent& p : s.parents) parents.insert(p.parent);
  // The first track (file order) of a leaf bone with at least three keyframes; the middle one
  // is changed.
  model::BoneTrack* track = nullptr;
  std::string animation;
  for (model::SkeletonAnimation& a : s.animations) {
    for (model::BoneTrack& t : a.tracks)
      if (!parents.contains(t.bone) && t.keyframes.size() >= 3) {
        track = &t;
        animation = a.name;
        break;
      }
    if (track) break;
  }
  ASSERT_NE(track, nullptr);
  model::BoneKeyframe& key = track->keyframes[track->keyframes.size() / 2];
  // key.rotation * (10 degrees about x), in float as stored.
  const double half = 5.0 * std::acos(-1.0) / 180.0;
  const double c = std::cos(half), sn = std::sin(half);
  const double x = key.rotation[0], y = key.rotation[1], z = key.rotation[2], w = key.rotation[3];
  key.rotation = {
      Float32(static_cast<float>(w * sn + x * c)), Float32(static_cast<float>(y * c + z * sn)),
      Float32(static_cast<float>(z * c - y * sn)), Float32(static_cast<float>(w * c - x * sn))};
  Result<std::vector<std::uint8_t>> bytes = formats::ogre_skeleton::Write(s, {}, diag);
  ASSERT_TRUE(bytes.ok()) << bytes.status().ToString();
  testing::TempDir dir;
  testing::WriteBytes(dir / "turned.skeleton", *bytes);

  testing::CommandResult r =
      Meshpress({"diff", "--json", in.string(), (dir / "turned.skeleton").string()});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  json j = json::parse(r.out);
  EXPECT_EQ(j["equivalent"], false);
  const std::string bone = s.bones[static_cast<std::size_t>(s.BoneIndex(track->bone))].name;
  EXPECT_EQ(j["orientation"]["bone"], bone);
  EXPECT_EQ(j["orientation"]["animation"], animation);
  EXPECT_NEAR(j["orientation"]["time"].get<double>(), key.time.value, 1e-6);
  EXPECT_NEAR(j["orientation"]["value"].get<double>(), 2 * half, 1e-4);
  // Structure unchanged: only values moved.
  for (const json& c2 : j["structure"]) EXPECT_FALSE(c2["significant"].get<bool>()) << c2;
  // The text report names the bone too.
  testing::CommandResult text =
      Meshpress({"diff", in.string(), (dir / "turned.skeleton").string()});
  EXPECT_EQ(text.exit_code, 1);
  EXPECT_NE(text.out.find("'" + bone + "'"), std::string::npos) << text.out;
}

TEST(SkeletonCli, MeshInfoFindsAndChecksItsSkeleton) {
  REQUIRE_MEDIA();
  json j = InfoJson(Media("models/robot.mesh"));
  ASSERT_TRUE(j.contains("skeleton_link")) << j.dump(1);
  const json& link = j["skeleton_link"];
  EXPECT_EQ(link["name"], "robot.skeleton");
  EXPECT_EQ(link["found"], true);
  EXPECT_EQ(link["read"], true);
  EXPECT_EQ(link["bones"], 18);
  EXPECT_EQ(link["assignments_name_bones"], true);
  EXPECT_GT(link["assignments"].get<std::size_t>(), 0u);
  EXPECT_EQ(link["max_assignments_per_vertex"], 1);  // spec 8.1: robot 1 per vertex

  // Sinbad: up to 5 per vertex, 43 vertices with 5 (spec 8.1).
  json sinbad = InfoJson(Media("packs/Sinbad/Sinbad.mesh"));
  EXPECT_EQ(sinbad["skeleton_link"]["assignments_name_bones"], true);
  EXPECT_EQ(sinbad["skeleton_link"]["max_assignments_per_vertex"], 5);
  EXPECT_EQ(sinbad["skeleton_link"]["vertices_over_4"], 43);
}

TEST(SkeletonCli, MeshInfoReportsAMissingOrWrongSkeleton) {
  REQUIRE_MEDIA();
  testing::TempDir dir;
  fs::copy_file(Media("models/robot.mesh"), dir / "robot.mesh");
  json alone = InfoJson(dir / "robot.mesh");
  EXPECT_EQ(alone["skeleton_link"]["found"], false);
  EXPECT_EQ(alone["skeleton_link"]["read"], false);

  // fish.skeleton has 5 bones; robot's assignments use handles up to 17.
  json wrong = InfoJson(dir / "robot.mesh", {"--skeleton", Media("models/fish.skeleton").string()});
  const json& link = wrong["skeleton_link"];
  EXPECT_EQ(link["given"], true);
  EXPECT_EQ(link["read"], true);
  EXPECT_EQ(link["bones"], 5);
  EXPECT_EQ(link["assignments_name_bones"], false);
  EXPECT_GT(link["unknown_assignments"].get<std::size_t>(), 0u);
  for (const json& h : link["unknown_bones"]) EXPECT_GE(h.get<int>(), 5);

  // A given skeleton that cannot be read is the job's error; a linked one only a note.
  testing::WriteBytes(dir / "robot.skeleton", {0x00, 0x10, '['});
  testing::CommandResult linked = Meshpress({"info", (dir / "robot.mesh").string()});
  EXPECT_EQ(linked.exit_code, 0) << linked.err;
  EXPECT_NE(linked.err.find("cannot be read"), std::string::npos) << linked.err;
  testing::CommandResult given = Meshpress(
      {"info", (dir / "robot.mesh").string(), "--skeleton", (dir / "robot.skeleton").string()});
  EXPECT_EQ(given.exit_code, 2) << given.err;
}

TEST(SkeletonCli, ConvertOfAMeshReportsItsSkeleton) {
  REQUIRE_MEDIA();
  testing::TempDir dir;
  testing::CommandResult r = Meshpress(
      {"convert", Media("models/robot.mesh").string(), (dir / "robot.mesh.xml").string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("every bone assignment names one of its bones"), std::string::npos) << r.err;
}

// v1.10 -> v1.8 gains the blend-mode chunk (average, what its absence means too), and 1.10
// gives the original bytes back, even under --strict. A cumulative blend mode is what 1.10
// cannot hold: --strict refuses, without it the conversion warns.
TEST(SkeletonCli, StrictRefusesAVersionThatLoses) {
  REQUIRE_MEDIA();
  testing::TempDir dir;
  const fs::path in = Media("models/fish.skeleton");
  const fs::path v18 = dir / "v18.skeleton", v110 = dir / "v110.skeleton";
  ASSERT_EQ(Meshpress({"convert", in.string(), v18.string(), "--format-version", "1.8"}).exit_code,
            0);
  EXPECT_EQ(fs::file_size(v18), fs::file_size(in) + 8);
  json j = InfoJson(v18);
  EXPECT_EQ(j["version"], "[Serializer_v1.80]");
  EXPECT_EQ(j["blend_mode_chunk"], true);
  testing::CommandResult back =
      Meshpress({"convert", v18.string(), v110.string(), "--format-version", "1.10", "--strict"});
  EXPECT_EQ(back.exit_code, 0) << back.err;
  EXPECT_EQ(testing::ReadBytes(v110), testing::ReadBytes(in));

  Diagnostics diag;
  Result<model::Skeleton> read = formats::ogre_skeleton::Read(testing::ReadBytes(v18), diag);
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  read->blend_mode = 1;
  Result<std::vector<std::uint8_t>> cumulative = formats::ogre_skeleton::Write(*read, {}, diag);
  ASSERT_TRUE(cumulative.ok()) << cumulative.status().ToString();
  testing::WriteBytes(dir / "cumulative.skeleton", *cumulative);
  fs::remove(v110);
  testing::CommandResult strict =
      Meshpress({"convert", (dir / "cumulative.skeleton").string(), v110.string(),
                 "--format-version", "1.10", "--strict"});
  EXPECT_EQ(strict.exit_code, 5) << strict.err;
  EXPECT_FALSE(fs::exists(v110));
  testing::CommandResult lax = Meshpress({"convert", (dir / "cumulative.skeleton").string(),
                                          v110.string(), "--format-version", "1.10"});
  EXPECT_EQ(lax.exit_code, 0) << lax.err;
  EXPECT_NE(lax.err.find("warning: [blend_mode]"), std::string::npos) << lax.err;
  EXPECT_EQ(testing::ReadBytes(v110), testing::ReadBytes(in));

  // Big-endian and back.
  const fs::path big = dir / "big.skeleton", little = dir / "little.skeleton";
  ASSERT_EQ(Meshpress({"convert", in.string(), big.string(), "--endian", "big"}).exit_code, 0);
  EXPECT_EQ(InfoJson(big)["endian"], "big");
  ASSERT_EQ(Meshpress({"convert", big.string(), little.string(), "--endian", "little"}).exit_code,
            0);
  EXPECT_EQ(testing::ReadBytes(little), testing::ReadBytes(in));
}

TEST(SkeletonCli, BadSkeletonsExitTwoWithoutOutput) {
  REQUIRE_MEDIA();
  testing::TempDir dir;
  std::vector<std::uint8_t> bytes = testing::ReadBytes(Media("models/fish.skeleton"));
  bytes.resize(300);  // inside the animation
  testing::WriteBytes(dir / "cut.skeleton", bytes);
  for (const char* out : {"out.skeleton", "out.skeleton.xml"}) {
    testing::CommandResult r =
        Meshpress({"convert", (dir / "cut.skeleton").string(), (dir / out).string()});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("offset 0x"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / out));
  }
  EXPECT_EQ(Meshpress({"info", (dir / "cut.skeleton").string()}).exit_code, 2);
  EXPECT_EQ(
      Meshpress({"diff", (dir / "cut.skeleton").string(), Media("models/fish.skeleton").string()})
          .exit_code,
      2);
}

TEST(SkeletonCli, MeshCommandsRefuseASkeletonAndMixedDiffs) {
  REQUIRE_MEDIA();
  testing::TempDir dir;
  const std::string skel = Media("models/fish.skeleton").string();
  testing::CommandResult opt = Meshpress({"optimize", skel, (dir / "o.mesh").string()});
  EXPECT_EQ(opt.exit_code, 2);
  EXPECT_NE(opt.err.find("needs a mesh"), std::string::npos) << opt.err;
  EXPECT_EQ(Meshpress({"diff", skel, Media("models/fish.mesh").string()}).exit_code, 2);
  // A skeleton cannot become a mesh, nor a mesh a skeleton (exit 3: unsupported).
  EXPECT_EQ(Meshpress({"convert", skel, (dir / "x.mesh").string()}).exit_code, 3);
  EXPECT_EQ(
      Meshpress({"convert", Media("models/fish.mesh").string(), (dir / "x.skeleton").string()})
          .exit_code,
      3);
}

}  // namespace
}  // namespace meshpress
