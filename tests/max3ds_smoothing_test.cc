// SPDX-License-Identifier: GPL-3.0-or-later
// Normals from smoothing groups against values computed by hand (3ds-format.md 6), read
// through the whole reader from hand-made files, and the writer's derivation of groups.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "formats/max3ds/max3ds.h"
#include "formats/max3ds/smoothing.h"
#include "src/model/vertex_format.h"
#include "tests/max3ds_testing.h"
#include "tests/test_util.h"

namespace meshpress {
namespace {

namespace m3 = formats::max3ds;
using N = std::array<float, 3>;

const float kR2 = static_cast<float>(1 / std::sqrt(2.0));
const float kR3 = static_cast<float>(1 / std::sqrt(3.0));

// Reads `mesh` without axis conversion, so normals are in the file's axes.
model::Asset ReadRaw(const testing::TestMesh& mesh) {
  Diagnostics diag;
  m3::ReadOptions o;
  o.axis_conversion = false;
  Result<model::Asset> a = m3::Read(testing::Build3ds({mesh}), diag, o);
  EXPECT_TRUE(a.ok()) << a.status().ToString();
  return a.ok() ? std::move(a).value() : model::Asset{};
}

void ExpectNormal(const N& got, const N& want, const std::string& what) {
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], want[k], 1e-6) << what << " component " << k;
}

// Two triangles folded by 90 degrees along the edge (0,0,0)-(1,0,0): face 0 lies in z = 0
// with normal +Z, face 1 in y = 0 with normal (B - A) x (C - A) = (-1,0,0) x (-1,0,1) = +Y.
testing::TestMesh Fold(std::uint32_t mask0, std::uint32_t mask1) {
  testing::TestMesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.faces = {{0, 1, 2}, {1, 0, 3}};
  m.masks = {mask0, mask1};
  return m;
}

TEST(Max3dsSmoothing, SharedBitSmoothsTheSharedEdge) {
  model::Asset a = ReadRaw(Fold(1, 1));
  auto c = testing::Corners(a, 0);
  ASSERT_EQ(c.size(), 6u);
  const N edge{0, kR2, kR2};  // normalise(+Z + +Y)
  ExpectNormal(c[0].normal, edge, "face 0 at (0,0,0)");
  ExpectNormal(c[1].normal, edge, "face 0 at (1,0,0)");
  ExpectNormal(c[2].normal, {0, 0, 1}, "face 0 at its own corner");
  ExpectNormal(c[3].normal, edge, "face 1 at (1,0,0)");
  ExpectNormal(c[4].normal, edge, "face 1 at (0,0,0)");
  ExpectNormal(c[5].normal, {0, 1, 0}, "face 1 at its own corner");
  // The edge vertices are shared, the others are their own: 4 vertices.
  EXPECT_EQ(a.submeshes[0].geometry->vertex_count, 4u);
  EXPECT_EQ(a.submeshes[0].smoothing_groups, (std::vector<std::uint32_t>{1, 1}));
}

TEST(Max3dsSmoothing, GroupsSharingABitSmooth) {
  model::Asset a = ReadRaw(Fold(0x3, 0x6));  // groups {1,2} and {2,3} share group 2
  auto c = testing::Corners(a, 0);
  ExpectNormal(c[0].normal, {0, kR2, kR2}, "shared bit 2");
}

TEST(Max3dsSmoothing, NoSharedBitIsAHardEdge) {
  model::Asset a = ReadRaw(Fold(1, 2));
  auto c = testing::Corners(a, 0);
  for (int i = 0; i < 3; ++i) ExpectNormal(c[i].normal, {0, 0, 1}, "face 0");
  for (int i = 3; i < 6; ++i) ExpectNormal(c[i].normal, {0, 1, 0}, "face 1");
  EXPECT_EQ(a.submeshes[0].geometry->vertex_count, 6u);  // edge vertices split
}

TEST(Max3dsSmoothing, MaskZeroIsFlat) {
  for (auto [m0, m1] : {std::pair<std::uint32_t, std::uint32_t>{0, 0}, {0, 1}, {1, 0}}) {
    model::Asset a = ReadRaw(Fold(m0, m1));
    auto c = testing::Corners(a, 0);
    for (int i = 0; i < 3; ++i) ExpectNormal(c[i].normal, {0, 0, 1}, "face 0");
    for (int i = 3; i < 6; ++i) ExpectNormal(c[i].normal, {0, 1, 0}, "face 1");
  }
  // No SMOOTH_GROUP chunk at all: every mask is 0.
  testing::TestMesh m = Fold(0, 0);
  m.masks.clear();
  auto c = testing::Corners(ReadRaw(m), 0);
  ExpectNormal(c[0].normal, {0, 0, 1}, "no chunk");
  ExpectNormal(c[3].normal, {0, 1, 0}, "no chunk");
}

// A seam: the shared edge's vertices are duplicated (same position, other index, e.g. for
// UVs); faces in one group still smooth across it (matched by position).
TEST(Max3dsSmoothing, DuplicatedSeamVerticesStillSmooth) {
  testing::TestMesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0}, {1, 0, 0}, {0, 0, 1}};
  m.faces = {{0, 1, 2}, {4, 3, 5}};
  m.masks = {1, 1};
  auto c = testing::Corners(ReadRaw(m), 0);
  ExpectNormal(c[0].normal, {0, kR2, kR2}, "seam at (0,0,0), face 0");
  ExpectNormal(c[4].normal, {0, kR2, kR2}, "seam at (0,0,0), face 1");
}

// Three faces meeting at the origin with normals +X, +Y, +Z (a cube corner seen from
// inside out): the vertex at the origin is on three groups.
testing::TestMesh Corner3(std::uint32_t mx, std::uint32_t my, std::uint32_t mz) {
  testing::TestMesh m;
  m.points = {{0, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 0}};
  // x = 0 plane, normal (B-A)x(C-A) = (0,1,0)x(0,0,1) = +X... with the origin first.
  m.faces = {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}};
  m.masks = {mx, my, mz};
  return m;
}

TEST(Max3dsSmoothing, VertexOnThreeGroups) {
  // Face normals: (0,1,0)x(0,0,1) = +X; (0,0,1)x(1,0,0) = +Y; (1,0,0)x(0,1,0) = +Z.
  {
    auto c = testing::Corners(ReadRaw(Corner3(1, 2, 4)), 0);  // three separate groups
    ExpectNormal(c[0].normal, {1, 0, 0}, "X face at the origin");
    ExpectNormal(c[3].normal, {0, 1, 0}, "Y face at the origin");
    ExpectNormal(c[6].normal, {0, 0, 1}, "Z face at the origin");
  }
  {
    auto c = testing::Corners(ReadRaw(Corner3(3, 6, 5)), 0);  // each shares a bit with both
    for (int f = 0; f < 3; ++f) ExpectNormal(c[f * 3].normal, {kR3, kR3, kR3}, "all three");
  }
  {
    // X face in {1,2}, Y face in {2}, Z face in {1}: X shares with both, Y and Z only with X.
    auto c = testing::Corners(ReadRaw(Corner3(3, 2, 1)), 0);
    ExpectNormal(c[0].normal, {kR3, kR3, kR3}, "X face: X+Y+Z");
    ExpectNormal(c[3].normal, {kR2, kR2, 0}, "Y face: X+Y");
    ExpectNormal(c[6].normal, {kR2, 0, kR2}, "Z face: X+Z");
    // The shared edges smooth too: at (0,1,0) the X and Z faces meet (bit 1).
    ExpectNormal(c[1].normal, {kR2, 0, kR2}, "X face at (0,1,0)");
    ExpectNormal(c[8].normal, {kR2, 0, kR2}, "Z face at (0,1,0)");
  }
}

// A cylinder with smooth sides and flat caps, and its normals: radial on the sides (as a
// modeller makes them) or, with `from_masks`, what the rule makes of sides in group 1.
struct Cylinder {
  std::vector<m3::Vec3f> pos;
  std::vector<m3::Face> faces;
  std::vector<m3::Vec3f> normals;
  std::vector<std::uint32_t> masks;
};
Cylinder MakeCylinder(bool from_masks) {
  const int n = 24;
  Cylinder c;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    c.pos.push_back({static_cast<float>(std::cos(a)), static_cast<float>(std::sin(a)), 0});
    c.pos.push_back({static_cast<float>(std::cos(a)), static_cast<float>(std::sin(a)), 1});
  }
  c.pos.push_back({0, 0, 0});
  c.pos.push_back({0, 0, 1});
  const std::uint32_t bottom = 2 * n, top = 2 * n + 1;
  auto radial = [&](std::uint32_t v) { return m3::Vec3f{c.pos[v][0], c.pos[v][1], 0}; };
  for (int i = 0; i < n; ++i) {
    const std::uint32_t a0 = 2 * i, a1 = 2 * i + 1, b0 = 2 * ((i + 1) % n), b1 = b0 + 1;
    c.faces.push_back({a0, b0, a1});
    c.faces.push_back({a1, b0, b1});
    for (std::uint32_t v : {a0, b0, a1, a1, b0, b1}) c.normals.push_back(radial(v));
    c.faces.push_back({bottom, b0, a0});
    for (int k = 0; k < 3; ++k) c.normals.push_back({0, 0, -1});
    c.faces.push_back({top, a1, b1});
    for (int k = 0; k < 3; ++k) c.normals.push_back({0, 0, 1});
    c.masks.insert(c.masks.end(), {1, 1, 0, 0});
  }
  if (from_masks) c.normals = m3::CornerNormals(c.pos, c.faces, c.masks);
  return c;
}

void ExpectCylinderGroups(const m3::DerivedSmoothing& d) {
  EXPECT_EQ(d.bit_conflicts, 0u);
  // The sides share one group; each cap face is flat: mask 0 or a group the sides lack.
  const std::uint32_t side = d.masks[0];
  EXPECT_NE(side, 0u);
  for (std::size_t i = 0; i < d.masks.size(); i += 4) {
    EXPECT_EQ(d.masks[i], side);
    EXPECT_EQ(d.masks[i + 1], side);
    EXPECT_EQ(d.masks[i + 2] & side, 0u);
    EXPECT_EQ(d.masks[i + 3] & side, 0u);
  }
}

// Normals made by the rule are reproduced exactly by the derived groups.
TEST(Max3dsSmoothing, DerivedGroupsReproduceNormalsMadeByTheRule) {
  Cylinder c = MakeCylinder(true);
  m3::DerivedSmoothing d = m3::DeriveSmoothingGroups(c.pos, c.faces, c.normals);
  ExpectCylinderGroups(d);
  const std::vector<m3::Vec3f> back = m3::CornerNormals(c.pos, c.faces, d.masks);
  for (std::size_t i = 0; i < back.size(); ++i)
    EXPECT_TRUE(m3::SameDirection(back[i], c.normals[i])) << "corner " << i;
}

// Radial normals are no sum of face normals: the groups keep the hard and smooth edges, and
// the normals a reader computes stay within a few degrees (the writer says so in a note).
TEST(Max3dsSmoothing, DerivedGroupsKeepHardAndSmoothEdgesOfModelledNormals) {
  Cylinder c = MakeCylinder(false);
  m3::DerivedSmoothing d = m3::DeriveSmoothingGroups(c.pos, c.faces, c.normals);
  ExpectCylinderGroups(d);
  const std::vector<m3::Vec3f> back = m3::CornerNormals(c.pos, c.faces, d.masks);
  for (std::size_t i = 0; i < back.size(); ++i) {
    const double dot = double{back[i][0]} * c.normals[i][0] + double{back[i][1]} * c.normals[i][1] +
                       double{back[i][2]} * c.normals[i][2];
    EXPECT_GT(dot, std::cos(5 * M_PI / 180)) << "corner " << i;
  }
}

// Normals that no smoothing group can make (a face with a custom normal) are reported.
TEST(Max3dsSmoothing, InexpressibleNormalsAreReported) {
  model::Asset a;
  model::SubMesh& sm = a.submeshes.emplace_back();
  sm.material = "m";
  model::VertexData& vd = sm.geometry.emplace();
  vd.vertex_count = 3;
  vd.elements = {{0, model::kFloat3, model::kPosition, 0, 0},
                 {0, model::kFloat3, model::kNormal, 12, 0}};
  model::VertexBuffer& b = vd.buffers.emplace_back();
  b.vertex_size = 24;
  const float data[18] = {0, 0, 0, 1, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1};
  b.data.resize(sizeof data);
  std::memcpy(b.data.data(), data, sizeof data);
  sm.index.indices = {0, 1, 2};
  Diagnostics diag;
  ASSERT_TRUE(m3::Write(a, {}, diag).ok());
  EXPECT_TRUE(diag.Names("normals"));
}

}  // namespace
}  // namespace meshpress
