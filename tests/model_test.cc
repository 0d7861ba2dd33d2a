// SPDX-License-Identifier: GPL-3.0-or-later
// Unit tests of the model's geometry vocabulary: faces, bounds and vertex removal.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "src/model/bounds.h"
#include "src/model/faces.h"
#include "src/model/vertex_format.h"

namespace meshpress::model {
namespace {

using Face = std::array<std::uint32_t, 3>;
using Faces3 = std::vector<Face>;

// A geometry of float positions in one buffer, plus `extra` bytes after the vertices.
VertexData Positions(const std::vector<std::array<float, 3>>& p, std::size_t extra = 0) {
  VertexData vd;
  vd.vertex_count = static_cast<std::uint32_t>(p.size());
  vd.elements.push_back({0, kFloat3, kPosition, 0, 0});
  VertexBuffer& b = vd.buffers.emplace_back();
  b.vertex_size = 12;
  b.data.resize(12 * p.size() + extra);
  for (std::size_t i = 0; i < p.size(); ++i) std::memcpy(&b.data[12 * i], p[i].data(), 12);
  for (std::size_t i = 0; i < extra; ++i) b.data[12 * p.size() + i] = static_cast<std::uint8_t>(i);
  return vd;
}

// A geometry whose vertex v is at (v, 10 v, 100 v): a decoded position names its vertex.
VertexData Numbered(std::uint32_t n, std::size_t extra = 0) {
  std::vector<std::array<float, 3>> p;
  for (std::uint32_t v = 0; v < n; ++v) {
    const float f = static_cast<float>(v);
    p.push_back({f, 10 * f, 100 * f});
  }
  return Positions(p, extra);
}

std::uint32_t VertexAt(const VertexData& vd, std::uint32_t v) {
  const VertexElement* pos = vd.FindElement(kPosition);
  return static_cast<std::uint32_t>(DecodeElement(pos->type, vd.ElementBytes(*pos, v))[0]);
}

SubMesh Indexed(std::uint16_t op, std::vector<std::uint32_t> indices) {
  SubMesh sm;
  sm.use_shared_vertices = true;
  sm.operation = op;
  sm.index.indices = std::move(indices);
  return sm;
}

Asset SharedAsset(std::uint32_t vertices, std::vector<SubMesh> submeshes) {
  Asset a;
  a.shared_geometry = Numbered(vertices);
  a.submeshes = std::move(submeshes);
  return a;
}

// --- faces ----------------------------------------------------------------------------------

TEST(IsTriangleOperation, IsTrueForListsStripsAndFansOnly) {
  EXPECT_TRUE(IsTriangleOperation(kTriangleList));
  EXPECT_TRUE(IsTriangleOperation(kTriangleStrip));
  EXPECT_TRUE(IsTriangleOperation(kTriangleFan));
  const std::uint16_t others[] = {kPointList, kLineList, kLineStrip, 0, 0x44, 0xFFFF};
  for (std::uint16_t op : others) EXPECT_FALSE(IsTriangleOperation(op)) << op;
}

TEST(Faces, OfAListAreConsecutiveTriplesAndIgnoreAPartialTriangle) {
  Asset a = SharedAsset(6, {Indexed(kTriangleList, {0, 1, 2, 3, 4, 5, 0, 1})});
  EXPECT_EQ(Faces(a.submeshes[0], a), (Faces3{{0, 1, 2}, {3, 4, 5}}));
}

TEST(Faces, OfAStripSwapEveryOddFaceSoAllKeepTheWindingAndKeepStitchingFaces) {
  Asset a = SharedAsset(6, {Indexed(kTriangleStrip, {0, 1, 2, 3, 3, 4})});
  EXPECT_EQ(Faces(a.submeshes[0], a), (Faces3{{0, 1, 2}, {2, 1, 3}, {2, 3, 3}, {3, 3, 4}}));
}

TEST(Faces, OfAFanShareTheFirstVertex) {
  Asset a = SharedAsset(5, {Indexed(kTriangleFan, {4, 0, 1, 2})});
  EXPECT_EQ(Faces(a.submeshes[0], a), (Faces3{{4, 0, 1}, {4, 1, 2}}));
}

TEST(Faces, WithoutAnIndexBufferDrawTheVerticesInOrder) {
  Asset a = SharedAsset(4, {Indexed(kTriangleStrip, {}), Indexed(kTriangleList, {})});
  a.submeshes[1].operation.reset();  // absent: a triangle list
  EXPECT_EQ(Faces(a.submeshes[0], a), (Faces3{{0, 1, 2}, {2, 1, 3}}));
  EXPECT_EQ(Faces(a.submeshes[1], a), (Faces3{{0, 1, 2}}));
}

TEST(Faces, OfPointsLinesAndUnknownOperationsAreEmpty) {
  Asset a = SharedAsset(4, {Indexed(kPointList, {0, 1, 2}), Indexed(kLineList, {0, 1, 2, 3}),
                            Indexed(kLineStrip, {}), Indexed(0x44, {0, 1, 2})});
  for (const SubMesh& sm : a.submeshes) EXPECT_TRUE(Faces(sm, a).empty());
}

TEST(Faces, KeepReferencesBeyondTheVertexCountForTheCallerToJudge) {
  Asset a = SharedAsset(2, {Indexed(kTriangleList, {0, 1, 7})});
  EXPECT_EQ(Faces(a.submeshes[0], a), (Faces3{{0, 1, 7}}));
  a.shared_geometry.reset();  // no geometry: indices still give faces
  EXPECT_EQ(Faces(a.submeshes[0], a), (Faces3{{0, 1, 7}}));
  a.submeshes[0].index.indices.clear();  // and without indices nothing is drawn
  EXPECT_TRUE(Faces(a.submeshes[0], a).empty());
}

// --- bounds ---------------------------------------------------------------------------------

TEST(ComputeBounds, IsTheBoxOfEveryVertexOfEveryGeometryAndTheRadiusFromTheOrigin) {
  Asset a;
  a.shared_geometry = Positions({{1, -2, 3}, {-4, 5, 0.5f}});
  SubMesh own;
  own.geometry = Positions({{0, 0, -6}});  // unused by any face: still counted
  a.submeshes.push_back(own);
  for (BoundsArithmetic rule : {BoundsArithmetic::kOgreFloat, BoundsArithmetic::kDouble}) {
    std::optional<Bounds> b = ComputeBounds(a, rule);
    ASSERT_TRUE(b.has_value());
    EXPECT_EQ(*b, (Bounds{{-4.0f, -2.0f, -6.0f}, {1.0f, 5.0f, 3.0f}, std::sqrt(41.25f)}));
  }
}

TEST(ComputeBounds, RoundsAsTheRuleSays) {
  // A point whose squared distance rounds differently in float and in double (found by
  // search); the box is the same under both rules.
  Asset a;
  a.shared_geometry = Positions({{-0x1.91964p+2f, -0x1.1ef2dp+1f, -0x1.8b5d5p+1f}});
  Bounds f = *ComputeBounds(a, BoundsArithmetic::kOgreFloat);
  const Bounds d = *ComputeBounds(a, BoundsArithmetic::kDouble);
  EXPECT_EQ(f.radius, Float32(0x1.d60996p+2f));
  EXPECT_EQ(d.radius, Float32(0x1.d60994p+2f));
  f.radius = d.radius;
  EXPECT_EQ(f, d);
}

TEST(ComputeBounds, IsAbsentWithoutPositionsAndPassesOverNaN) {
  Asset a;
  EXPECT_FALSE(ComputeBounds(a, BoundsArithmetic::kDouble).has_value());
  a.shared_geometry = Positions({});
  EXPECT_FALSE(ComputeBounds(a, BoundsArithmetic::kOgreFloat).has_value());
  const float nan = std::numeric_limits<float>::quiet_NaN();
  a.shared_geometry = Positions({{nan, nan, 2}, {1, nan, -1}});
  for (BoundsArithmetic rule : {BoundsArithmetic::kOgreFloat, BoundsArithmetic::kDouble}) {
    Bounds b = *ComputeBounds(a, rule);
    // x from the one number; y has none: 0, as for an empty mesh; the NaN squares pass.
    EXPECT_EQ(b, (Bounds{{1.0f, 0.0f, -1.0f}, {1.0f, 0.0f, 2.0f}, 0.0f}));
  }
}

TEST(BoxOf, TriangleCornersCoverOnlyWhatTheFacesUse) {
  Asset a =
      SharedAsset(5, {Indexed(kTriangleList, {1, 2, 3, 9, 9, 9}), Indexed(kPointList, {0, 4})});
  PositionBox box = BoxOf(a, BoundsArithmetic::kDouble, BoundsPoints::kTriangleCorners);
  EXPECT_EQ(box.count(), 3u);  // the corners beyond the vertex count add nothing
  EXPECT_EQ(box.lo(), (std::array<double, 3>{1, 10, 100}));
  EXPECT_EQ(box.hi(), (std::array<double, 3>{3, 30, 300}));
  PositionBox all = BoxOf(a, BoundsArithmetic::kDouble);
  EXPECT_EQ(all.lo(), (std::array<double, 3>{0, 0, 0}));
  EXPECT_EQ(all.hi(), (std::array<double, 3>{4, 40, 400}));
  EXPECT_EQ(all.radius2(), 4.0 * 4 + 40.0 * 40 + 400.0 * 400);
}

}  // namespace
}  // namespace meshpress::model
