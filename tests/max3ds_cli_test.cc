// SPDX-License-Identifier: GPL-3.0-or-later
// The meshpress command line with .3ds files: convert and info accept them through the
// registry, an invalid file exits 2 without output, --no-axis-conversion keeps Z-up.
#include <gtest/gtest.h>

#include <filesystem>

#include "formats/max3ds/max3ds.h"
#include "formats/ogre_binary/ogre_binary.h"
#include "tests/max3ds_testing.h"
#include "tests/test_util.h"

namespace meshpress {
namespace {

namespace fs = std::filesystem;
using testing::CorpusFile;

testing::CommandResult Meshpress(const std::vector<std::string>& args) {
  std::vector<std::string> argv{testing::MeshpressBinary()};
  argv.insert(argv.end(), args.begin(), args.end());
  return testing::Run(argv);
}

std::size_t FileCount(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), {}));
}

TEST(Max3dsCli, InvalidEmptyFileExitsTwoAndWritesNothing) {
  testing::TempDir dir;
  for (const char* out : {"o.mesh", "o.3ds"}) {
    auto r = Meshpress(
        {"convert", CorpusFile("3ds", "invalid_empty.3ds").string(), (dir / out).string()});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("empty"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("invalid_empty.3ds"), std::string::npos) << r.err;
  }
  EXPECT_EQ(Meshpress({"info", CorpusFile("3ds", "invalid_empty.3ds").string()}).exit_code, 2);
  EXPECT_EQ(FileCount(dir.path()), 0u);
}

TEST(Max3dsCli, DamagedFileExitsTwoUnlessSalvaged) {
  testing::TempDir dir;
  std::vector<std::uint8_t> bytes = testing::ReadBytes(CorpusFile("3ds", "test1.3ds"));
  bytes.resize(bytes.size() * 2 / 3);
  testing::WriteBytes(dir / "cut.3ds", bytes);
  auto r = Meshpress({"convert", (dir / "cut.3ds").string(), (dir / "o.mesh").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("offset 0x"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("MAIN"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "o.mesh"));
  auto s =
      Meshpress({"convert", (dir / "cut.3ds").string(), (dir / "o.mesh").string(), "--salvage"});
  EXPECT_EQ(s.exit_code, 0) << s.err;
  EXPECT_NE(s.err.find("[damaged]"), std::string::npos) << s.err;
  EXPECT_TRUE(fs::exists(dir / "o.mesh"));
}

TEST(Max3dsCli, ConvertThroughOgreAndBack) {
  testing::TempDir dir;
  const std::string in = CorpusFile("3ds", "test1.3ds").string();
  auto a = Meshpress({"convert", in, (dir / "a.mesh").string()});
  ASSERT_EQ(a.exit_code, 0) << a.err;
  auto b = Meshpress({"convert", (dir / "a.mesh").string(), (dir / "b.3ds").string()});
  ASSERT_EQ(b.exit_code, 0) << b.err;
  auto c = Meshpress({"convert", (dir / "b.3ds").string(), (dir / "c.mesh").string()});
  ASSERT_EQ(c.exit_code, 0) << c.err;
  auto info = Meshpress({"info", (dir / "b.3ds").string(), "--json"});
  ASSERT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("\"format\": \"3ds\""), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("\"triangles\": 108"), std::string::npos) << info.out;
  // .3ds has one version and byte order.
  EXPECT_EQ(Meshpress({"convert", in, (dir / "x.3ds").string(), "--endian", "big"}).exit_code, 3);
}

// Ogre's own tool loads the .mesh made from every corpus .3ds (bounds, 16-bit indices,
// submesh names all acceptable to Ogre 1.12).
TEST(Max3dsCli, OgreLoadsTheMeshesMadeFromEveryCorpusFile) {
  ASSERT_TRUE(testing::HaveProgram("OgreXMLConverter")) << "ogre-1.12-tools (install-deps.sh)";
  for (const auto& file : testing::CorpusFiles("3ds")) {
    if (file.filename() == "invalid_empty.3ds") continue;
    testing::TempDir dir;
    auto r = Meshpress({"convert", file.string(), (dir / "o.mesh").string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    auto x = testing::Run(
        {"OgreXMLConverter", (dir / "o.mesh").string(), (dir / "o.mesh.xml").string()}, dir.path());
    ASSERT_EQ(x.exit_code, 0) << file << x.out << x.err;
    const std::string xml = testing::ReadText(dir / "o.mesh.xml");
    Diagnostics diag;
    Result<model::Asset> a = formats::max3ds::Read(testing::ReadBytes(file), diag);
    ASSERT_TRUE(a.ok());
    std::size_t submeshes = 0;
    for (std::size_t at = 0; (at = xml.find("<submesh ", at)) != std::string::npos; ++at)
      ++submeshes;
    EXPECT_EQ(submeshes, a->submeshes.size()) << file;
  }
}

// --no-axis-conversion keeps the file's Z-up values in the .mesh output.
TEST(Max3dsCli, NoAxisConversionKeepsTheFilesCoordinates) {
  testing::TempDir dir;
  const fs::path in = CorpusFile("3ds", "cubes_with_alpha.3DS");
  auto r = Meshpress({"convert", in.string(), (dir / "raw.mesh").string(), "--no-axis-conversion"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  Diagnostics diag;
  Result<model::Asset> mesh =
      formats::ogre_binary::Read(testing::ReadBytes(dir / "raw.mesh"), diag);
  ASSERT_TRUE(mesh.ok());
  formats::max3ds::ReadOptions o;
  o.axis_conversion = false;
  Result<model::Asset> raw = formats::max3ds::Read(testing::ReadBytes(in), diag, o);
  ASSERT_TRUE(raw.ok());
  ASSERT_EQ(mesh->submeshes.size(), raw->submeshes.size());
  for (std::size_t s = 0; s < raw->submeshes.size(); ++s) {
    auto x = testing::Corners(*mesh, s), y = testing::Corners(*raw, s);
    ASSERT_EQ(x.size(), y.size());
    for (std::size_t i = 0; i < x.size(); ++i)
      for (int k = 0; k < 3; ++k) EXPECT_EQ(Float32(x[i].position[k]), Float32(y[i].position[k]));
  }
  // And back: .mesh -> .3ds with the flag gives the file's positions again.
  auto back = Meshpress({"convert", (dir / "raw.mesh").string(), (dir / "back.3ds").string(),
                         "--no-axis-conversion"});
  ASSERT_EQ(back.exit_code, 0) << back.err;
  Result<model::Asset> again = formats::max3ds::Read(testing::ReadBytes(dir / "back.3ds"), diag, o);
  ASSERT_TRUE(again.ok());
  auto x = testing::Corners(*again, 0), y = testing::Corners(*raw, 0);
  ASSERT_EQ(x.size(), y.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(Float32(x[i].position[k]), Float32(y[i].position[k]));
}

}  // namespace
}  // namespace meshpress
