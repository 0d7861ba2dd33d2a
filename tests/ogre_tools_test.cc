// SPDX-License-Identifier: GPL-3.0-or-later
// Real clients of our Ogre binary output (Debian's ogre-1.12-tools and assimp-utils):
//  - OgreXMLConverter turns our own-version rewrite into the same XML as the original;
//  - it reads every version and byte order we write, and (but for what the warnings named)
//    sees the same mesh;
//  - assimp reads our v1.8 files and counts the same faces;
//  - OgreMeshUpgrader's files of every version read into the same Asset as their source,
//    apart from what the tool itself changes (named below).
#include <gtest/gtest.h>

#include <algorithm>

#include "formats/ogre_binary/ogre_binary.h"
#include "formats/ogre_binary/versions.h"
#include "tests/asset_testing.h"
#include "tests/test_util.h"

namespace meshpress {
namespace {

namespace fs = std::filesystem;
namespace ob = formats::ogre_binary;

// Ogre 1.12 knows no element types above 34 (ogre-mesh-format.md section 9).
bool OgreCanRead(const fs::path& p) {
  std::string n = p.filename().string();
  return n != "models_lego.mesh" && n != "models_TestLevel_b0.mesh";
}

model::Asset ReadOrDie(const std::vector<std::uint8_t>& bytes) {
  Diagnostics diag;
  Result<model::Asset> a = ob::Read(bytes, diag);
  if (!a.ok()) ADD_FAILURE() << a.status().ToString();
  return a.ok() ? std::move(a).value() : model::Asset{};
}

std::vector<std::uint8_t> WriteOrDie(const model::Asset& a, std::string_view version,
                                     ByteOrder order, Diagnostics& diag) {
  ob::WriteOptions o;
  o.version = std::string(version);
  o.byte_order = order;
  Result<std::vector<std::uint8_t>> b = ob::Write(a, o, diag);
  if (!b.ok()) ADD_FAILURE() << b.status().ToString();
  return b.ok() ? std::move(b).value() : std::vector<std::uint8_t>{};
}

// OgreXMLConverter's XML of a binary mesh ("" and a failure when it cannot convert it).
std::string OgreXml(const fs::path& mesh, const testing::TempDir& dir) {
  fs::path xml = mesh.string() + ".xml";
  fs::path log = dir / "converter.log";
  testing::CommandResult r = testing::Run(
      {"OgreXMLConverter", "-q", "-log", log.string(), mesh.string(), xml.string()}, dir.path());
  if (r.exit_code != 0 || !fs::exists(xml)) {
    ADD_FAILURE() << "OgreXMLConverter failed on " << mesh << " (exit " << r.exit_code << ")\n"
                  << (fs::exists(log) ? testing::ReadText(log) : r.err);
    return "";
  }
  std::string text = testing::ReadText(xml);
  fs::remove(xml);
  return text;
}

class OgreTools : public ::testing::TestWithParam<fs::path> {
 protected:
  static void SetUpTestSuite() {
    for (const char* tool : {"OgreXMLConverter", "OgreMeshUpgrader", "assimp"})
      ASSERT_TRUE(testing::HaveProgram(tool)) << tool << " missing: run tools/install-deps.sh";
  }
};

TEST_P(OgreTools, ConverterSeesOurRewriteAsTheOriginal) {
  if (!OgreCanRead(GetParam())) GTEST_SKIP() << "Ogre 1.12 cannot read this file";
  testing::TempDir dir;
  std::vector<std::uint8_t> original = testing::ReadBytes(GetParam());
  fs::copy_file(GetParam(), dir / "original.mesh");
  model::Asset a = ReadOrDie(original);
  Diagnostics diag;
  testing::WriteBytes(dir / "ours.mesh", WriteOrDie(a, "", a.source.byte_order, diag));
  std::string expected = OgreXml(dir / "original.mesh", dir);
  ASSERT_FALSE(expected.empty());
  EXPECT_EQ(OgreXml(dir / "ours.mesh", dir), expected);
}

TEST_P(OgreTools, ConverterReadsEveryVersionAndByteOrderWeWrite) {
  if (!OgreCanRead(GetParam())) GTEST_SKIP() << "Ogre 1.12 cannot read this file";
  testing::TempDir dir;
  fs::copy_file(GetParam(), dir / "original.mesh");
  model::Asset a = ReadOrDie(testing::ReadBytes(GetParam()));
  const std::string expected = OgreXml(dir / "original.mesh", dir);
  for (const ob::VersionTraits& v : ob::AllVersions()) {
    if (!v.writable) continue;
    for (ByteOrder order : {ByteOrder::kLittle, ByteOrder::kBig}) {
      SCOPED_TRACE(std::string(v.header) + (order == ByteOrder::kBig ? " big" : " little"));
      Diagnostics diag;
      fs::path out = dir / "ours.mesh";
      testing::WriteBytes(out, WriteOrDie(a, v.header, order, diag));
      std::string xml = OgreXml(out, dir);
      // v1.40 and v1.30 readers force the distance_sphere strategy; our writer says so.
      if (diag.Names("lod_strategy")) {
        std::string from = "strategy=\"distance_box\"", to = "strategy=\"distance_sphere\"";
        std::string e = expected;
        for (std::size_t at; (at = e.find(from)) != std::string::npos;)
          e.replace(at, from.size(), to);
        EXPECT_EQ(xml, e);
      } else {
        EXPECT_TRUE(testing::NamedParts(diag).empty());
        EXPECT_EQ(xml, expected);
      }
    }
  }
}

TEST_P(OgreTools, AssimpReadsOurVersion18WithTheSameFaceCount) {
  testing::TempDir dir;
  model::Asset a = ReadOrDie(testing::ReadBytes(GetParam()));
  std::uint64_t faces = 0;
  for (const model::SubMesh& sm : a.submeshes)
    if (sm.operation_or_default() == model::kTriangleList) faces += sm.index.indices.size() / 3;
  if (faces == 0) GTEST_SKIP() << "no indexed triangle lists (assimp reads none)";
  if (!OgreCanRead(GetParam())) GTEST_SKIP() << "assimp 5.2 knows no element types above 34";
  Diagnostics diag;
  fs::path out = dir / "ours.mesh";
  testing::WriteBytes(out, WriteOrDie(a, "[MeshSerializer_v1.8]", ByteOrder::kLittle, diag));
  testing::CommandResult r = testing::Run({"assimp", "info", out.string(), "-r"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  // The summary line "Faces:   2880" (parsed by hand: std::regex trips GCC 12's
  // -Wmaybe-uninitialized in the sanitizer build).
  std::size_t at = r.out.find("\nFaces:");
  ASSERT_NE(at, std::string::npos) << r.out;
  EXPECT_EQ(std::stoull(r.out.substr(at + 7)), faces) << r.out;
}

// What OgreMeshUpgrader changes by itself (measured, see docs/ogre-tools.md): it rebuilds edge
// lists (identical to the corpus ones; -e drops them, so it is used only where there are
// none), stores the submesh name table in hash-map order, and writes 0 as the value of
// generated LOD levels in v1.40/v1.30.
void ForgetUpgraderChanges(const std::string& target, model::Asset& expected, model::Asset& got) {
  auto by_index = [](model::SubMeshName x, model::SubMeshName y) {
    return std::tie(x.index, x.name) < std::tie(y.index, y.name);
  };
  if (expected.submesh_names && got.submesh_names) {
    std::sort(expected.submesh_names->begin(), expected.submesh_names->end(), by_index);
    std::sort(got.submesh_names->begin(), got.submesh_names->end(), by_index);
  }
  if ((target == "1.4" || target == "1.0") && expected.lod && got.lod)
    for (std::size_t i = 0; i < expected.lod->levels.size() && i < got.lod->levels.size(); ++i)
      if (!expected.lod->levels[i].manual) expected.lod->levels[i].value = got.lod->levels[i].value;
}

TEST_P(OgreTools, UpgraderFilesOfEveryVersionReadAsTheirSource) {
  if (!OgreCanRead(GetParam())) GTEST_SKIP() << "Ogre 1.12 cannot read this file";
  testing::TempDir dir;
  fs::path in = dir / "source.mesh";
  fs::copy_file(GetParam(), in);
  const model::Asset source = ReadOrDie(testing::ReadBytes(in));
  const std::vector<std::vector<std::string>> targets = {
      {"-V", "1.10"}, {"-V", "1.8"}, {"-V", "1.7"}, {"-V", "1.4"}, {"-V", "1.0"}, {"-E", "big"}};
  for (const auto& target : targets) {
    SCOPED_TRACE(target[0] + " " + target[1]);
    fs::path out = dir / "upgraded.mesh";
    std::vector<std::string> argv = {"OgreMeshUpgrader", "-r"};
    if (!source.edge_lists) argv.push_back("-e");
    argv.insert(argv.end(), target.begin(), target.end());
    argv.push_back(in.string());
    argv.push_back(out.string());
    testing::CommandResult r = testing::Run(argv, dir.path());
    ASSERT_EQ(r.exit_code, 0) << r.out;
    model::Asset upgraded = ReadOrDie(testing::ReadBytes(out));
    if (target[0] == "-E") {
      EXPECT_EQ(upgraded.source.byte_order, ByteOrder::kBig);
    }
    // Bring it to v1.100 little-endian with our writer; what our conversion names is
    // forgotten as in the version tests.
    Diagnostics diag;
    model::Asset back =
        ReadOrDie(WriteOrDie(upgraded, ob::LatestVersion().header, ByteOrder::kLittle, diag));
    model::Asset expected = source;
    std::set<std::string> named = testing::NamedParts(diag);
    // The tool's v1.40/v1.30 output has no strategy: readers force distance_sphere.
    if (target[1] == "1.4" || target[1] == "1.0") named.insert("lod_strategy");
    testing::ForgetNamedParts(named, expected, back);
    ForgetUpgraderChanges(target[1], expected, back);
    EXPECT_EQ(testing::AssetDifference(expected, back), "");
  }
}

std::string Name(const ::testing::TestParamInfo<fs::path>& info) {
  std::string s = info.param.filename().string();
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

INSTANTIATE_TEST_SUITE_P(Corpus, OgreTools, ::testing::ValuesIn(testing::CorpusFiles("ogre")),
                         Name);

}  // namespace
}  // namespace meshpress
