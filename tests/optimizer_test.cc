// SPDX-License-Identifier: GPL-3.0-or-later
// The record-merging optimizer: exactness (checked by tests/surface_checker, independent of
// the merge), minimality against the lower bound, idempotence, the real client, and the
// hard cases of issue 4 (concave faces, holes, seams, slivers, non-manifold edges...).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>

#include "formats/registry.h"
#include "samples/sample_meshes.h"
#include "src/geometry/triangulate.h"
#include "src/merge/merge.h"
#include "src/records/triangle_records.h"
#include "tests/surface_checker.h"
#include "tests/test_util.h"
#include "tools/pipeline/report_json.h"

namespace meshpress {
namespace {

using samples::MeshBuilder;

MeshBuilder::Corner C(float x, float y, float z, float u, float v,
                      std::array<float, 3> n = {0, 0, 1}) {
  MeshBuilder::Corner c{};
  c.position = {x, y, z};
  c.normal = n;
  c.uv = {u, v};
  return c;
}

// Cell (i, j) of the z = 0 plane with cell size 1/4 and planar UVs (shifted by du).
void Cell(MeshBuilder& mb, int i, int j, float du = 0, float z = 0) {
  auto p = [&](int a, int b) {
    float x = 0.25f * static_cast<float>(a), y = 0.25f * static_cast<float>(b);
    return C(x, y, z, x + du, y);
  };
  mb.Triangle(p(i, j), p(i + 1, j), p(i + 1, j + 1));
  mb.Triangle(p(i, j), p(i + 1, j + 1), p(i, j + 1));
}

struct Outcome {
  merge::MergeReport report;
  model::Asset after;
  testing::SurfaceComparison cmp;
  Diagnostics diag;
};

Outcome Optimized(const model::Asset& before) {
  Outcome o;
  o.after = before;
  Result<merge::MergeReport> r = merge::Optimize(o.after, {}, o.diag);
  EXPECT_TRUE(r.ok()) << r.status().ToString();
  if (r.ok()) o.report = *r;
  o.cmp = testing::CompareSurfaces(before, o.after);
  return o;
}

void ExpectExact(const Outcome& o) {
  EXPECT_TRUE(o.cmp.Exact()) << o.cmp.first_problem << " distance " << o.cmp.max_distance
                             << " area " << o.cmp.max_area_error << " open "
                             << o.cmp.open_edges_before << " -> " << o.cmp.open_edges_after;
}

model::Asset Build(const std::function<void(MeshBuilder&)>& f) {
  model::Asset a;
  MeshBuilder mb;
  f(mb);
  mb.Finish(a, "M");
  samples::FinishAsset(a);
  return a;
}

// The orientation predicates (a double-precision filter in front of CGAL's exact ones)
// against exact integer determinants: random points, many of them exactly or nearly
// collinear/coplanar, with coordinates up to 2^29 (the products overflow double's mantissa)
// and up to 2^12 scaled by 2^-10 (small, like float coordinates: every operation exact),
// some on axis-aligned lines and planes.
__extension__ typedef __int128 Int128;  // exact for these determinants

int Sign(Int128 v) { return v > 0 ? 1 : (v < 0 ? -1 : 0); }

void ExpectExactSigns(int bits, double scale) {
  std::uint64_t state = 12345;
  auto next = [&]() {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<std::int64_t>(state >> (63 - bits)) - (std::int64_t{1} << bits);
  };
  int zero2 = 0, zero3 = 0;
  for (int i = 0; i < 200000; ++i) {
    std::int64_t a[3], b[3], c[3], d[3];
    for (int k = 0; k < 3; ++k) {
      a[k] = next();
      b[k] = next();
      c[k] = next();
    }
    // c and d mostly on (or one unit off) the line ab / the plane abc.
    const std::int64_t s = next() % 4, t = next() % 4, e = next() % 2;
    if (i % 4 != 0)
      for (int k = 0; k < 2; ++k) c[k] = a[k] + s * (b[k] - a[k]) + (k == 0 ? e : 0);
    for (int k = 0; k < 3; ++k)
      d[k] = a[k] + s * (b[k] - a[k]) + t * (c[k] - a[k]) + (i % 3 == 0 && k == 2 ? e : 0);
    // Some on a line or plane x, y or z = const (the shortcut for axis-aligned input), the
    // fourth point sometimes one unit off it.
    if (i % 5 == 1) {
      const int k = (i / 5) % 3;
      b[k] = c[k] = a[k];
      d[k] = a[k] + (i % 2 == 0 ? e : 0);
    }
    auto dbl = [&](std::int64_t v) { return static_cast<double>(v) * scale; };
    // 2D: (a - c) x (b - c).
    const Int128 det2 = static_cast<Int128>(a[0] - c[0]) * (b[1] - c[1]) -
                        static_cast<Int128>(a[1] - c[1]) * (b[0] - c[0]);
    const int o2 =
        geometry::Orient2D({dbl(a[0]), dbl(a[1])}, {dbl(b[0]), dbl(b[1])}, {dbl(c[0]), dbl(c[1])});
    ASSERT_EQ(o2, Sign(det2)) << bits << " bits, case " << i;
    zero2 += o2 == 0;
    // 3D: det(b - a, c - a, d - a).
    const Int128 u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]},
                 v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]},
                 w[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
    const Int128 det3 = u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
                        u[2] * (v[0] * w[1] - v[1] * w[0]);
    const int o3 =
        geometry::Orient3D({dbl(a[0]), dbl(a[1]), dbl(a[2])}, {dbl(b[0]), dbl(b[1]), dbl(b[2])},
                           {dbl(c[0]), dbl(c[1]), dbl(c[2])}, {dbl(d[0]), dbl(d[1]), dbl(d[2])});
    ASSERT_EQ(o3, Sign(det3)) << bits << " bits, case " << i;
    zero3 += o3 == 0;
  }
  // The degenerate cases were really exercised.
  EXPECT_GT(zero2, 10000);
  EXPECT_GT(zero3, 10000);
}

TEST(Predicates, SignsAreExactOnNearlyDegenerateInput) {
  ExpectExactSigns(29, 1.0);
  ExpectExactSigns(12, 0x1p-10);
}

// At the edges of the 128-bit integer evaluation (coordinates spanning about 40 bits in 3D,
// 60 in 2D: inside, it decides; outside, CGAL does), against CGAL's exact predicates alone.
TEST(Predicates, IntegerEvaluationAgreesWithCgalAtItsLimits) {
  std::uint64_t state = 99;
  auto next = [&](int bits) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(static_cast<std::int64_t>(state >> (63 - bits)) -
                               (std::int64_t{1} << bits));
  };
  int zero3 = 0, zero2 = 0;
  for (int i = 0; i < 100000; ++i) {
    const int bits = 37 + i % 5;  // |coordinate| below 2^37 .. 2^41
    std::array<double, 3> a, b, c, d;
    for (int k = 0; k < 3; ++k) {
      a[k] = next(bits);
      b[k] = next(bits);
      c[k] = next(bits);
    }
    const double s = static_cast<double>(i % 4), t = static_cast<double>((i / 4) % 3);
    for (int k = 0; k < 3; ++k)  // exact: below 2^45
      d[k] = a[k] + s * (b[k] - a[k]) + t * (c[k] - a[k]) + (i % 7 == 0 && k == 1 ? 1 : 0);
    const int o3 = geometry::Orient3D(a, b, c, d);
    ASSERT_EQ(o3, geometry::Orient3DExact(a, b, c, d)) << "case " << i;
    zero3 += o3 == 0;
    // 2D: 53-bit integers scaled so that a triple spans 58 to 62 bits.
    const double scale = std::ldexp(1.0, 5 + i % 5);
    const geometry::Point2 p{next(52) * scale, next(52)}, q{next(52) * scale, next(52)};
    const geometry::Point2 r{p.x + s * (q.x - p.x), p.y + s * (q.y - p.y) + (i % 5 == 0 ? 1 : 0)};
    const int o2 = geometry::Orient2D(p, q, r);
    ASSERT_EQ(o2, geometry::Orient2DExact(p, q, r)) << "case " << i;
    zero2 += o2 == 0;
  }
  EXPECT_GT(zero3, 10000);
  EXPECT_GT(zero2, 10000);
  // A coordinate far below the window (it underflows when the others are scaled into it)
  // must not count as 0: d is off the plane z = x by the smallest subnormal (its other
  // coordinates are integers in the window, so only that one fails the conversion).
  const double big = std::ldexp(1.0, 45), tiny = std::ldexp(1.0, -1074);
  const std::array<double, 3> a{0, 0, 0}, b{big, 0, big}, c{0, big, 0};
  for (const std::array<double, 3>& d :
       {std::array<double, 3>{tiny, 64, 0}, std::array<double, 3>{0, 64, tiny},
        std::array<double, 3>{tiny, 64, tiny}}) {
    EXPECT_EQ(geometry::Orient3D(a, b, c, d), geometry::Orient3DExact(a, b, c, d));
    EXPECT_EQ(geometry::Orient3D(a, b, c, d) == 0, d[0] == d[2]);
  }
}

TEST(Records, GroupsAndRegionsOfTheHorseshoe) {
  model::Asset a = samples::Horseshoe();
  Result<records::AssetRecords> r = records::BuildRecords(a);
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r->submeshes.size(), 1u);
  const records::TriangleRecordSet& s = r->submeshes[0];
  EXPECT_EQ(s.records.size(), 88u);
  EXPECT_EQ(s.group1.size(), 0u);
  EXPECT_EQ(s.group2.size(), 88u);
  ASSERT_EQ(s.regions.size(), 2u);
  for (std::uint32_t k = 0; k < 2; ++k) {
    auto loops = records::BoundaryLoops(s, k);
    ASSERT_EQ(loops.size(), 1u);
    EXPECT_EQ(loops[0].size(), 26u);  // outer 20 cell edges - 1 + the notch 3 + 1 + 3
  }
}

TEST(Records, PyramidFacesAreFiveRegions) {
  Result<records::AssetRecords> r = records::BuildRecords(samples::Pyramid());
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->submeshes[0].regions.size(), 5u);
  EXPECT_EQ(r->submeshes[0].group1.size(), 0u);
}

// Positions weld by their values as doubles: -0 and +0 are one position, a signalling NaN
// and the quiet NaN its conversion to double gives are one, every other pair of bit
// patterns stays apart (nearest floats, NaNs of other payloads or signs).
TEST(Records, PositionsWeldByTheirValuesAsDoubles) {
  const std::vector<std::uint32_t> x = {0x00000000u, 0x80000000u,  // +0, -0: one
                                        0x7F800001u, 0x7FC00001u,  // sNaN, its quiet NaN: one
                                        0x7FC00002u, 0xFFC00001u,  // other payload, other sign
                                        0x3F800000u, 0x3F800001u,
                                        0x7F800000u, 0xFF800000u,   // 1, next float, +inf, -inf
                                        0x00000001u, 0x80000001u};  // +- smallest subnormal
  MeshBuilder mb;
  for (std::size_t t = 0; t < x.size() / 3; ++t)
    mb.Triangle(C(0, 0, static_cast<float>(3 * t), 0, 0),
                C(0, 0, static_cast<float>(3 * t + 1), 0, 0),
                C(0, 0, static_cast<float>(3 * t + 2), 0, 0));
  model::Asset a;
  mb.Finish(a, "m");
  model::VertexData& vd = *a.submeshes[0].geometry;
  ASSERT_EQ(vd.vertex_count, x.size());
  for (std::size_t v = 0; v < x.size(); ++v) {  // x as given, y = z = 1 everywhere
    const float one = 1;
    std::memcpy(vd.buffers[0].data.data() + 32 * v, &x[v], 4);
    std::memcpy(vd.buffers[0].data.data() + 32 * v + 4, &one, 4);
    std::memcpy(vd.buffers[0].data.data() + 32 * v + 8, &one, 4);
  }
  Result<records::AssetRecords> r = records::BuildRecords(a);
  ASSERT_TRUE(r.ok());
  const std::vector<std::uint32_t>& id = r->geometries[1].position;
  ASSERT_EQ(id.size(), x.size());
  for (std::size_t v = 0; v < x.size(); ++v)
    for (std::size_t w = 0; w < x.size(); ++w) {
      float fv, fw;
      std::memcpy(&fv, &x[v], 4);
      std::memcpy(&fw, &x[w], 4);
      const double dv = fv, dw = fw;  // equal values (+-0), or equal NaN bits
      const bool same = dv == dw || std::memcmp(&dv, &dw, sizeof dv) == 0;
      EXPECT_EQ(id[v] == id[w], same) << std::hex << x[v] << " " << x[w];
    }
  EXPECT_EQ(id[0], id[1]);
  EXPECT_EQ(id[2], id[3]);
  EXPECT_NE(id[3], id[4]);
  EXPECT_NE(id[3], id[5]);
}

// The neighbours the records must have, by brute force: record edges x and y are neighbours
// when they are the only two eligible records' edges between their two welded ends, run in
// opposite directions and belong to two records.
std::vector<std::uint32_t> BruteForceNeighbours(const records::TriangleRecordSet& set) {
  const std::uint32_t none = records::TriangleRecord::kNoNeighbour;
  std::vector<std::uint32_t> out(3 * set.records.size(), none);
  auto ends = [&](std::uint32_t x) {
    const records::TriangleRecord& r = set.records[x / 3];
    return std::minmax(r.position[x % 3], r.position[(x % 3 + 1) % 3]);
  };
  for (std::uint32_t x = 0; x < out.size(); ++x) {
    if (!set.records[x / 3].eligible) continue;
    std::vector<std::uint32_t> same;
    for (std::uint32_t y = 0; y < out.size(); ++y)
      if (set.records[y / 3].eligible && ends(y) == ends(x)) same.push_back(y);
    if (same.size() != 2) continue;
    const std::uint32_t y = same[0] == x ? same[1] : same[0];
    if (y / 3 != x / 3 && set.records[x / 3].position[x % 3] != set.records[y / 3].position[y % 3])
      out[x] = y;
  }
  return out;
}

// Submeshes match their record edges in a hash table up to RecordOptions::hashed_edge_records
// triangles, by sorting above: both give the same records (exact and with tolerances) on
// every corpus mesh and the samples, and the neighbours of the brute-force definition on the
// small ones, among them a mesh with edges of three and four triangles, a duplicated
// triangle and a flipped one.
TEST(Records, HashedAndSortedEdgeMatchingAgree) {
  std::vector<std::pair<std::string, model::Asset>> cases;
  for (const char* sub : {"ogre", "3ds"})
    for (const auto& path : testing::CorpusFiles(sub)) {
      Diagnostics diag;
      Result<model::Asset> a = formats::ReadAsset(path.string(), testing::ReadBytes(path), diag);
      if (a.ok()) cases.emplace_back(path.filename().string(), std::move(*a));
    }
  ASSERT_GT(cases.size(), 40u);
  cases.emplace_back("pyramid", samples::Pyramid());
  cases.emplace_back("horseshoe", samples::Horseshoe());
  cases.emplace_back("bogie", samples::BogiePart(1));
  cases.emplace_back("awkward", Build([](MeshBuilder& mb) {
                       for (int i = 0; i < 4; ++i)
                         for (int j = 0; j < 2; ++j) Cell(mb, i, j);
                       // Fins on y = 0.25: one over x in [0, 0.25] (three triangles on that
                       // edge), two over x in [0.5, 0.75] (four).
                       const std::array<float, 3> n{0, -1, 0};
                       for (float x0 : {0.0f, 0.5f, 0.5f}) {
                         const float x1 = x0 + 0.25f, h = x0 == 0 ? 0.25f : 0.5f;
                         mb.Triangle(C(x0, 0.25f, 0, x0, 0, n), C(x1, 0.25f, 0, x1, 0, n),
                                     C(x1, 0.25f, h, x1, h, n));
                       }
                       Cell(mb, 5, 0);  // a duplicated cell: its edges have three or four
                       Cell(mb, 5, 0);
                       // A flipped triangle beside the grid: the edge it shares with the
                       // grid runs the same way in both.
                       mb.Triangle(C(1, 0, 0, 0, 0), C(1, 0.25f, 0, 0, 0.25f),
                                   C(1.25f, 0.125f, 0, 0.25f, 0.125f));
                     }));
  std::size_t brute_checked = 0, neighbours = 0;
  for (const auto& [name, a] : cases)
    for (const double tolerance : {0.0, 1.0}) {
      SCOPED_TRACE(name + (tolerance > 0 ? " with tolerances" : ""));
      records::RecordOptions hashed{.angle_degrees = tolerance, .distance = 1e-3 * tolerance},
          sorted = hashed;
      hashed.hashed_edge_records = SIZE_MAX;
      sorted.hashed_edge_records = 0;
      Result<records::AssetRecords> h = records::BuildRecords(a, hashed),
                                    s = records::BuildRecords(a, sorted);
      ASSERT_TRUE(h.ok());
      ASSERT_TRUE(s.ok());
      ASSERT_EQ(h->submeshes.size(), s->submeshes.size());
      for (std::size_t k = 0; k < h->submeshes.size(); ++k) {
        const records::TriangleRecordSet &hk = h->submeshes[k], &sk = s->submeshes[k];
        ASSERT_EQ(hk.records.size(), sk.records.size());
        const bool brute = hk.records.size() <= 2000;
        const std::vector<std::uint32_t> expected =
            brute ? BruteForceNeighbours(hk) : std::vector<std::uint32_t>{};
        brute_checked += brute ? hk.records.size() : 0;
        for (std::size_t r = 0; r < hk.records.size(); ++r) {
          const records::TriangleRecord &x = hk.records[r], &y = sk.records[r];
          ASSERT_EQ(x.neighbour, y.neighbour) << "submesh " << k << " record " << r;
          ASSERT_EQ(x.mergeable, y.mergeable) << "submesh " << k << " record " << r;
          ASSERT_EQ(x.region, y.region) << "submesh " << k << " record " << r;
          for (int e = 0; e < 3; ++e) {
            neighbours += x.has_neighbour(e);
            if (brute) {
              ASSERT_EQ(x.neighbour[e], expected[3 * r + e]) << "record " << r;
            }
          }
        }
        EXPECT_EQ(hk.group1, sk.group1);
        EXPECT_EQ(hk.group2, sk.group2);
        EXPECT_EQ(hk.regions.size(), sk.regions.size());
      }
    }
  EXPECT_GT(brute_checked, 10000u);
  EXPECT_GT(neighbours, 500000u);
}

struct SampleCase {
  const char* name;
  model::Asset (*make)();
  std::uint64_t triangles_after;
};

model::Asset Box() { return samples::GridBox(2, 1, 0.5f, 8); }
model::Asset Pyramid() { return samples::Pyramid(); }
model::Asset Bogie() { return samples::BogiePart(1); }

TEST(Optimizer, SamplesAreExactMinimalAndIdempotent) {
  const SampleCase cases[] = {{"grid_box", Box, 12},
                              {"pyramid", Pyramid, 6},
                              {"horseshoe", samples::Horseshoe, 12},
                              {"bogie", Bogie, 0}};
  for (const SampleCase& c : cases) {
    SCOPED_TRACE(c.name);
    model::Asset before = c.make();
    Outcome o = Optimized(before);
    ExpectExact(o);
    EXPECT_EQ(o.report.triangles_after, o.report.lower_bound_triangles);
    EXPECT_TRUE(o.report.regions_skipped.empty());
    // The bounds are those of the optimized vertices (recomputed independently here); the
    // merge keeps every region's corners, so they are also the input's.
    model::Asset recomputed = o.after;
    samples::FinishAsset(recomputed);
    ASSERT_TRUE(o.after.bounds.has_value());
    EXPECT_TRUE(recomputed.bounds == o.after.bounds);
    EXPECT_TRUE(o.after.bounds == before.bounds);
    if (c.triangles_after) {
      EXPECT_EQ(o.report.triangles_after, c.triangles_after);
    }
    // Idempotent: a second run changes nothing.
    model::Asset again = o.after;
    Diagnostics d;
    ASSERT_TRUE(merge::Optimize(again, {}, d).ok());
    EXPECT_TRUE(again == o.after);
  }
}

TEST(Optimizer, BogieReachesThePapersReduction) {
  Outcome o = Optimized(samples::BogiePart(1));
  ExpectExact(o);
  EXPECT_GE(o.report.triangles_before, 6000u);
  EXPECT_LE(o.report.triangles_before, 7200u);
  EXPECT_LE(o.report.triangles_after * 100, o.report.triangles_before * 15);  // >= 85 %
  EXPECT_LE(o.report.vertices_after * 100, o.report.vertices_before * 9);     // >= 91 %
}

TEST(Optimizer, ConcaveLShape) {
  model::Asset a = Build([](MeshBuilder& mb) {
    for (int i = 0; i < 4; ++i) Cell(mb, i, 0);
    for (int j = 1; j < 4; ++j) Cell(mb, 0, j);
  });
  Outcome o = Optimized(a);
  ExpectExact(o);
  EXPECT_EQ(o.report.triangles_after, 4u);  // 6 corners
  EXPECT_EQ(o.report.vertices_after, 6u);
}

TEST(Optimizer, FaceWithHoleAndRing) {
  model::Asset a = Build([](MeshBuilder& mb) {
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        if (!(i >= 1 && i <= 2 && j >= 1 && j <= 2)) Cell(mb, i, j);
  });
  Outcome o = Optimized(a);
  ExpectExact(o);
  EXPECT_EQ(o.report.triangles_after, 8u);  // n = 8, h = 1
  EXPECT_EQ(o.report.lower_bound_triangles, 8u);
}

// Regions of two triangles: a plain quad is already minimal (settled without region work),
// but where a corner of the shared edge lies straight between the two other corners the pair
// is one triangle.
TEST(Optimizer, PairsOfTrianglesMergeOnlyAroundAStraightCorner) {
  auto p = [](float x, float y) { return C(x, y, 0, x, y); };
  model::Asset quad = Build([&](MeshBuilder& mb) { mb.Quad(p(0, 0), p(1, 0), p(1, 1), p(0, 1)); });
  Outcome q = Optimized(quad);
  ExpectExact(q);
  EXPECT_EQ(q.report.regions, 1u);
  EXPECT_EQ(q.report.regions_unchanged, 1u);
  EXPECT_EQ(q.report.triangles_after, 2u);
  EXPECT_EQ(q.report.lower_bound_triangles, 2u);
  // x = (m, top, left) and y = (top, m, right), m halfway between left and right.
  model::Asset straight = Build([&](MeshBuilder& mb) {
    mb.Triangle(p(1, 0), p(1, 1), p(0, 0));
    mb.Triangle(p(1, 1), p(1, 0), p(2, 0));
  });
  Outcome s = Optimized(straight);
  ExpectExact(s);
  EXPECT_EQ(s.report.regions_merged, 1u);
  EXPECT_EQ(s.report.triangles_after, 1u);
  EXPECT_EQ(s.report.vertices_after, 3u);
}

TEST(Optimizer, TwoFacesTouchingAtOneVertex) {
  model::Asset a = Build([](MeshBuilder& mb) {
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) {
        Cell(mb, i, j);
        Cell(mb, i + 2, j + 2);
      }
  });
  Outcome o = Optimized(a);
  ExpectExact(o);
  EXPECT_EQ(o.report.triangles_after, 4u);
  EXPECT_EQ(o.report.vertices_after, 7u);  // the touching corner is shared
}

TEST(Optimizer, CollinearRunAlongASharedEdgeStaysWhenTheOtherSideCannotMerge) {
  // Left half merges; the right half's UVs are not affine, so the run of vertices on the
  // shared edge must stay (else a T-junction).
  model::Asset a = Build([](MeshBuilder& mb) {
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) Cell(mb, i, j);
    for (int i = 4; i < 6; ++i)
      for (int j = 0; j < 4; ++j) {
        auto p = [&](int x, int y) {
          float fx = 0.25f * static_cast<float>(x), fy = 0.25f * static_cast<float>(y);
          return C(fx, fy, 0, fx + 0.25f * fx * fy, fy);  // bilinear: not affine
        };
        mb.Triangle(p(i, j), p(i + 1, j), p(i + 1, j + 1));
        mb.Triangle(p(i, j), p(i + 1, j + 1), p(i, j + 1));
      }
  });
  Outcome o = Optimized(a);
  ExpectExact(o);
  EXPECT_NEAR(o.cmp.open_length_after, o.cmp.open_length_before, 1e-9);
  EXPECT_LT(o.report.triangles_after, o.report.triangles_before);
  // The run on x = 1 stays: 5 vertices of the left part there.
  int on_edge = 0;
  const model::VertexData& vd = *o.after.submeshes[0].geometry;
  for (std::uint32_t v = 0; v < vd.vertex_count; ++v) {
    float x;
    std::memcpy(&x, vd.buffers[0].data.data() + 32 * v, 4);
    on_edge += x == 1.0f;
  }
  EXPECT_EQ(on_edge, 9);  // 5 positions; at y = 0 both sides have the same UV
}

TEST(Optimizer, ZeroAreaSliversAndDuplicates) {
  model::Asset a = Build([](MeshBuilder& mb) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) Cell(mb, i, j);
    // A zero-area sliver on three collinear vertices, and a duplicate coplanar triangle.
    mb.Triangle(C(0, 0, 0, 0, 0), C(0.25f, 0, 0, 0.25f, 0), C(0.5f, 0, 0, 0.5f, 0));
    mb.Triangle(C(0, 0, 0, 0, 0), C(0.25f, 0, 0, 0.25f, 0), C(0.25f, 0.25f, 0, 0.25f, 0.25f));
  });
  Outcome o = Optimized(a);
  ExpectExact(o);
  EXPECT_LT(o.report.triangles_after, o.report.triangles_before);
}

TEST(Optimizer, NonManifoldEdge) {
  model::Asset a = Build([](MeshBuilder& mb) {
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 2; ++j) Cell(mb, i, j);
    // A fin standing on the line y = 0.25 makes that edge run non-manifold.
    for (int i = 0; i < 4; ++i) {
      float x0 = 0.25f * static_cast<float>(i), x1 = x0 + 0.25f;
      std::array<float, 3> n{0, -1, 0};
      mb.Triangle(C(x0, 0.25f, 0, x0, 0, n), C(x1, 0.25f, 0, x1, 0, n),
                  C(x1, 0.25f, 0.25f, x1, 0.25f, n));
      mb.Triangle(C(x0, 0.25f, 0, x0, 0, n), C(x1, 0.25f, 0.25f, x1, 0.25f, n),
                  C(x0, 0.25f, 0.25f, x0, 0.25f, n));
    }
  });
  Outcome o = Optimized(a);
  ExpectExact(o);
  EXPECT_LE(o.cmp.open_edges_after, o.cmp.open_edges_before);
}

TEST(Optimizer, UvSeamOnOnePlane) {
  model::Asset a = Build([](MeshBuilder& mb) {
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) Cell(mb, i, j, i < 2 ? 0.0f : 0.5f);
  });
  Outcome o = Optimized(a);
  ExpectExact(o);
  EXPECT_EQ(o.report.triangles_after, 4u)
      << pipeline::OptimizeReportJson(o.report);  // two rectangles
  EXPECT_EQ(o.report.triangles_after, o.report.lower_bound_triangles);
  EXPECT_NEAR(o.cmp.open_length_after, o.cmp.open_length_before, 1e-9);
}

TEST(Optimizer, MirroredUvSeamIsKeptWithAReason) {
  model::Asset a = Build([](MeshBuilder& mb) {
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 2; ++j) {
        auto p = [&](int x, int y) {
          float fx = 0.25f * static_cast<float>(x), fy = 0.25f * static_cast<float>(y);
          return C(fx, fy, 0, std::fabs(fx - 0.5f), fy);  // mirrored at x = 0.5
        };
        mb.Triangle(p(i, j), p(i + 1, j), p(i + 1, j + 1));
        mb.Triangle(p(i, j), p(i + 1, j + 1), p(i, j + 1));
      }
  });
  Outcome o = Optimized(a);
  ExpectExact(o);
  ASSERT_EQ(o.report.regions_skipped.size(), 1u);
  EXPECT_NE(o.report.regions_skipped[0].reason.find("TEXTURE_COORDINATES"), std::string::npos);
}

TEST(Optimizer, MixedMaterialsOnOnePlane) {
  model::Asset a;
  MeshBuilder mb;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 4; ++j) Cell(mb, i, j);
  mb.Finish(a, "Left");
  for (int i = 2; i < 4; ++i)
    for (int j = 0; j < 4; ++j) Cell(mb, i, j);
  mb.Finish(a, "Right");
  samples::FinishAsset(a);
  Outcome o = Optimized(a);
  ExpectExact(o);
  ASSERT_EQ(o.after.submeshes.size(), 2u);
  EXPECT_EQ(o.after.submeshes[0].index.indices.size(), 6u);
  EXPECT_EQ(o.after.submeshes[1].index.indices.size(), 6u);
}

TEST(Optimizer, NothingToMergeKeepsGeometryAndIndices) {
  for (const char* name : {"models_athene.mesh", "models_knot.mesh"}) {
    SCOPED_TRACE(name);
    auto path = testing::CorpusFile("ogre", name);
    auto bytes = testing::ReadBytes(path);
    Diagnostics diag;
    Result<model::Asset> a = formats::ReadAsset(path.string(), bytes, diag);
    ASSERT_TRUE(a.ok());
    model::Asset b = *a;
    ASSERT_TRUE(merge::Optimize(b, {}, diag).ok());
    EXPECT_TRUE(b == *a);
  }
}

}  // namespace
}  // namespace meshpress
