// SPDX-License-Identifier: GPL-3.0-or-later
// Every corpus .3ds is read with the counts assimp and lib3ds read; what the reader skips is
// a note, not a loss; the axis conversion is the exact rotation (x, y, z) -> (x, z, -y).
//
// What is comparable: assimp's raw import (`assimp info -r`) makes one mesh per (object,
// material), like our submeshes, and unshares every vertex (its "Vertices" is 3 x faces), so
// faces, meshes, vertices = 3 x triangles and the names of the used materials are compared
// with it. lib3ds keeps the file's vertex lists, so objects, point, texel and face counts,
// faces per material and the material definitions are compared with it. Our submesh vertex
// counts (vertices split where normals differ) have no counterpart in either.
#include <gtest/gtest.h>

#include <set>

#include "formats/max3ds/max3ds.h"
#include "tests/max3ds_testing.h"
#include "tests/test_util.h"

namespace meshpress {
namespace {

namespace m3 = formats::max3ds;

std::vector<std::filesystem::path> ValidFiles() {
  std::vector<std::filesystem::path> files;
  for (const auto& f : testing::CorpusFiles("3ds"))
    if (f.filename() != "invalid_empty.3ds") files.push_back(f);
  return files;
}

class Max3dsCorpus : public ::testing::TestWithParam<std::filesystem::path> {};

TEST_P(Max3dsCorpus, CountsMatchAssimp) {
  const auto bytes = testing::ReadBytes(GetParam());
  Diagnostics diag;
  Result<model::Asset> a = m3::Read(bytes, diag);
  ASSERT_TRUE(a.ok()) << a.status().ToString();
  EXPECT_EQ(testing::Invalidity(*a), "");
  testing::AssimpInfo ai = testing::RunAssimpInfo(GetParam());
  ASSERT_TRUE(ai.ok) << ai.error;
  const model::AssetStats stats = model::ComputeStats(*a);
  EXPECT_EQ(stats.triangles, ai.faces);
  EXPECT_EQ(3 * stats.triangles, ai.vertices);
  EXPECT_EQ(a->submeshes.size(), ai.meshes);
  // assimp lists the materials faces use, its default one named "%%%DEFAULT".
  std::set<std::string> ours, theirs(ai.material_names.begin(), ai.material_names.end());
  for (const model::SubMesh& sm : a->submeshes)
    ours.insert(sm.material == m3::kDefaultMaterial ? "%%%DEFAULT" : sm.material);
  EXPECT_EQ(ours, theirs);
  EXPECT_EQ(ours.size(), ai.materials);
}

TEST_P(Max3dsCorpus, CountsMatchLib3ds) {
  ASSERT_FALSE(testing::Lib3dsOracle().empty()) << "lib3ds oracle not built (lib3ds-dev)";
  const auto bytes = testing::ReadBytes(GetParam());
  Diagnostics diag;
  std::vector<m3::ObjectInfo> objects;
  m3::ReadOptions o;
  o.objects = &objects;
  Result<model::Asset> a = m3::Read(bytes, diag, o);
  ASSERT_TRUE(a.ok()) << a.status().ToString();
  testing::Lib3dsInfo li = testing::RunLib3ds(GetParam());
  ASSERT_TRUE(li.ok) << li.error;
  ASSERT_EQ(objects.size(), li.meshes.size());
  for (std::size_t i = 0; i < objects.size(); ++i) {
    EXPECT_EQ(objects[i].name, li.meshes[i].name);
    EXPECT_EQ(objects[i].points, li.meshes[i].points) << objects[i].name;
    EXPECT_EQ(objects[i].tex_verts, li.meshes[i].texels) << objects[i].name;
    EXPECT_EQ(objects[i].faces, li.meshes[i].faces) << objects[i].name;
    EXPECT_EQ(objects[i].faces_kept, objects[i].faces) << "corpus files have no bad faces";
  }
  // Faces per material of every object: lib3ds names ungrouped faces "".
  std::vector<std::pair<std::string, std::uint64_t>> ours, theirs;
  for (const model::SubMesh& sm : a->submeshes)
    ours.push_back(
        {sm.material == m3::kDefaultMaterial ? "" : sm.material, sm.index.indices.size() / 3});
  for (const testing::Lib3dsMesh& m : li.meshes)
    theirs.insert(theirs.end(), m.groups.begin(), m.groups.end());
  EXPECT_EQ(ours, theirs);
  // Material definitions: names and diffuse textures.
  std::multiset<std::pair<std::string, std::string>> defs,
      lib_defs(li.materials.begin(), li.materials.end());
  for (const model::EmbeddedMaterial& m : a->materials)
    defs.insert({m.name, m.texture.value_or("")});
  EXPECT_EQ(defs, lib_defs);
}

// Lights, cameras, the keyframer and unknown chunks are notes: the corpus loses no geometry.
TEST_P(Max3dsCorpus, ReadsWithoutLossAndNamesWhatItSkips) {
  const auto bytes = testing::ReadBytes(GetParam());
  Diagnostics diag;
  Result<model::Asset> a = m3::Read(bytes, diag);
  ASSERT_TRUE(a.ok()) << a.status().ToString();
  for (const Warning& w : diag.warnings()) EXPECT_FALSE(w.loss) << w.part << ": " << w.message;
  EXPECT_EQ(a->source.format, "3ds");
  ASSERT_TRUE(a->submesh_names.has_value());
  ASSERT_TRUE(a->bounds.has_value());
  // Every corpus file but fels.3ds carries a keyframer; the note says so.
  if (GetParam().filename() != "fels.3ds") {
    EXPECT_TRUE(diag.Names("keyframer"));
  }
  const std::string name = GetParam().filename().string();
  if (name.find("Camera") != std::string::npos) {
    EXPECT_TRUE(diag.Names("cameras"));
  }
}

// The reader rotates by (x, y, z) -> (x, z, -y) exactly and flips v; without the conversion
// the values are the file's.
TEST_P(Max3dsCorpus, AxisConversionIsTheExactRotation) {
  const auto bytes = testing::ReadBytes(GetParam());
  Diagnostics diag;
  m3::ReadOptions raw_options;
  raw_options.axis_conversion = false;
  Result<model::Asset> raw = m3::Read(bytes, diag, raw_options);
  Result<model::Asset> conv = m3::Read(bytes, diag);
  ASSERT_TRUE(raw.ok() && conv.ok());
  ASSERT_EQ(raw->submeshes.size(), conv->submeshes.size());
  for (std::size_t s = 0; s < raw->submeshes.size(); ++s) {
    auto r = testing::Corners(*raw, s), c = testing::Corners(*conv, s);
    ASSERT_EQ(r.size(), c.size());
    for (std::size_t i = 0; i < r.size(); ++i) {
      EXPECT_EQ(Float32(c[i].position[0]), Float32(r[i].position[0]));
      EXPECT_EQ(Float32(c[i].position[1]), Float32(r[i].position[2]));
      EXPECT_EQ(Float32(c[i].position[2]), Float32(-r[i].position[1]));
      EXPECT_EQ(Float32(c[i].normal[1]), Float32(r[i].normal[2]));
      EXPECT_EQ(Float32(c[i].normal[2]), Float32(-r[i].normal[1]));
      ASSERT_EQ(c[i].has_uv, r[i].has_uv);
      if (!c[i].has_uv) continue;
      EXPECT_EQ(Float32(c[i].uv[0]), Float32(r[i].uv[0]));
      EXPECT_EQ(Float32(c[i].uv[1]), Float32(static_cast<float>(1.0 - r[i].uv[1])));
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Files, Max3dsCorpus, ::testing::ValuesIn(ValidFiles()), [](const auto& p) {
  std::string n = p.param.stem().string();
  for (char& c : n)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
});

TEST(Max3dsCorpusEmpty, EmptyFileIsAClearError) {
  const auto bytes = testing::ReadBytes(testing::CorpusFile("3ds", "invalid_empty.3ds"));
  ASSERT_TRUE(bytes.empty());
  Diagnostics diag;
  Result<model::Asset> a = m3::Read(bytes, diag);
  ASSERT_FALSE(a.ok());
  EXPECT_EQ(a.status().code(), ErrorCode::kInvalidInput);
  EXPECT_NE(a.status().message().find("empty"), std::string::npos) << a.status().ToString();
  EXPECT_EQ(a.status().location(), "offset 0x0");
  // Both real clients refuse it too.
  EXPECT_FALSE(testing::RunAssimpInfo(testing::CorpusFile("3ds", "invalid_empty.3ds")).ok);
  if (!testing::Lib3dsOracle().empty()) {
    EXPECT_FALSE(testing::RunLib3ds(testing::CorpusFile("3ds", "invalid_empty.3ds")).ok);
  }
}

}  // namespace
}  // namespace meshpress
