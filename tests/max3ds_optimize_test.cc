// SPDX-License-Identifier: GPL-3.0-or-later
// `optimize` on .3ds input (issue 7, item 6): every corpus .3ds read, optimized and checked by
// the independent checkers (the optimizer tests' surface checker and `diff`), and the CLI takes
// .3ds in and out.
#include <gtest/gtest.h>

#include <bit>

#include "formats/max3ds/max3ds.h"
#include "samples/sample_meshes.h"
#include "src/diff/diff.h"
#include "src/merge/merge.h"
#include "tests/surface_checker.h"
#include "tests/test_util.h"

namespace meshpress {
namespace {

TEST(Max3dsOptimize, EveryCorpusFileOptimizesExactly) {
  for (const auto& path : testing::CorpusFiles("3ds")) {
    if (path.filename() == "invalid_empty.3ds") continue;
    Diagnostics diag;
    Result<model::Asset> a = formats::max3ds::Read(testing::ReadBytes(path), diag, {});
    ASSERT_TRUE(a.ok()) << path << ": " << a.status().ToString();
    model::Asset b = *a;
    Result<merge::MergeReport> r = merge::Optimize(b, {}, diag);
    ASSERT_TRUE(r.ok()) << path << ": " << r.status().ToString();
    testing::SurfaceComparison c = testing::CompareSurfaces(*a, b);
    EXPECT_TRUE(c.Exact()) << path.filename() << ": " << c.first_problem;
    diff::DiffOptions o;
    o.samples = 20000;
    diff::DiffReport d = diff::Diff(*a, b, o);
    EXPECT_TRUE(d.geometry_equivalent) << path.filename() << ": hausdorff " << d.hausdorff
                                       << ", uv " << d.uv << ", normal " << d.normal;
    EXPECT_LE(r->triangles_after, r->triangles_before);
    EXPECT_EQ(r->triangles_after, r->lower_bound_triangles) << path.filename();
  }
}

// The corpus files are already minimal (cubes of 12 triangles, a rock), so a CAD-style grid
// box written as .3ds by us shows the merge through the .3ds reader.
TEST(Max3dsOptimize, AGridBoxFromA3dsMergesToTheLowerBound) {
  Diagnostics diag;
  std::vector<std::uint8_t> bytes =
      formats::max3ds::Write(samples::GridBox(2, 1, 0.5f, 6), {}, diag).value();
  Result<model::Asset> a = formats::max3ds::Read(bytes, diag, {});
  ASSERT_TRUE(a.ok()) << a.status().ToString();
  model::Asset b = *a;
  Result<merge::MergeReport> r = merge::Optimize(b, {}, diag);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_EQ(r->triangles_before, 432u);
  EXPECT_EQ(r->triangles_after, 12u);
  EXPECT_EQ(r->triangles_after, r->lower_bound_triangles);
  testing::SurfaceComparison c = testing::CompareSurfaces(*a, b);
  EXPECT_TRUE(c.Exact()) << c.first_problem;
  // Per-face data follow: one smoothing mask per face of the box, and on each of its two
  // triangles the two box edges visible, the new diagonal hidden.
  const model::SubMesh& sm = b.submeshes[0];
  ASSERT_EQ(sm.smoothing_groups.size(), 12u);
  ASSERT_EQ(sm.face_flags.size(), 12u);
  for (std::size_t t = 0; t < 12; ++t) {
    EXPECT_EQ(std::popcount(static_cast<unsigned>(sm.face_flags[t] & 7u)), 2) << "triangle " << t;
    EXPECT_EQ(sm.smoothing_groups[t], sm.smoothing_groups[t ^ 1]) << "triangle " << t;
  }
}

TEST(Max3dsOptimize, CliOptimizesA3dsIntoA3dsAndAMesh) {
  testing::TempDir dir;
  std::string in = testing::CorpusFile("3ds", "test1.3ds").string();
  for (const char* out : {"o.3ds", "o.mesh"}) {
    auto r = testing::Run({testing::MeshpressBinary(), "optimize", in, (dir / out).string()});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    auto d = testing::Run({testing::MeshpressBinary(), "diff", in, (dir / out).string()});
    EXPECT_EQ(d.exit_code, 0) << d.out << d.err;
  }
}

}  // namespace
}  // namespace meshpress
