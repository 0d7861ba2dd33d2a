// SPDX-License-Identifier: GPL-3.0-or-later
// The meshpress command line: documented exit codes, JSON keys, --strict, and no partial or
// temporary file left behind by a failed run.
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/test_util.h"

namespace meshpress {
namespace {

namespace fs = std::filesystem;
using testing::CorpusFile;
using testing::Run;

testing::CommandResult Meshpress(const std::vector<std::string>& args) {
  std::vector<std::string> argv{testing::MeshpressBinary()};
  argv.insert(argv.end(), args.begin(), args.end());
  return Run(argv);
}

// Nothing but the files the test put there: no output, no temporary file.
std::vector<std::string> Listing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(Cli, HelpAndVersionExitZero) {
  auto help = Meshpress({"--help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("convert"), std::string::npos);
  EXPECT_NE(help.out.find("info"), std::string::npos);
  auto version = Meshpress({"--version"});
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_NE(version.out.find("meshpress "), std::string::npos);
  EXPECT_EQ(Meshpress({"convert", "--help"}).exit_code, 0);
}

TEST(Cli, UsageErrorsExitOne) {
  EXPECT_EQ(Meshpress({}).exit_code, 1);
  EXPECT_EQ(Meshpress({"frobnicate"}).exit_code, 1);
  EXPECT_EQ(Meshpress({"convert", "only-one-argument.mesh"}).exit_code, 1);
  EXPECT_EQ(Meshpress({"info", "x.mesh", "--no-such-flag"}).exit_code, 1);
  EXPECT_EQ(Meshpress({"convert", "a.mesh", "b.mesh", "--format-version", "9.9"}).exit_code, 1);
  EXPECT_EQ(Meshpress({"convert", "a.mesh", "b.mesh", "--endian", "middle"}).exit_code, 1);
}

TEST(Cli, UnreadableOrInvalidInputExitsTwoAndWritesNothing) {
  testing::TempDir dir;
  auto missing = Meshpress({"convert", (dir / "missing.mesh").string(), (dir / "o.mesh").string()});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("missing.mesh"), std::string::npos);

  testing::WriteBytes(dir / "empty.mesh", {});
  auto empty = Meshpress({"convert", (dir / "empty.mesh").string(), (dir / "o.mesh").string()});
  EXPECT_EQ(empty.exit_code, 2);
  EXPECT_NE(empty.err.find("empty"), std::string::npos);

  // A truncated real file: the error names the offset and the chunk path.
  std::vector<std::uint8_t> bytes = testing::ReadBytes(CorpusFile("ogre", "models_robot.mesh"));
  bytes.resize(bytes.size() / 2);
  testing::WriteBytes(dir / "cut.mesh", bytes);
  auto cut = Meshpress({"convert", (dir / "cut.mesh").string(), (dir / "o.mesh").string()});
  EXPECT_EQ(cut.exit_code, 2);
  EXPECT_NE(cut.err.find("offset 0x"), std::string::npos) << cut.err;
  EXPECT_NE(cut.err.find("M_MESH"), std::string::npos) << cut.err;

  // Extension and content disagree.
  testing::WriteBytes(dir / "text.mesh", {'h', 'e', 'l', 'l', 'o', '\n'});
  EXPECT_EQ(Meshpress({"info", (dir / "text.mesh").string()}).exit_code, 2);
  EXPECT_EQ(Meshpress({"info", (dir / "noextension").string()}).exit_code, 2);

  EXPECT_EQ(Listing(dir.path()), (std::vector<std::string>{"cut.mesh", "empty.mesh", "text.mesh"}));
}

TEST(Cli, UnwritableOutputExitsFour) {
  testing::TempDir dir;
  auto r = Meshpress({"convert", CorpusFile("ogre", "models_cube.mesh").string(),
                      (dir / "no-such-folder" / "o.mesh").string()});
  EXPECT_EQ(r.exit_code, 4);
  auto unknown = Meshpress(
      {"convert", CorpusFile("ogre", "models_cube.mesh").string(), (dir / "o.unknown").string()});
  EXPECT_EQ(unknown.exit_code, 3);
  EXPECT_TRUE(Listing(dir.path()).empty());
}

TEST(Cli, ConvertKeepsBytesAndReplacesAtomically) {
  testing::TempDir dir;
  fs::path in = CorpusFile("ogre", "models_ninja.mesh");
  fs::path out = dir / "ninja.mesh";
  testing::WriteBytes(out, {'o', 'l', 'd'});
  auto r = Meshpress({"convert", in.string(), out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(testing::FirstDifference(testing::ReadBytes(in), testing::ReadBytes(out)), "");
  EXPECT_EQ(Listing(dir.path()), std::vector<std::string>{"ninja.mesh"});
  // A failing run leaves the existing output untouched.
  auto bad = Meshpress({"convert", (dir / "missing.mesh").string(), out.string()});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(testing::FirstDifference(testing::ReadBytes(in), testing::ReadBytes(out)), "");
}

TEST(Cli, StrictRefusesALossyDowngradeWithExitFiveAndNoOutput) {
  testing::TempDir dir;
  fs::path in = CorpusFile("ogre", "models_ogrehead.mesh");  // distance_box LOD
  auto lossy = Meshpress(
      {"convert", in.string(), (dir / "o.mesh").string(), "--format-version", "1.4", "--strict"});
  EXPECT_EQ(lossy.exit_code, 5);
  EXPECT_NE(lossy.err.find("lod_strategy"), std::string::npos) << lossy.err;
  EXPECT_TRUE(Listing(dir.path()).empty());
  // Without --strict the same conversion succeeds and warns.
  auto warned =
      Meshpress({"convert", in.string(), (dir / "o.mesh").string(), "--format-version", "1.4"});
  EXPECT_EQ(warned.exit_code, 0);
  EXPECT_NE(warned.err.find("warning"), std::string::npos);
  // A lossless conversion passes --strict.
  auto clean =
      Meshpress({"convert", in.string(), (dir / "b.mesh").string(), "--endian", "big", "--strict"});
  EXPECT_EQ(clean.exit_code, 0) << clean.err;
  auto info = Meshpress({"info", (dir / "b.mesh").string(), "--json"});
  EXPECT_NE(info.out.find("\"endian\": \"big\""), std::string::npos);
}

TEST(Cli, InfoJsonHasTheDocumentedKeys) {
  auto r = Meshpress({"info", CorpusFile("ogre", "models_facial.mesh").string(), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* key :
       {"\"format\": \"ogre-mesh\"", "\"version\": \"[MeshSerializer_v1.100]\"",
        "\"endian\": \"little\"", "\"triangles\": 3004", "\"vertices\": 1830", "\"submeshes\": [",
        "\"material\": \"drbunsen_head\"", "\"operation\": \"triangle_list\"", "\"lod\": false",
        "\"edge_lists\": true", "\"poses\": true", "\"animations\": true",
        "\"bone_assignments\": false", "\"skeleton\": false"})
    EXPECT_NE(r.out.find(key), std::string::npos) << key << "\n" << r.out;
  auto robot = Meshpress({"info", CorpusFile("ogre", "models_robot.mesh").string(), "--json"});
  EXPECT_NE(robot.out.find("\"bone_assignments\": true"), std::string::npos);
  EXPECT_NE(robot.out.find("\"skeleton\": true"), std::string::npos);
  auto head = Meshpress({"info", CorpusFile("ogre", "models_ogrehead.mesh").string(), "--json"});
  EXPECT_NE(head.out.find("\"lod\": true"), std::string::npos);
}

}  // namespace
}  // namespace meshpress
