// SPDX-License-Identifier: GPL-3.0-or-later
// Writing .3ds: .3ds -> .mesh -> .3ds -> .mesh keeps positions bit-exact, UVs, faces and
// material names; our files are read by assimp and lib3ds with our counts; meshes beyond
// 65,535 vertices are split into valid objects; .3ds -> .3ds keeps masks and face flags.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <set>
#include <sstream>

#include "formats/max3ds/max3ds.h"
#include "formats/max3ds/smoothing.h"
#include "formats/ogre_binary/ogre_binary.h"
#include "src/model/vertex_format.h"
#include "tests/max3ds_testing.h"
#include "tests/test_util.h"

namespace meshpress {
namespace {

namespace m3 = formats::max3ds;
namespace ob = formats::ogre_binary;

std::vector<std::filesystem::path> ValidFiles() {
  std::vector<std::filesystem::path> files;
  for (const auto& f : testing::CorpusFiles("3ds"))
    if (f.filename() != "invalid_empty.3ds") files.push_back(f);
  return files;
}

template <typename T>
T Must(Result<T> r) {
  EXPECT_TRUE(r.ok()) << r.status().ToString();
  return r.ok() ? std::move(r).value() : T{};
}

// UV after two v flips (v -> 1 - v in float, twice): exact for v in [0.5, 1], else within
// one rounding of 1 - v.
bool UvClose(float a, float b) {
  return std::fabs(double{a} - b) <= 1e-7 * std::max(1.0, std::fabs(double{a}));
}

class Max3dsRoundTrip : public ::testing::TestWithParam<std::filesystem::path> {};

TEST_P(Max3dsRoundTrip, ThroughOgreMeshKeepsPositionsUvsFacesAndMaterials) {
  Diagnostics d1;
  model::Asset a = Must(m3::Read(testing::ReadBytes(GetParam()), d1));
  Diagnostics d2;
  model::Asset mesh1 = Must(ob::Read(Must(ob::Write(a, {}, d2)), d2));
  Diagnostics d3;
  std::vector<std::uint8_t> second = Must(m3::Write(mesh1, {}, d3));
  // The normals the first read made from the smoothing groups are all expressible again.
  EXPECT_FALSE(d3.Names("normals")) << d3.warnings().front().message;
  EXPECT_FALSE(d3.HasLoss()) << d3.warnings().front().part;
  Diagnostics d4;
  model::Asset b = Must(m3::Read(second, d4));
  model::Asset mesh2 = Must(ob::Read(Must(ob::Write(b, {}, d4)), d4));

  ASSERT_EQ(mesh1.submeshes.size(), mesh2.submeshes.size());
  ASSERT_EQ(a.submeshes.size(), mesh2.submeshes.size());
  for (std::size_t s = 0; s < mesh1.submeshes.size(); ++s) {
    EXPECT_EQ(mesh1.submeshes[s].material, mesh2.submeshes[s].material);
    EXPECT_EQ(a.submeshes[s].material, mesh2.submeshes[s].material);
    auto x = testing::Corners(mesh1, s), y = testing::Corners(mesh2, s);
    ASSERT_EQ(x.size(), y.size()) << "submesh " << s;
    for (std::size_t i = 0; i < x.size(); ++i) {
      for (int k = 0; k < 3; ++k)
        ASSERT_EQ(Float32(x[i].position[k]), Float32(y[i].position[k]))
            << "submesh " << s << " corner " << i;
      EXPECT_EQ(x[i].has_uv, y[i].has_uv);
      EXPECT_TRUE(UvClose(x[i].uv[0], y[i].uv[0]) && UvClose(x[i].uv[1], y[i].uv[1]))
          << x[i].uv[1] << " vs " << y[i].uv[1];
      EXPECT_TRUE(m3::SameDirection(x[i].normal, y[i].normal)) << "submesh " << s << " " << i;
    }
  }
  ASSERT_TRUE(mesh2.submesh_names.has_value());
  EXPECT_EQ(*a.submesh_names, *mesh2.submesh_names);
}

// .3ds -> .3ds uses the stored masks and face flags and keeps the material definitions.
TEST_P(Max3dsRoundTrip, DirectRewriteKeepsMasksFlagsAndMaterials) {
  Diagnostics d1;
  model::Asset a = Must(m3::Read(testing::ReadBytes(GetParam()), d1));
  Diagnostics d2;
  model::Asset b = Must(m3::Read(Must(m3::Write(a, {}, d2)), d2));
  EXPECT_FALSE(d2.HasLoss());
  ASSERT_EQ(a.submeshes.size(), b.submeshes.size());
  for (std::size_t s = 0; s < a.submeshes.size(); ++s) {
    EXPECT_EQ(a.submeshes[s].smoothing_groups, b.submeshes[s].smoothing_groups);
    EXPECT_EQ(a.submeshes[s].face_flags, b.submeshes[s].face_flags);
    auto x = testing::Corners(a, s), y = testing::Corners(b, s);
    ASSERT_EQ(x.size(), y.size());
    for (std::size_t i = 0; i < x.size(); ++i)
      for (int k = 0; k < 3; ++k) EXPECT_EQ(Float32(x[i].position[k]), Float32(y[i].position[k]));
  }
  // Definitions: the file's, plus the default material when faces used it.
  std::vector<model::EmbeddedMaterial> expected = a.materials;
  bool uses_default = false;
  for (const model::SubMesh& sm : a.submeshes) uses_default |= sm.material == m3::kDefaultMaterial;
  ASSERT_GE(b.materials.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(b.materials[i].name, expected[i].name);
    EXPECT_EQ(b.materials[i].texture, expected[i].texture);
    if (expected[i].diffuse) {
      EXPECT_EQ(b.materials[i].diffuse, expected[i].diffuse);
    }
  }
  EXPECT_EQ(b.materials.size(), expected.size() + (uses_default ? 1 : 0));
}

// Our output, read by assimp and lib3ds, has the counts our reader finds in it.
TEST_P(Max3dsRoundTrip, OurFilesAreReadByAssimpAndLib3ds) {
  Diagnostics diag;
  model::Asset a = Must(m3::Read(testing::ReadBytes(GetParam()), diag));
  testing::TempDir dir;
  const auto path = dir / "out.3ds";
  testing::WriteBytes(path, Must(m3::Write(a, {}, diag)));
  std::vector<m3::ObjectInfo> objects;
  m3::ReadOptions o;
  o.objects = &objects;
  Diagnostics rdiag;
  model::Asset b = Must(m3::Read(testing::ReadBytes(path), rdiag, o));
  EXPECT_EQ(model::ComputeStats(b).triangles, model::ComputeStats(a).triangles);

  testing::AssimpInfo ai = testing::RunAssimpInfo(path);
  ASSERT_TRUE(ai.ok) << ai.error;
  EXPECT_EQ(ai.faces, model::ComputeStats(b).triangles);
  EXPECT_EQ(ai.meshes, b.submeshes.size());
  std::set<std::string> used;
  for (const model::SubMesh& sm : b.submeshes) used.insert(sm.material);
  EXPECT_EQ(std::set<std::string>(ai.material_names.begin(), ai.material_names.end()), used);

  ASSERT_FALSE(testing::Lib3dsOracle().empty());
  testing::Lib3dsInfo li = testing::RunLib3ds(path);
  ASSERT_TRUE(li.ok) << li.error;
  ASSERT_EQ(li.meshes.size(), objects.size());
  for (std::size_t i = 0; i < objects.size(); ++i) {
    EXPECT_EQ(li.meshes[i].name, objects[i].name);
    EXPECT_EQ(li.meshes[i].points, objects[i].points);
    EXPECT_EQ(li.meshes[i].texels, objects[i].tex_verts);
    EXPECT_EQ(li.meshes[i].faces, objects[i].faces);
    for (const auto& [material, n] : li.meshes[i].groups) EXPECT_FALSE(material.empty());
  }
  EXPECT_EQ(li.materials.size(), b.materials.size());
}

INSTANTIATE_TEST_SUITE_P(Files, Max3dsRoundTrip, ::testing::ValuesIn(ValidFiles()),
                         [](const auto& p) {
                           std::string n = p.param.stem().string();
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

// A 400 x 260 grid (104,000 vertices, 206,742 triangles, 32-bit indices) on a sphere cap,
// with smooth normals and UVs, in one submesh with a long name.
model::Asset BigGrid() {
  const int nx = 400, ny = 260;
  model::Asset a;
  a.source.format = "test";
  model::SubMesh& sm = a.submeshes.emplace_back();
  sm.material = "a_material_name_longer_than_sixteen";
  sm.operation = model::kTriangleList;
  model::VertexData& vd = sm.geometry.emplace();
  vd.vertex_count = nx * ny;
  vd.elements = {{0, model::kFloat3, model::kPosition, 0, 0},
                 {0, model::kFloat3, model::kNormal, 12, 0},
                 {0, model::kFloat2, model::kTexCoord, 24, 0}};
  model::VertexBuffer& b = vd.buffers.emplace_back();
  b.vertex_size = 32;
  b.data.resize(std::size_t{32} * vd.vertex_count);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double th = 0.2 + 1.2 * i / (nx - 1), ph = 0.3 + 1.0 * j / (ny - 1);
      const float n[3] = {static_cast<float>(std::cos(th) * std::sin(ph)),
                          static_cast<float>(std::cos(ph)),
                          static_cast<float>(std::sin(th) * std::sin(ph))};
      const float p[3] = {10 * n[0], 10 * n[1], 10 * n[2]};
      const float uv[2] = {static_cast<float>(i) / (nx - 1), static_cast<float>(j) / (ny - 1)};
      std::uint8_t* out = b.data.data() + std::size_t{32} * (j * nx + i);
      std::memcpy(out, p, 12);
      std::memcpy(out + 12, n, 12);
      std::memcpy(out + 24, uv, 8);
    }
  sm.index.is_32bit = true;
  for (int j = 0; j + 1 < ny; ++j)
    for (int i = 0; i + 1 < nx; ++i) {
      const std::uint32_t v = j * nx + i;
      sm.index.indices.insert(sm.index.indices.end(),
                              {v, v + nx, v + 1, v + 1, v + nx, v + nx + 1});
    }
  a.submesh_names.emplace().push_back({0, "a_very_long_object_name"});
  return a;
}

TEST(Max3dsWriter, BigMeshIsSplitIntoValidObjects) {
  const model::Asset a = BigGrid();
  Diagnostics diag;
  std::vector<std::uint8_t> bytes = Must(m3::Write(a, {}, diag));
  EXPECT_TRUE(diag.Names("split_objects"));
  EXPECT_TRUE(diag.Names("names"));  // the material name was cut to 16 characters
  std::vector<m3::ObjectInfo> objects;
  m3::ReadOptions o;
  o.objects = &objects;
  Diagnostics rdiag;
  model::Asset b = Must(m3::Read(bytes, rdiag, o));
  EXPECT_FALSE(rdiag.HasLoss());
  EXPECT_EQ(testing::Invalidity(b), "");
  ASSERT_GE(objects.size(), 2u);
  std::set<std::string> names;
  std::uint64_t faces = 0;
  for (const m3::ObjectInfo& obj : objects) {
    EXPECT_LE(obj.points, 65535u);
    EXPECT_LE(obj.faces, 65535u);
    EXPECT_EQ(obj.tex_verts, obj.points);
    EXPECT_EQ(obj.faces_kept, obj.faces);
    EXPECT_LE(obj.name.size(), 10u);
    EXPECT_TRUE(names.insert(obj.name).second) << "duplicate object name " << obj.name;
    faces += obj.faces;
  }
  EXPECT_EQ(faces, a.submeshes[0].index.indices.size() / 3);
  for (const model::SubMesh& sm : b.submeshes) EXPECT_EQ(sm.material, "a_material_name_");

  // Every triangle is still there with its exact corner positions (Y-up -> Z-up -> Y-up).
  std::multiset<std::array<std::uint32_t, 9>> before, after;
  auto add = [](const model::Asset& x, std::multiset<std::array<std::uint32_t, 9>>& out) {
    for (std::size_t s = 0; s < x.submeshes.size(); ++s) {
      auto c = testing::Corners(x, s);
      for (std::size_t i = 0; i + 2 < c.size(); i += 3) {
        std::array<std::uint32_t, 9> key;
        for (int k = 0; k < 9; ++k) key[k] = Float32(c[i + k / 3].position[k % 3]).bits();
        out.insert(key);
      }
    }
  };
  add(a, before);
  add(b, after);
  EXPECT_TRUE(before == after);

  testing::TempDir dir;
  testing::WriteBytes(dir / "big.3ds", bytes);
  testing::AssimpInfo ai = testing::RunAssimpInfo(dir / "big.3ds");
  ASSERT_TRUE(ai.ok) << ai.error;
  EXPECT_EQ(ai.faces, faces);
  ASSERT_FALSE(testing::Lib3dsOracle().empty());
  testing::Lib3dsInfo li = testing::RunLib3ds(dir / "big.3ds");
  ASSERT_TRUE(li.ok) << li.error;
  ASSERT_EQ(li.meshes.size(), objects.size());
  for (std::size_t i = 0; i < objects.size(); ++i) {
    EXPECT_EQ(li.meshes[i].points, objects[i].points);
    EXPECT_EQ(li.meshes[i].faces, objects[i].faces);
  }
}

// An Ogre mesh from the corpus (shared geometry, several submeshes) becomes a .3ds file that
// assimp reads with the same triangle count.
TEST(Max3dsWriter, OgreCorpusMeshesAreWritten) {
  for (const char* name : {"models_ogrehead.mesh", "models_robot.mesh", "models_ninja.mesh",
                           "models_knot.mesh", "models_RZR-002.mesh", "testmirroreduvmesh.mesh"}) {
    Diagnostics diag;
    model::Asset a = Must(ob::Read(testing::ReadBytes(testing::CorpusFile("ogre", name)), diag));
    Diagnostics wdiag;
    std::vector<std::uint8_t> bytes = Must(m3::Write(a, {}, wdiag));
    testing::TempDir dir;
    testing::WriteBytes(dir / "o.3ds", bytes);
    Diagnostics rdiag;
    model::Asset b = Must(m3::Read(bytes, rdiag));
    EXPECT_EQ(model::ComputeStats(b).triangles, model::ComputeStats(a).triangles) << name;
    testing::AssimpInfo ai = testing::RunAssimpInfo(dir / "o.3ds");
    ASSERT_TRUE(ai.ok) << ai.error;
    EXPECT_EQ(ai.faces, model::ComputeStats(a).triangles) << name;
    if (std::string(name) == "models_robot.mesh") {
      EXPECT_TRUE(wdiag.Names("bone_assignments"));
    }
    if (std::string(name) == "testmirroreduvmesh.mesh") {
      EXPECT_TRUE(wdiag.Names("tangents"));
    }
    // Positions come back exactly (shared geometry included), as a multiset of triangles.
    std::multiset<std::array<std::uint32_t, 9>> before, after;
    for (auto [x, out] : {std::pair{&a, &before}, std::pair{&b, &after}})
      for (std::size_t s = 0; s < x->submeshes.size(); ++s) {
        auto c = testing::Corners(*x, s);
        for (std::size_t i = 0; i + 2 < c.size(); i += 3) {
          std::array<std::uint32_t, 9> key;
          for (int k = 0; k < 9; ++k) key[k] = Float32(c[i + k / 3].position[k % 3]).bits();
          out->insert(key);
        }
      }
    EXPECT_TRUE(before == after) << name;
  }
}

// A point cloud has nothing .3ds can hold: the writer refuses with a warning naming it.
TEST(Max3dsWriter, PointListsAreSkippedAndNothingIsAnError) {
  Diagnostics diag;
  model::Asset a =
      Must(ob::Read(testing::ReadBytes(testing::CorpusFile("ogre", "models_lego.mesh")), diag));
  Diagnostics wdiag;
  Result<std::vector<std::uint8_t>> r = m3::Write(a, {}, wdiag);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), ErrorCode::kProcessing);
  EXPECT_TRUE(wdiag.Names("submeshes"));
}

// Strips and fans become lists with the same triangles (strip winding alternates).
TEST(Max3dsWriter, StripsAndFansBecomeLists) {
  model::Asset a;
  for (std::uint16_t op : {model::kTriangleStrip, model::kTriangleFan}) {
    model::SubMesh& sm = a.submeshes.emplace_back();
    sm.material = op == model::kTriangleStrip ? "strip" : "fan";
    sm.operation = op;
    model::VertexData& vd = sm.geometry.emplace();
    vd.vertex_count = 5;
    vd.elements = {{0, model::kFloat3, model::kPosition, 0, 0}};
    model::VertexBuffer& b = vd.buffers.emplace_back();
    b.vertex_size = 12;
    const float p[15] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 0, 2, 0};
    b.data.resize(sizeof p);
    std::memcpy(b.data.data(), p, sizeof p);
    sm.index.indices = {0, 1, 2, 3, 4};
  }
  Diagnostics diag;
  m3::WriteOptions o;
  o.axis_conversion = false;
  std::vector<std::uint8_t> bytes = Must(m3::Write(a, o, diag));
  EXPECT_TRUE(diag.Names("operation"));
  m3::ReadOptions ro;
  ro.axis_conversion = false;
  model::Asset b = Must(m3::Read(bytes, diag, ro));
  ASSERT_EQ(b.submeshes.size(), 2u);
  auto strip = testing::Corners(b, 0), fan = testing::Corners(b, 1);
  ASSERT_EQ(strip.size(), 9u);
  ASSERT_EQ(fan.size(), 9u);
  // Strip 0 1 2 3 4 -> (0 1 2) (2 1 3) (2 3 4); fan -> (0 1 2) (0 2 3) (0 3 4).
  const float sx[9] = {0, 1, 0, 0, 1, 1, 0, 1, 0}, sy[9] = {0, 0, 1, 1, 0, 1, 1, 1, 2};
  const float fx[9] = {0, 1, 0, 0, 0, 1, 0, 1, 0}, fy[9] = {0, 0, 1, 0, 1, 1, 0, 1, 2};
  for (int i = 0; i < 9; ++i) {
    EXPECT_EQ(strip[i].position[0], sx[i]) << i;
    EXPECT_EQ(strip[i].position[1], sy[i]) << i;
    EXPECT_EQ(fan[i].position[0], fx[i]) << i;
    EXPECT_EQ(fan[i].position[1], fy[i]) << i;
  }
}

}  // namespace
}  // namespace meshpress

namespace meshpress {
namespace {

// Bounding box of the "v" lines of an OBJ file assimp exported (node transforms applied).
std::array<double, 6> ObjBounds(const std::filesystem::path& obj) {
  std::array<double, 6> b{1e300, 1e300, 1e300, -1e300, -1e300, -1e300};
  std::istringstream in(testing::ReadText(obj));
  std::string line;
  while (std::getline(in, line)) {
    if (!line.starts_with("v ")) continue;
    std::istringstream v(line.substr(2));
    double p[3];
    v >> p[0] >> p[1] >> p[2];
    for (int k = 0; k < 3; ++k) {
      b[k] = std::min(b[k], p[k]);
      b[k + 3] = std::max(b[k + 3], p[k]);
    }
  }
  return b;
}

// assimp places the geometry of our file where it places the original's: world-space
// vertices with identity MESH_MATRIX and identity keyframer tracks (3ds-format.md 7). The
// two animated files are left out: their keyframer does not compose to their stored
// vertices (3ds-format.md 7 names exactly these two), so assimp moves their originals.
TEST(Max3dsWriter, AssimpPlacesOurGeometryLikeTheOriginal) {
  for (const auto& file : ValidFiles()) {
    const std::string name = file.filename().string();
    if (name == "RotatingCube.3DS" || name == "CameraRollAnimWithChildObject.3ds") continue;
    Diagnostics diag;
    model::Asset a = Must(m3::Read(testing::ReadBytes(file), diag));
    testing::TempDir dir;
    testing::WriteBytes(dir / "ours.3ds", Must(m3::Write(a, {}, diag)));
    auto r1 = testing::Run({"assimp", "export", file.string(), (dir / "orig.obj").string()});
    auto r2 = testing::Run(
        {"assimp", "export", (dir / "ours.3ds").string(), (dir / "ours.obj").string()});
    ASSERT_EQ(r1.exit_code, 0) << r1.out << r1.err;
    ASSERT_EQ(r2.exit_code, 0) << r2.out << r2.err;
    const auto b1 = ObjBounds(dir / "orig.obj"), b2 = ObjBounds(dir / "ours.obj");
    for (int k = 0; k < 6; ++k)
      EXPECT_NEAR(b1[k], b2[k], 1e-4 * std::max(1.0, std::fabs(b1[k]))) << name << " " << k;
  }
}

}  // namespace
}  // namespace meshpress
