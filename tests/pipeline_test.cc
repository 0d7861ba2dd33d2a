// SPDX-License-Identifier: GPL-3.0-or-later
// The pipeline layer: load and save under the strict rule, the resolver's rules, the skeleton
// reference of a loaded mesh, publish as a job, the tolerance defaults shared by records and
// optimize, and publish's reported error against the benchmark's measurement of the same file.
#include "tools/pipeline/pipeline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "formats/registry.h"
#include "src/base/file_io.h"
#include "src/diff/surface.h"
#include "src/diff/web_error.h"
#include "tests/test_util.h"
#include "tools/pipeline/io.h"
#include "tools/pipeline/report_json.h"
#include "tools/pipeline/resolve.h"

namespace meshpress {
namespace {

namespace fs = std::filesystem;
using testing::CorpusFile;

// Nothing but the files the test put there: no output, no temporary file.
std::vector<std::string> Listing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

void Touch(const fs::path& path) {
  fs::create_directories(path.parent_path());
  testing::WriteBytes(path, {'x'});
}

pipeline::LoadRequest Input(const fs::path& path) {
  pipeline::LoadRequest r;
  r.path = path.string();
  return r;
}

TEST(PipelineIo, StrictSaveRefusesALossAndWritesNothing) {
  const fs::path in = CorpusFile("ogre", "models_ogrehead.mesh");  // distance_box LOD
  ASSERT_TRUE(fs::exists(in)) << in;
  testing::TempDir dir;
  Diagnostics diag;
  Result<model::Bundle> bundle = pipeline::Load(Input(in), diag);
  ASSERT_TRUE(bundle.ok()) << bundle.status().ToString();
  pipeline::SaveRequest save;
  save.path = (dir / "o.mesh").string();
  save.options.version = "1.4";  // has no LOD strategy
  save.strict = true;
  Status refused = pipeline::Save(bundle->meshes[0].asset, save, diag);
  EXPECT_EQ(refused.code(), ErrorCode::kStrict) << refused.ToString();
  EXPECT_TRUE(diag.Names("lod_strategy"));
  EXPECT_TRUE(Listing(dir.path()).empty());

  save.strict = false;
  Diagnostics again;
  EXPECT_TRUE(pipeline::Save(bundle->meshes[0].asset, save, again).ok());
  EXPECT_TRUE(again.HasLoss());
  EXPECT_EQ(Listing(dir.path()), std::vector<std::string>{"o.mesh"});

  // A lossless save passes under strict and keeps the bytes.
  save.path = (dir / "same.mesh").string();
  save.options.version.clear();
  Diagnostics clean;
  EXPECT_TRUE(pipeline::Save(bundle->meshes[0].asset, save, clean).ok());
  EXPECT_FALSE(clean.HasLoss());
  EXPECT_EQ(testing::FirstDifference(testing::ReadBytes(in), testing::ReadBytes(dir / "same.mesh")),
            "");
}

TEST(PipelineIo, FailuresSayWhatAndWhere) {
  testing::TempDir dir;
  Diagnostics diag;
  Result<model::Bundle> missing = pipeline::Load(Input(dir / "missing.mesh"), diag);
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.status().code(), ErrorCode::kIoError);

  std::vector<std::uint8_t> bytes = testing::ReadBytes(CorpusFile("ogre", "models_robot.mesh"));
  bytes.resize(bytes.size() / 2);
  testing::WriteBytes(dir / "cut.mesh", bytes);
  Result<model::Bundle> cut = pipeline::Load(Input(dir / "cut.mesh"), diag);
  ASSERT_FALSE(cut.ok());
  EXPECT_EQ(cut.status().code(), ErrorCode::kInvalidInput);
  EXPECT_EQ(cut.status().location().rfind((dir / "cut.mesh").string() + ", offset 0x", 0), 0u)
      << cut.status().ToString();

  pipeline::SaveRequest unknown;
  unknown.path = (dir / "o.unknown").string();
  EXPECT_EQ(pipeline::Save(model::Asset{}, unknown, diag).code(), ErrorCode::kUnsupported);
  // Options the format cannot honour are named as the setting they are, not as a flag.
  pipeline::SaveRequest xml;
  xml.path = (dir / "o.mesh.xml").string();
  xml.options.version = "1.8";
  Status s = pipeline::Save(model::Asset{}, xml, diag);
  EXPECT_EQ(s.code(), ErrorCode::kUnsupported);
  EXPECT_EQ(s.setting(), Setting::kVersionOrByteOrder);
  EXPECT_EQ(s.message().find("--"), std::string::npos) << s.message();
  EXPECT_EQ(Listing(dir.path()), std::vector<std::string>{"cut.mesh"});
}

TEST(Resolver, ExactNameFirstThenLetterCaseThenBackslashesThenBaseName) {
  testing::TempDir dir;
  const fs::path first = dir / "first", second = dir / "second";
  Touch(first / "Exact.skeleton");
  Touch(first / "lower.skeleton");
  Touch(first / "textures" / "Foo.png");
  Touch(first / "Bar.png");
  Touch(first / "Sub" / "Deep.png");
  Touch(second / "Exact.skeleton");
  Touch(second / "LOWER.skeleton");
  const pipeline::Resolver resolver({first, second});
  using R = model::Resolution;

  auto found = resolver.Find("Exact.skeleton");
  ASSERT_TRUE(found);
  EXPECT_EQ(found->path, first / "Exact.skeleton");  // the first folder wins
  EXPECT_TRUE(found->resolution.exact());

  // An exact name in a later folder beats a letter-case match in an earlier one (Ogre's
  // case-sensitive index is searched before the case-insensitive one).
  found = resolver.Find("LOWER.skeleton");
  ASSERT_TRUE(found);
  EXPECT_EQ(found->path, second / "LOWER.skeleton");
  EXPECT_TRUE(found->resolution.exact());
  found = resolver.Find("Lower.Skeleton");
  ASSERT_TRUE(found);
  EXPECT_EQ(found->path, first / "lower.skeleton");
  EXPECT_EQ(found->resolution, (R{.letter_case = true}));

  found = resolver.Find("textures\\Foo.png");
  ASSERT_TRUE(found);
  EXPECT_EQ(found->path, first / "textures" / "Foo.png");
  EXPECT_EQ(found->resolution, (R{.backslashes = true}));

  found = resolver.Find("SUB\\deep.PNG");
  ASSERT_TRUE(found);
  EXPECT_EQ(found->path, first / "Sub" / "Deep.png");
  EXPECT_EQ(found->resolution, (R{.letter_case = true, .backslashes = true}));

  found = resolver.Find("C:\\export\\textures\\Bar.png");
  ASSERT_TRUE(found);
  EXPECT_EQ(found->path, first / "Bar.png");
  EXPECT_EQ(found->resolution, (R{.backslashes = true, .base_name = true}));
  found = resolver.Find("maps/bar.PNG");
  ASSERT_TRUE(found);
  EXPECT_EQ(found->path, first / "Bar.png");
  EXPECT_EQ(found->resolution, (R{.letter_case = true, .base_name = true}));

  // A name never leads out of the folders: only its base name is looked for.
  Touch(dir / "outside.skeleton");
  EXPECT_FALSE(resolver.Find("../outside.skeleton"));
  EXPECT_FALSE(resolver.Find((dir / "outside.skeleton").string()));
  found = resolver.Find((dir / "Exact.skeleton").string());
  ASSERT_TRUE(found);
  EXPECT_EQ(found->path, first / "Exact.skeleton");
  EXPECT_EQ(found->resolution, (R{.base_name = true}));

  EXPECT_FALSE(resolver.Find("missing.skeleton"));
  EXPECT_FALSE(resolver.Find(""));
  EXPECT_FALSE(resolver.Find("textures"));  // a folder is not a file
}

TEST(PipelineLoad, ResolvesTheSkeletonLinkBesideTheMeshWithoutReadingIt) {
  const fs::path mesh = CorpusFile("ogre-media/models", "ninja.mesh");
  ASSERT_TRUE(fs::exists(mesh)) << mesh;
  Diagnostics diag;
  Result<model::Bundle> bundle = pipeline::Load(Input(mesh), diag);
  ASSERT_TRUE(bundle.ok()) << bundle.status().ToString();
  ASSERT_EQ(bundle->meshes.size(), 1u);
  EXPECT_EQ(bundle->meshes[0].file.path, mesh);
  EXPECT_EQ(bundle->meshes[0].file.format, "ogre-mesh");
  ASSERT_EQ(bundle->references.size(), 1u);
  const model::Reference& r = bundle->references[0];
  EXPECT_EQ(r.kind, model::ReferenceKind::kSkeleton);
  EXPECT_EQ(r.name, "ninja.skeleton");
  EXPECT_EQ(r.mesh, 0u);
  EXPECT_EQ(r.part, "skeleton");
  ASSERT_TRUE(r.path);
  EXPECT_EQ(*r.path, mesh.parent_path() / "ninja.skeleton");
  EXPECT_TRUE(r.resolution.exact());
  EXPECT_TRUE(diag.empty());  // a reference is not a warning
}

TEST(PipelineLoad, AMissingSkeletonIsAReferenceWithoutAPath) {
  const fs::path mesh = CorpusFile("ogre", "models_ninja.mesh");  // no ninja.skeleton beside it
  ASSERT_TRUE(fs::exists(mesh)) << mesh;
  ASSERT_FALSE(fs::exists(mesh.parent_path() / "ninja.skeleton"));
  Diagnostics diag;
  Result<model::Bundle> bundle = pipeline::Load(Input(mesh), diag);
  ASSERT_TRUE(bundle.ok()) << bundle.status().ToString();
  ASSERT_EQ(bundle->references.size(), 1u);
  EXPECT_EQ(bundle->references[0].name, "ninja.skeleton");
  EXPECT_FALSE(bundle->references[0].path);
  EXPECT_TRUE(diag.empty());

  // The search folders come after the mesh's own.
  pipeline::LoadRequest request = Input(mesh);
  request.search_folders = {CorpusFile("ogre-media/models", "")};
  bundle = pipeline::Load(request, diag);
  ASSERT_TRUE(bundle.ok());
  ASSERT_TRUE(bundle->references[0].path);
  EXPECT_EQ(*bundle->references[0].path, CorpusFile("ogre-media/models", "ninja.skeleton"));

  // No skeleton link, no reference.
  bundle = pipeline::Load(Input(CorpusFile("ogre", "models_cube.mesh")), diag);
  ASSERT_TRUE(bundle.ok());
  EXPECT_TRUE(bundle->references.empty());
}

TEST(PipelinePublish, WritesTheFileAndItsReport) {
  const fs::path in = CorpusFile("ogre", "models_knot.mesh");
  ASSERT_TRUE(fs::exists(in)) << in;
  testing::TempDir dir;
  pipeline::PublishRequest request;
  request.input = Input(in);
  request.output = (dir / "knot.glb").string();
  request.report_path = (dir / "knot.json").string();
  pipeline::PublishResult r = pipeline::Publish(request);
  ASSERT_TRUE(r.outcome.ok()) << r.outcome.status.ToString();
  EXPECT_EQ(r.report.format, "glb");
  EXPECT_TRUE(r.report.optimize);
  EXPECT_EQ(r.report.bytes, fs::file_size(dir / "knot.glb"));
  EXPECT_EQ(testing::ReadText(dir / "knot.json"), pipeline::PublishReportJson(r.report));
  EXPECT_GT(r.report.triangles, 0u);
  EXPECT_LE(r.report.max_error_achieved, r.report.max_error_requested);
  // What publish writes is what the registry reads back.
  Diagnostics diag;
  std::vector<std::uint8_t> bytes = testing::ReadBytes(dir / "knot.glb");
  Result<model::Asset> back = formats::ReadAsset(request.output, bytes, diag);
  ASSERT_TRUE(back.ok()) << back.status().ToString();
  EXPECT_EQ(model::ComputeStats(*back).triangles, r.report.triangles);
}

TEST(PipelinePublish, RefusesBeforeAnyWork) {
  testing::TempDir dir;
  pipeline::PublishRequest request;
  request.input = Input(CorpusFile("ogre", "models_ogrehead.mesh"));  // its edge lists go
  request.output = (dir / "head.drc").string();
  request.options.draco = false;
  pipeline::PublishResult r = pipeline::Publish(request);
  EXPECT_EQ(r.outcome.status.code(), ErrorCode::kUnsupported);
  EXPECT_EQ(r.outcome.status.setting(), Setting::kDraco);
  EXPECT_EQ(r.outcome.step, pipeline::Step::kProcess);
  EXPECT_TRUE(r.outcome.diagnostics.empty());  // not optimized, not written
  EXPECT_FALSE(r.report.optimize);

  request.output = (dir / "head.mesh").string();
  request.options.draco = true;
  r = pipeline::Publish(request);
  EXPECT_EQ(r.outcome.status.code(), ErrorCode::kUnsupported);

  // The strict rule is the save step's, as for convert.
  request.output = (dir / "head.glb").string();
  request.strict = true;
  r = pipeline::Publish(request);
  EXPECT_EQ(r.outcome.status.code(), ErrorCode::kStrict);
  EXPECT_EQ(r.outcome.step, pipeline::Step::kSave);
  EXPECT_TRUE(r.outcome.diagnostics.HasLoss());
  EXPECT_TRUE(Listing(dir.path()).empty());
}

TEST(Tolerances, OneGivenAloneLeavesTheOtherUnbounded) {
  using records::RecordOptions;
  auto resolved = [](double angle, double distance) {
    RecordOptions o = RecordOptions{.angle_degrees = angle, .distance = distance}.Resolved();
    return std::pair(o.angle_degrees, o.distance);
  };
  EXPECT_EQ(resolved(5, 0), std::pair(5.0, double{INFINITY}));
  EXPECT_EQ(resolved(0, 0.01), std::pair(90.0, 0.01));
  EXPECT_EQ(resolved(2, 0.01), std::pair(2.0, 0.01));
  EXPECT_EQ(resolved(0, 0), std::pair(0.0, 0.0));
  EXPECT_TRUE(RecordOptions{}.Resolved().exact());
}

// `records --angle 5` shows the regions `optimize --angle 5` merges (records used to take the
// missing distance as 0, optimize as unbounded).
TEST(Tolerances, RecordsAndOptimizeSeeTheSameRegions) {
  const fs::path in = CorpusFile("ogre", "models_sphere.mesh");
  ASSERT_TRUE(fs::exists(in)) << in;
  testing::TempDir dir;
  auto regions = [&](double angle, double distance) {
    pipeline::RecordsRequest request{Input(in), {}};
    request.options.angle_degrees = angle;
    request.options.distance = distance;
    pipeline::RecordsResult r = pipeline::Records(request);
    EXPECT_TRUE(r.outcome.ok()) << r.outcome.status.ToString();
    std::uint64_t n = 0;
    for (const records::TriangleRecordSet& set : r.records.submeshes) n += set.regions.size();
    return n;
  };
  auto merged = [&](double angle, double distance) {
    pipeline::OptimizeRequest request;
    request.input = Input(in);
    request.options.angle_degrees = angle;
    request.options.distance = distance;
    request.output.path = (dir / "o.mesh").string();
    pipeline::OptimizeResult r = pipeline::Optimize(request);
    EXPECT_TRUE(r.outcome.ok()) << r.outcome.status.ToString();
    return r.report;
  };
  const std::uint64_t exact = regions(0, 0);
  const std::uint64_t angle_only = regions(5, 0);
  EXPECT_NE(angle_only, exact);  // the tolerance matters on this mesh
  EXPECT_EQ(angle_only, regions(5, INFINITY));
  EXPECT_EQ(angle_only, merged(5, 0).regions);
  EXPECT_EQ(merged(5, 0).triangles_after, merged(5, INFINITY).triangles_after);
  const std::uint64_t distance_only = regions(0, 0.01);
  EXPECT_EQ(distance_only, regions(90, 0.01));
  EXPECT_EQ(distance_only, merged(0, 0.01).regions);
  EXPECT_EQ(exact, merged(0, 0).regions);
}

// Every corpus mesh publish can write (a few have no triangles or do not read).
std::vector<fs::path> PublishableCorpus() {
  std::vector<fs::path> files = testing::CorpusFiles("ogre");
  for (const fs::path& f : testing::CorpusFiles("3ds")) files.push_back(f);
  return files;
}

struct Published {
  bool ok = false;
  pipeline::PublishReport report;
  model::Asset input, decoded;
};

Published PublishGlb(const fs::path& in, const fs::path& out, bool optimize) {
  Published p;
  pipeline::PublishRequest request;
  request.input = Input(in);
  request.output = out.string();
  request.options.optimize = optimize;
  pipeline::PublishResult r = pipeline::Publish(request);
  if (!r.outcome.ok()) return p;
  p.report = r.report;
  Diagnostics diag;
  Result<model::Bundle> input = pipeline::Load(request.input, diag);
  Result<model::Bundle> decoded = pipeline::Load(Input(out), diag);
  EXPECT_TRUE(input.ok() && decoded.ok()) << in;
  if (!input.ok() || !decoded.ok()) return p;
  p.input = std::move(input->meshes[0].asset);
  p.decoded = std::move(decoded->meshes[0].asset);
  p.ok = true;
  return p;
}

diff::Corners CornersOf(const model::Asset& a) { return diff::CornersOf(diff::BuildSurface(a)); }

// Publish's reported error is the web-error measurement of src/diff as the benchmark makes it
// (diff::MeasureWebError over the triangles as corners, one submesh): without the optimize
// step the encoded mesh is the input, so both figures agree exactly; with it, the surface
// distance (to the input in both) agrees, and publish's vertex figure (to the optimized mesh,
// whose vertices are some of the input's) is at least the benchmark's one-way figure.
TEST(WebError, PublishReportsWhatTheBenchmarkMeasures) {
  const std::vector<fs::path> files = PublishableCorpus();
  ASSERT_FALSE(files.empty()) << "no corpus under " << testing::CorpusDir();
  testing::TempDir dir;
  diff::DiffOptions options;
  options.samples = 0;  // publish's sampling: one area-weighted sample per triangle on average
  std::size_t compared = 0;
  for (const fs::path& in : files) {
    SCOPED_TRACE(in.filename().string());
    for (bool optimize : {false, true}) {
      Published p = PublishGlb(in, dir / "out.glb", optimize);
      if (!p.ok) continue;
      const diff::WebError e =
          diff::MeasureWebError(CornersOf(p.input), CornersOf(p.decoded), options);
      EXPECT_EQ(e.surface.hausdorff, p.report.hausdorff);
      if (optimize) {
        EXPECT_LE(e.attributes.position_max, p.report.vertex_deviation);
      } else {
        EXPECT_EQ(e.vertex_deviation, p.report.vertex_deviation);
        EXPECT_EQ(std::max(e.vertex_deviation, e.surface.hausdorff), p.report.max_error_achieved);
        ++compared;
      }
    }
  }
  EXPECT_GE(compared, 50u);
}

// The same with the benchmark's binary, which decodes the .glb with its own reader (plain
// accessors and Draco primitives, not our glTF reader) before measuring.
TEST(WebError, GlbErrorMeasuresWhatPublishReports) {
  const std::string glb_error = MESHPRESS_GLB_ERROR;
  if (glb_error.empty())
    GTEST_SKIP()
        << "tools/bench/glb_error is not built in this configuration (MESHPRESS_BENCH off)";
  const std::vector<fs::path> files = PublishableCorpus();
  ASSERT_FALSE(files.empty()) << "no corpus under " << testing::CorpusDir();
  testing::TempDir dir;
  std::size_t compared = 0;
  for (const fs::path& in : files) {
    SCOPED_TRACE(in.filename().string());
    Published p = PublishGlb(in, dir / "out.glb", false);
    if (!p.ok) continue;
    testing::CommandResult r = testing::Run(
        {glb_error, in.string(), (dir / "out.glb").string(), "--json", "--samples", "0"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["hausdorff"].get<double>(), p.report.hausdorff);
    EXPECT_EQ(j["vertex_deviation"].get<double>(), p.report.vertex_deviation);
    ++compared;
  }
  EXPECT_GE(compared, 50u);
}

}  // namespace
}  // namespace meshpress
