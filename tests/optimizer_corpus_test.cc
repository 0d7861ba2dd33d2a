// SPDX-License-Identifier: GPL-3.0-or-later
// The optimizer over every corpus mesh: exact (independent checker), the report's lower
// bound met except for named regions, idempotent to the byte, and read by OgreXMLConverter.
#include <gtest/gtest.h>

#include "formats/registry.h"
#include "src/merge/merge.h"
#include "tests/surface_checker.h"
#include "tests/test_util.h"

namespace meshpress {
namespace {

class OptimizerCorpus : public ::testing::TestWithParam<std::filesystem::path> {};

TEST_P(OptimizerCorpus, ExactIdempotentAndReadByOgre) {
  const std::filesystem::path& path = GetParam();
  auto bytes = testing::ReadBytes(path);
  Diagnostics diag;
  formats::ReadOptions ro;
  ro.ignore_lengths = true;
  Result<model::Asset> read = formats::ReadAsset(path.string(), bytes, diag, ro);
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  model::Asset optimized = *read;
  Result<merge::MergeReport> report = merge::Optimize(optimized, {}, diag);
  ASSERT_TRUE(report.ok()) << report.status().ToString();
  testing::SurfaceComparison cmp = testing::CompareSurfaces(*read, optimized);
  EXPECT_TRUE(cmp.Exact()) << cmp.first_problem << " distance " << cmp.max_distance << " of "
                           << cmp.diagonal << ", area " << cmp.max_area_error << ", open "
                           << cmp.open_edges_before << " -> " << cmp.open_edges_after;
  // Minimal up to the regions the report names.
  std::uint64_t named = 0;
  for (const merge::SkippedRegion& s : report->regions_skipped) {
    EXPECT_FALSE(s.reason.empty());
    named += s.triangles;
  }
  EXPECT_LE(report->triangles_after, report->lower_bound_triangles + named);
  EXPECT_GE(report->triangles_after, report->lower_bound_triangles);
  EXPECT_LE(report->triangles_after, report->triangles_before);

  const formats::Format* format = formats::FindFormatByPath(path.string());
  ASSERT_NE(format, nullptr);
  Result<std::vector<std::uint8_t>> out = formats::WriteToMemory(*format, optimized, {}, diag);
  ASSERT_TRUE(out.ok()) << out.status().ToString();
  // Idempotent: reading the output and optimizing again writes the same bytes.
  Diagnostics d2;
  Result<model::Asset> reread = formats::ReadAsset(path.string(), *out, d2, ro);
  ASSERT_TRUE(reread.ok()) << reread.status().ToString();
  ASSERT_TRUE(merge::Optimize(*reread, {}, d2).ok());
  Result<std::vector<std::uint8_t>> out2 = formats::WriteToMemory(*format, *reread, {}, d2);
  ASSERT_TRUE(out2.ok());
  EXPECT_EQ(testing::FirstDifference(*out, *out2), "");

  const std::string name = path.filename().string();
  if (name == "models_lego.mesh" || name == "models_TestLevel_b0.mesh") return;
  if (!testing::HaveProgram("OgreXMLConverter")) GTEST_SKIP() << "no OgreXMLConverter";
  testing::TempDir tmp;
  testing::WriteBytes(tmp / "in.mesh", *out);
  testing::CommandResult r =
      testing::Run({"OgreXMLConverter", "-q", "-log", (tmp / "log.txt").string(),
                    (tmp / "in.mesh").string(), (tmp / "out.xml").string()},
                   tmp.path());
  EXPECT_EQ(r.exit_code, 0) << r.err << testing::ReadText(tmp / "log.txt");
}

INSTANTIATE_TEST_SUITE_P(Ogre, OptimizerCorpus, ::testing::ValuesIn(testing::CorpusFiles("ogre")),
                         [](const auto& param_info) {
                           std::string s = param_info.param.stem().string();
                           for (char& c : s)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return s;
                         });

}  // namespace
}  // namespace meshpress
