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
#include "src/model/compact.h"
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

// --- vertex removal -------------------------------------------------------------------------

std::vector<std::uint8_t> KeepAllBut(std::uint32_t n, std::vector<std::uint32_t> removed) {
  std::vector<std::uint8_t> keep(n, 1);
  for (std::uint32_t v : removed) keep[v] = 0;
  return keep;
}

TEST(RemoveVertices, CompactsTheBuffersAndRenumbersTheIndicesOfEverySubmeshUsingThem) {
  Asset a = SharedAsset(6, {Indexed(kTriangleList, {0, 2, 4}), Indexed(kTriangleStrip, {4, 5, 2})});
  a.shared_geometry = Numbered(6, /*extra=*/3);
  SubMesh own;  // its own geometry: not touched
  own.geometry = Numbered(4);
  own.index.indices = {0, 1, 3};
  a.submeshes.push_back(own);
  const Asset before = a;
  RemovedVertices r = RemoveVertices(a, GeometryId::Shared(), KeepAllBut(6, {1, 3}));
  EXPECT_EQ(r.removed, 2u);
  EXPECT_FALSE(r.lod_dropped);
  ASSERT_EQ(a.shared_geometry->vertex_count, 4u);
  EXPECT_EQ(a.submeshes[0].index.indices, (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_EQ(a.submeshes[1].index.indices, (std::vector<std::uint32_t>{2, 3, 1}));
  EXPECT_EQ(a.submeshes[2], before.submeshes[2]);
  // Every index still names the vertex it named (positions say which).
  for (std::size_t s = 0; s < 2; ++s)
    for (std::size_t i = 0; i < 3; ++i)
      EXPECT_EQ(VertexAt(*a.shared_geometry, a.submeshes[s].index.indices[i]),
                before.submeshes[s].index.indices[i]);
  // The bytes after the vertices follow them.
  const std::vector<std::uint8_t>& data = a.shared_geometry->buffers[0].data;
  ASSERT_EQ(data.size(), 4u * 12 + 3);
  EXPECT_EQ((std::vector<std::uint8_t>(data.end() - 3, data.end())),
            (std::vector<std::uint8_t>{0, 1, 2}));
}

TEST(RemoveVertices, KeepsTheOrderOfTheRestWhateverThePatternOfRemovedVertices) {
  // Runs of kept vertices longer and shorter than the eight numbered at once, removed runs,
  // single removed vertices and the last one; two buffers, one with bytes after the vertices.
  const std::uint32_t n = 61;
  std::vector<std::uint8_t> keep(n, 1);
  for (std::uint32_t v : {0u, 9u, 10u, 11u, 20u, 22u, 24u, 25u, 40u, 60u}) keep[v] = 0;
  std::vector<std::uint32_t> all(n);
  for (std::uint32_t v = 0; v < n; ++v) all[v] = v;
  Asset a = SharedAsset(n, {Indexed(kPointList, all)});
  a.shared_geometry = Numbered(n, /*extra=*/5);
  VertexBuffer second;  // one byte per vertex, its number (no element needs to read it)
  second.bind_index = 1;
  second.vertex_size = 1;
  for (std::uint32_t v = 0; v < n; ++v) second.data.push_back(static_cast<std::uint8_t>(v));
  a.shared_geometry->buffers.push_back(second);
  std::erase_if(a.submeshes[0].index.indices, [&](std::uint32_t v) { return keep[v] == 0; });

  RemovedVertices r = RemoveVertices(a, GeometryId::Shared(), keep);
  EXPECT_EQ(r.removed, 10u);
  const VertexData& vd = *a.shared_geometry;
  ASSERT_EQ(vd.vertex_count, n - 10);
  std::vector<std::uint32_t> expected;
  for (std::uint32_t v = 0; v < n; ++v)
    if (keep[v]) expected.push_back(v);
  for (std::uint32_t v = 0; v < vd.vertex_count; ++v) {
    EXPECT_EQ(VertexAt(vd, v), expected[v]) << v;
    EXPECT_EQ(vd.buffers[1].data[v], expected[v]) << v;
  }
  EXPECT_EQ(vd.buffers[0].data.size(), 12u * (n - 10) + 5);
  EXPECT_EQ(vd.buffers[1].data.size(), n - 10);
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(a.submeshes[0].index.indices[i], i);
}

TEST(RemoveVertices, RemapsBoneAssignmentsPosesAndMorphKeyframesAndDropsThoseOfRemovedVertices) {
  Asset a;
  SubMesh sm;
  sm.geometry = Numbered(4);
  sm.index.indices = {0, 2, 3};
  sm.bone_assignments = {{0, 1, 0.5f}, {1, 2, 1.0f}, {3, 3, 0.25f}, {9, 4, 1.0f}};
  a.submeshes = {sm, sm};
  Pose pose;
  pose.target = 1;  // submesh 0's geometry
  pose.vertices = {{1, {1, 1, 1}, {}}, {3, {3, 3, 3}, {}}};
  Pose other = pose;
  other.target = 2;  // submesh 1's: not touched
  a.poses = {pose, other};
  Animation anim;
  AnimationTrack morph;
  morph.type = kMorphTrack;
  morph.target = 1;
  Keyframe kf;
  for (int v = 0; v < 4; ++v)
    for (int k = 0; k < 3; ++k) kf.morph.push_back(static_cast<float>(10 * v + k));
  Keyframe malformed;  // not one entry per vertex: left as read
  malformed.morph = {1, 2, 3};
  morph.keyframes = {kf, malformed};
  AnimationTrack pose_track;
  pose_track.type = kPoseTrack;
  pose_track.target = 1;
  Keyframe pk;
  pk.kind = kPoseKeyframeChunk;
  pk.pose_refs = {{0, 1.0f}};
  pose_track.keyframes = {pk};
  anim.tracks = {morph, pose_track};
  a.animations = {anim};

  RemoveVertices(a, GeometryId::OfSubmesh(0), KeepAllBut(4, {1}));
  EXPECT_EQ(a.submeshes[0].index.indices, (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_EQ(a.submeshes[0].bone_assignments,
            (std::vector<BoneAssignment>{{0, 1, 0.5f}, {2, 3, 0.25f}, {9, 4, 1.0f}}));
  EXPECT_EQ(a.submeshes[1], sm);
  EXPECT_EQ((*a.poses)[0].vertices, (std::vector<PoseVertex>{{2, {3, 3, 3}, {}}}));
  EXPECT_EQ((*a.poses)[1], other);
  const AnimationTrack& t = (*a.animations)[0].tracks[0];
  EXPECT_EQ(t.keyframes[0].morph, (std::vector<Float32>{0, 1, 2, 20, 21, 22, 30, 31, 32}));
  EXPECT_EQ(t.keyframes[1], malformed);
  EXPECT_EQ((*a.animations)[0].tracks[1], pose_track);
}

TEST(RemoveVertices, RemapsGeneratedLodListsOfTheSubmeshesUsingTheGeometry) {
  Asset a = SharedAsset(5, {Indexed(kTriangleList, {0, 2, 4}), Indexed(kTriangleList, {0, 2, 4})});
  SubMesh own;
  own.geometry = Numbered(5);
  own.index.indices = {1, 3, 4};
  a.submeshes.push_back(own);
  Lod& lod = a.lod.emplace();
  LodLevel level;
  level.submeshes.resize(3);
  level.submeshes[0].buffer.indices = {4, 2, 0};
  level.submeshes[1].buffer.indices = {2, 4, 0};
  level.submeshes[2].buffer.indices = {1, 3, 4};  // the other geometry's vertex 1: not touched
  LodLevel manual;
  manual.manual = true;
  manual.manual_mesh_name = "far.mesh";
  lod.levels = {level, manual};
  lod.num_levels = 3;

  RemovedVertices r = RemoveVertices(a, GeometryId::Shared(), KeepAllBut(5, {1, 3}));
  EXPECT_FALSE(r.lod_dropped);
  ASSERT_TRUE(a.lod.has_value());
  EXPECT_EQ(a.lod->levels[0].submeshes[0].buffer.indices, (std::vector<std::uint32_t>{2, 1, 0}));
  EXPECT_EQ(a.lod->levels[0].submeshes[1].buffer.indices, (std::vector<std::uint32_t>{1, 2, 0}));
  EXPECT_EQ(a.lod->levels[0].submeshes[2].buffer.indices, (std::vector<std::uint32_t>{1, 3, 4}));
  EXPECT_EQ(a.lod->levels[1], manual);
}

TEST(RemoveVertices, DropsTheLodWhenALevelUsesARemovedVertexAndTheEdgeLists) {
  Asset a = SharedAsset(4, {Indexed(kTriangleList, {0, 2, 3})});
  a.lod.emplace().levels.emplace_back().submeshes.emplace_back().buffer.indices = {0, 1, 3};
  a.edge_lists.emplace().emplace_back();
  RemovedVertices r = RemoveVertices(a, GeometryId::Shared(), KeepAllBut(4, {1}));
  EXPECT_TRUE(r.lod_dropped);
  EXPECT_TRUE(r.edge_lists_dropped);
  EXPECT_FALSE(a.lod.has_value());
  EXPECT_FALSE(a.edge_lists.has_value());
}

TEST(RemoveVertices, ChangesNothingWhenEveryVertexIsKept) {
  Asset a = SharedAsset(3, {Indexed(kTriangleList, {0, 1, 2})});
  a.edge_lists.emplace().emplace_back();
  a.lod.emplace().levels.emplace_back().submeshes.emplace_back().buffer.indices = {0, 1, 2};
  const Asset before = a;
  RemovedVertices r = RemoveVertices(a, GeometryId::Shared(), KeepAllBut(3, {}));
  EXPECT_EQ(r.removed, 0u);
  EXPECT_EQ(a, before);
}

TEST(GeometryId, NumbersTheSharedGeometryZeroAndSubmeshKAsKPlusOne) {
  EXPECT_EQ(GeometryId::Shared(), GeometryId(0));
  EXPECT_TRUE(GeometryId::Shared().shared());
  EXPECT_EQ(GeometryId::OfSubmesh(2).value(), 3);
  EXPECT_EQ(GeometryId::OfSubmesh(2).submesh(), 2u);
  SubMesh sm;
  EXPECT_EQ(GeometryId::AddressedBy(sm, 4), GeometryId::OfSubmesh(4));
  sm.use_shared_vertices = true;
  EXPECT_EQ(GeometryId::AddressedBy(sm, 4), GeometryId::Shared());
  Asset a = SharedAsset(2, {sm});
  EXPECT_EQ(a.Geometry(GeometryId::Shared()), &*a.shared_geometry);
  EXPECT_EQ(a.Geometry(GeometryId::OfSubmesh(0)), nullptr);
}

}  // namespace
}  // namespace meshpress::model
