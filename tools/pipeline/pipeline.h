// SPDX-License-Identifier: GPL-3.0-or-later
// The jobs of meshpress, one request and one result each: load, the core step, save. The
// command line, the tests and other front ends call these; they only parse and print.
#pragma once

#include <cstdint>
#include <string>

#include "src/base/diagnostics.h"
#include "src/base/status.h"
#include "src/diff/diff.h"
#include "src/diff/skeleton_diff.h"
#include "src/merge/merge.h"
#include "src/model/bone_link.h"
#include "src/model/bundle.h"
#include "src/records/triangle_records.h"
#include "tools/pipeline/io.h"
#include "tools/pipeline/publish.h"

namespace meshpress::pipeline {

// The step of a job a failure happened in: the same error means different things on the way
// in and on the way out (an unreadable input, an unwritable output).
enum class Step : std::uint8_t { kLoad, kProcess, kSave };

// How a job ended, and what it warned of on the way.
struct Outcome {
  Diagnostics diagnostics;  // every step's warnings, in order
  Status status;            // ok, or why the job stopped
  Step step = Step::kLoad;  // the step that failed (when !status.ok())
  bool ok() const { return status.ok(); }
  // Keeps `s` as the job's failure in `at` when it is one; returns s.ok().
  bool Check(Status s, Step at);
};

// How the skeleton link of a mesh resolved, and how its bone assignments fit the skeleton.
struct SkeletonLink {
  // The bundle's skeleton reference: the name as the mesh gives it ("" when only the caller
  // named a file), the file it resolved to and how, the read error of a found file.
  model::Reference reference;
  std::size_t bones = 0;       // when read
  model::BoneLinkCheck check;  // when read
  bool found() const { return reference.path.has_value(); }
  bool read() const { return reference.loaded.has_value(); }
  bool ok() const { return read() && check.ok(); }
};
// The link of mesh 0 of `bundle`, or none when it links no skeleton.
std::optional<SkeletonLink> LinkOf(const model::Bundle& bundle);
// One sentence for people: "skeleton 'robot.skeleton' found next to the mesh (18 bones);
// every bone assignment names one of its bones".
std::string Describe(const SkeletonLink& link);

// `meshpress info`: what a mesh or skeleton file holds. A mesh's linked skeleton is read and
// checked (`link`).
struct InfoRequest {
  LoadRequest input;
};
struct InfoResult {
  Outcome outcome;
  model::Bundle bundle;
  std::optional<SkeletonLink> link;
  // For a skeleton file: every finding of model::CheckSkeleton that is not an error (what
  // Ogre accepts and glTF will not: unsorted keyframes...).
  std::vector<model::SkeletonFinding> findings;
};
InfoResult Info(const InfoRequest& request);

// The parts an asset has, as `info` lists them.
struct PresentParts {
  bool lod = false, edge_lists = false, poses = false, animations = false;
  bool bone_assignments = false, skeleton = false, shared_geometry = false;
};
PresentParts Present(const model::Asset& asset);
// A vertex declaration as `info` writes it: "position:float3 normal:float3 texcoord0:float2".
std::string Declaration(const model::VertexData& geometry);

// `meshpress convert`: format, version and byte-order conversion without loss, of a mesh or
// a skeleton. For a mesh, its skeleton link is reported as a note (Describe).
struct ConvertRequest {
  LoadRequest input;
  SaveRequest output;
};
struct ConvertResult {
  Outcome outcome;
};
ConvertResult Convert(const ConvertRequest& request);

// `meshpress records`: the paper's records, groups and regions.
struct RecordsRequest {
  LoadRequest input;
  records::RecordOptions options;
};
struct RecordsResult {
  Outcome outcome;
  model::Bundle bundle;
  records::AssetRecords records;
};
RecordsResult Records(const RecordsRequest& request);

// `meshpress optimize`: the lossless (or toleranced) coplanar merge.
struct OptimizeRequest {
  LoadRequest input;
  merge::MergeOptions options;
  SaveRequest output;
  std::string report_path;  // the JSON report (OptimizeReportJson) is written here; empty: not
};
struct OptimizeResult {
  Outcome outcome;
  merge::MergeReport report;
};
OptimizeResult Optimize(const OptimizeRequest& request);

// `meshpress diff`: structural and geometric comparison, and optionally a picture of it; of
// two meshes or of two skeletons (their poses, Ogre's way: diff::DiffSkeletons).
struct DiffRequest {
  LoadRequest a, b;
  diff::DiffOptions options;
  diff::SkeletonDiffOptions skeleton_options;
  std::string image_path;  // a before/after/heat-map PNG is written here; empty: not
};
struct DiffResult {
  Outcome outcome;
  bool compared = false;   // both loaded, `report` filled (even when the image then failed)
  bool skeletons = false;  // A and B are skeletons: `skeleton_report` is filled, not `report`
  diff::DiffReport report;
  diff::SkeletonDiffReport skeleton_report;
  bool equivalent() const { return skeletons ? skeleton_report.equivalent : report.equivalent; }
};
DiffResult Diff(const DiffRequest& request);

// `meshpress publish`: optimize, compress for the web, measure the decoded result.
struct PublishRequest {
  LoadRequest input;
  std::string output;  // .glb or .drc
  PublishOptions options;
  bool strict = false;      // see SaveRequest::strict
  std::string report_path;  // the JSON report (PublishReportJson) is written here; empty: not
};
struct PublishResult {
  Outcome outcome;
  PublishReport report;
};
PublishResult Publish(const PublishRequest& request);

}  // namespace meshpress::pipeline
