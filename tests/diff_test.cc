// SPDX-License-Identifier: GPL-3.0-or-later
// meshpress diff: identical meshes are at distance 0; a moved vertex, a shifted UV, a deleted
// submesh or a renamed material are found and named; the picture shows where.
#include "src/diff/diff.h"

#include <gtest/gtest.h>
#include <stb/stb_image.h>

#include <cmath>
#include <random>

#include "formats/ogre_binary/ogre_binary.h"
#include "formats/ogre_xml/ogre_xml.h"
#include "samples/sample_meshes.h"
#include "src/diff/render.h"
#include "src/merge/merge.h"
#include "src/model/vertex_format.h"
#include "tests/test_util.h"

namespace meshpress {
namespace {

namespace fs = std::filesystem;

model::Asset ReadMesh(const fs::path& p) {
  Diagnostics diag;
  Result<model::Asset> a = formats::ogre_binary::Read(testing::ReadBytes(p), diag);
  if (!a.ok()) ADD_FAILURE() << a.status().ToString();
  return a.ok() ? std::move(a).value() : model::Asset{};
}

diff::DiffOptions Fast() {
  diff::DiffOptions o;
  o.samples = 20000;
  return o;
}

// Moves vertex `v` of submesh `s` by `distance` along the normal of the triangles around it
// (computed from positions), and returns where it went.
diff::Vec3 MoveVertex(model::Asset& a, std::size_t s, std::uint32_t v, double distance) {
  model::SubMesh& sm = a.submeshes[s];
  model::VertexData& g = sm.use_shared_vertices ? *a.shared_geometry : *sm.geometry;
  const model::VertexElement* pos = g.FindElement(model::kPosition);
  auto at = [&](std::uint32_t i) {
    auto d = model::DecodeElement(pos->type, g.ElementBytes(*pos, i));
    return diff::Vec3{d[0], d[1], d[2]};
  };
  diff::Vec3 n = {0, 0, 0};
  const auto& idx = sm.index.indices;
  for (std::size_t i = 0; i + 2 < idx.size(); i += 3)
    for (int k = 0; k < 3; ++k)
      if (idx[i + k] == v) {
        diff::Vec3 p0 = at(idx[i]), p1 = at(idx[i + 1]), p2 = at(idx[i + 2]);
        diff::Vec3 e1 = {p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]};
        diff::Vec3 e2 = {p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]};
        double c[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                       e1[0] * e2[1] - e1[1] * e2[0]};
        double len = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
        if (len > 0)
          for (int j = 0; j < 3; ++j) n[j] += c[j] / len;
      }
  double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  diff::Vec3 p = at(v);
  std::array<double, 4> moved = {p[0], p[1], p[2], 1};
  for (int j = 0; j < 3; ++j) moved[j] += distance * (len > 0 ? n[j] / len : (j == 1 ? 1 : 0));
  model::EncodeElement(pos->type, moved, g.ElementBytes(*pos, v));
  auto d = model::DecodeElement(pos->type, g.ElementBytes(*pos, v));
  return {d[0], d[1], d[2]};
}

TEST(Diff, AMeshAgainstItselfAndItsXmlIsAtDistanceZero) {
  for (const char* name : {"models_facial.mesh", "models_ogrehead.mesh", "models_knot.mesh"}) {
    model::Asset a = ReadMesh(testing::CorpusFile("ogre", name));
    diff::DiffReport self = diff::Diff(a, a, Fast());
    EXPECT_EQ(self.hausdorff, 0.0) << name;
    EXPECT_TRUE(self.equivalent) << name;
    EXPECT_TRUE(self.structure.empty()) << name;
    Diagnostics diag;
    Result<model::Asset> x =
        formats::ogre_xml::Read(formats::ogre_xml::Write(a, diag).value(), diag);
    ASSERT_TRUE(x.ok());
    diff::DiffReport xml = diff::Diff(a, *x, Fast());
    EXPECT_EQ(xml.hausdorff, 0.0) << name;
    EXPECT_EQ(xml.uv, 0.0) << name;
    EXPECT_TRUE(xml.equivalent) << name;
  }
}

// The diff is the optimizer's independent checker: an optimized mesh is the same surface
// with the same attributes, so it is equivalent at the default tolerances (1e-6 of the
// diagonal, attributes within 1e-6).
TEST(Diff, AnOptimizedMeshIsEquivalentToItsSource) {
  std::vector<std::pair<std::string, model::Asset>> inputs;
  inputs.emplace_back("bogie sample", samples::BogiePart(1));
  for (const char* name :
       {"models_tudorhouse.mesh", "PCZAppMedia_room_nxpz.mesh", "models_column.mesh"})
    inputs.emplace_back(name, ReadMesh(testing::CorpusFile("ogre", name)));
  for (auto& [name, a] : inputs) {
    model::Asset b = a;
    Diagnostics diag;
    Result<merge::MergeReport> m = merge::Optimize(b, {}, diag);
    ASSERT_TRUE(m.ok()) << name << ": " << m.status().ToString();
    diff::DiffReport r = diff::Diff(a, b, Fast());
    EXPECT_TRUE(r.geometry_equivalent)
        << name << ": hausdorff " << r.hausdorff << " of diagonal " << r.diagonal << ", uv " << r.uv
        << ", normal " << r.normal << ", colour " << r.colour;
    EXPECT_LE(r.hausdorff, 1e-6 * r.diagonal) << name;
    bool significant = false;
    for (const diff::StructuralChange& c : r.structure) significant |= c.significant;
    EXPECT_FALSE(significant) << name;
    if (name == "bogie sample") {
      EXPECT_LT(m->triangles_after, m->triangles_before / 5) << "the sample must really change";
    }
  }
}

TEST(Diff, AMovedVertexIsFoundWithItsDistanceAndPlace) {
  model::Asset a = samples::GridBox(2, 1, 0.5f, 8);
  model::Asset b = a;
  diff::Surface sa = diff::BuildSurface(a);
  const double move = 0.01 * sa.diagonal();
  // A vertex inside the +Z face (not on an edge of the box).
  std::uint32_t v = 0;
  const model::VertexData& g = *a.submeshes[0].geometry;
  for (std::uint32_t i = 0; i < g.vertex_count; ++i) {
    auto p = model::DecodeElement(model::kFloat3, g.ElementBytes(g.elements[0], i));
    if (p[2] == 0.25 && std::abs(p[0]) < 0.5 && std::abs(p[1]) < 0.3) {
      v = i;
      break;
    }
  }
  diff::Vec3 where = MoveVertex(b, 0, v, move);
  diff::DiffReport r = diff::Diff(a, b, Fast());
  EXPECT_FALSE(r.equivalent);
  EXPECT_NEAR(r.hausdorff, move, 0.01 * move);
  ASSERT_TRUE(r.worst.found);
  EXPECT_EQ(r.worst.side, 'B');
  EXPECT_EQ(r.worst.submesh, 0u);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(r.worst.position[k], where[k], 1e-6);
}

TEST(Diff, AShiftedUvIsNamed) {
  model::Asset a = samples::GridBox(2, 1, 0.5f, 4);
  model::Asset b = a;
  model::VertexData& g = *b.submeshes[0].geometry;
  const model::VertexElement& uv = g.elements[2];
  auto t = model::DecodeElement(uv.type, g.ElementBytes(uv, 7));
  t[0] += 0.05;
  model::EncodeElement(uv.type, t, g.ElementBytes(uv, 7));
  diff::DiffReport r = diff::Diff(a, b, Fast());
  EXPECT_EQ(r.hausdorff, 0.0);
  EXPECT_GT(r.uv, 1e-3);
  EXPECT_FALSE(r.equivalent);
}

TEST(Diff, DeletedSubmeshAndRenamedMaterialAreStructuralDifferences) {
  model::Asset a = ReadMesh(testing::CorpusFile("ogre", "PCZAppMedia_ROOM_NX.mesh"));
  model::Asset fewer = a;
  fewer.submeshes.pop_back();
  diff::DiffReport r = diff::Diff(a, fewer, Fast());
  EXPECT_FALSE(r.equivalent);
  ASSERT_FALSE(r.structure.empty());
  EXPECT_NE(r.structure[0].what.find("submesh count: 4 vs 3"), std::string::npos);
  EXPECT_TRUE(r.structure[0].significant);
  model::Asset renamed = a;
  renamed.submeshes[1].material = "Other";
  diff::DiffReport m = diff::Diff(a, renamed, Fast());
  EXPECT_FALSE(m.equivalent);
  EXPECT_TRUE(m.geometry_equivalent);
  ASSERT_EQ(m.structure.size(), 1u);
  EXPECT_EQ(m.structure[0].what, "material of submesh 1: 'Metal_Embossed' vs 'Other'");
}

// Sampling finds a single moved vertex on every corpus mesh: every vertex is a query point.
TEST(Diff, OneMovedVertexIsDetectedOnEveryCorpusMesh) {
  std::mt19937 rng(7);
  for (const fs::path& p : testing::CorpusFiles("ogre")) {
    model::Asset a = ReadMesh(p);
    diff::Surface s = diff::BuildSurface(a);
    if (s.triangles.empty()) continue;  // models_lego.mesh is a point cloud
    // A random triangle with area, and one of its corners.
    std::uniform_int_distribution<std::size_t> pick(0, s.triangles.size() - 1);
    std::size_t t = pick(rng);
    for (int tries = 0; tries < 1000 && diff::TriangleArea(s.triangles[t]) <= 0; ++tries)
      t = pick(rng);
    const diff::SurfaceTriangle& tri = s.triangles[t];
    model::Asset b = a;
    const double move = 0.01 * s.diagonal();
    MoveVertex(b, tri.submesh, tri.vertex[0], move);
    diff::DiffReport r = diff::Diff(a, b, Fast());
    EXPECT_FALSE(r.geometry_equivalent) << p.filename();
    EXPECT_GT(r.hausdorff, 0.1 * move) << p.filename();
    EXPECT_LE(r.hausdorff, move * 1.0001) << p.filename();
  }
}

TEST(Diff, PictureHasThreeViewsAndHeatOnlyWhereTheVertexMoved) {
  model::Asset a = samples::GridBox(2, 1, 0.5f, 8);
  model::Asset b = a;
  const model::VertexData& g = *a.submeshes[0].geometry;
  std::uint32_t v = 0;
  for (std::uint32_t i = 0; i < g.vertex_count; ++i) {
    auto p = model::DecodeElement(model::kFloat3, g.ElementBytes(g.elements[0], i));
    if (p[2] == 0.25 && std::abs(p[0] - 0.5) < 1e-6 && std::abs(p[1]) < 1e-6) v = i;
  }
  MoveVertex(b, 0, v, 0.05);
  testing::TempDir dir;
  Diagnostics diag;
  testing::WriteBytes(dir / "a.mesh", formats::ogre_binary::Write(a, {}, diag).value());
  testing::WriteBytes(dir / "b.mesh", formats::ogre_binary::Write(b, {}, diag).value());
  auto r = testing::Run({testing::MeshpressBinary(), "diff", (dir / "a.mesh").string(),
                         (dir / "b.mesh").string(), "--image", (dir / "d.png").string()});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  int w = 0, h = 0, n = 0;
  std::vector<std::uint8_t> png = testing::ReadBytes(dir / "d.png");
  unsigned char* px =
      stbi_load_from_memory(png.data(), static_cast<int>(png.size()), &w, &h, &n, 3);
  ASSERT_NE(px, nullptr);
  EXPECT_EQ(w, 768);
  EXPECT_EQ(h, 768);
  auto pixel = [&](int x, int y) { return px + (static_cast<std::size_t>(y) * w + x) * 3; };
  // Every panel draws something.
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) {
      int drawn = 0;
      for (int y = row * 256; y < row * 256 + 256; ++y)
        for (int x = col * 256; x < col * 256 + 256; ++x) {
          const unsigned char* c = pixel(x, y);
          drawn += !(c[0] == 255 && c[1] == 255 && c[2] == 255);
        }
      EXPECT_GT(drawn, 1000) << "panel " << row << "," << col;
    }
  // Front view, heat column: the moved vertex is at x = 0.5, y = 0 of the box (2 x 1), i.e.
  // a quarter of the way right of the centre. Hot there, cold far away.
  const double scale = 0.9 * 256 / 2.0;
  int vx = 512 + static_cast<int>(128 + 0.5 * scale), vy = 128;
  const unsigned char* hot = pixel(vx, vy);
  EXPECT_GT(hot[0], 150) << "red at the moved vertex";
  EXPECT_LT(hot[2], 100);
  const unsigned char* cold = pixel(512 + static_cast<int>(128 - 0.8 * scale), vy);
  EXPECT_LT(cold[0], 60) << "blue far from it";
  EXPECT_GT(cold[2], 100);
  // The before and after columns are grey, not heat coloured.
  const unsigned char* before = pixel(static_cast<int>(128 + 0.5 * scale), vy);
  EXPECT_EQ(before[0], before[1]);
  stbi_image_free(px);
}

TEST(Diff, CliExitCodesAndJson) {
  testing::TempDir dir;
  std::string cube = testing::CorpusFile("ogre", "models_cube.mesh").string();
  auto same = testing::Run({testing::MeshpressBinary(), "diff", cube, cube, "--json"});
  EXPECT_EQ(same.exit_code, 0) << same.err;
  for (const char* key : {"\"equivalent\": true", "\"hausdorff\": 0", "\"worst\": {",
                          "\"structure\": [", "\"submeshes\": [", "\"uv_deviation\": "})
    EXPECT_NE(same.out.find(key), std::string::npos) << key;
  testing::WriteBytes(dir / "bad.mesh", {1, 2, 3});
  EXPECT_EQ(testing::Run({testing::MeshpressBinary(), "diff", cube, (dir / "bad.mesh").string()})
                .exit_code,
            2);
  EXPECT_EQ(testing::Run({testing::MeshpressBinary(), "diff", (dir / "bad.mesh").string(), cube})
                .exit_code,
            2);
  EXPECT_EQ(
      testing::Run({testing::MeshpressBinary(), "diff", cube, (dir / "missing.mesh").string()})
          .exit_code,
      2);
  // A bigger tolerance makes a small move equivalent (a vertex inside a face of a grid box).
  Diagnostics diag;
  model::Asset a = samples::GridBox(2, 1, 0.5f, 8);
  model::Asset b = a;
  MoveVertex(b, 0, 40, 0.001);
  testing::WriteBytes(dir / "a.mesh", formats::ogre_binary::Write(a, {}, diag).value());
  testing::WriteBytes(dir / "moved.mesh", formats::ogre_binary::Write(b, {}, diag).value());
  std::string in = (dir / "a.mesh").string();
  EXPECT_EQ(testing::Run({testing::MeshpressBinary(), "diff", in, (dir / "moved.mesh").string()})
                .exit_code,
            1);
  auto loose = testing::Run({testing::MeshpressBinary(), "diff", in, (dir / "moved.mesh").string(),
                             "--tolerance", "0.002", "--attribute-tolerance", "0.01"});
  EXPECT_EQ(loose.exit_code, 0) << loose.out << loose.err;
}

}  // namespace
}  // namespace meshpress
