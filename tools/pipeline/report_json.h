// SPDX-License-Identifier: GPL-3.0-or-later
// Every JSON document meshpress writes (reports and --json output), built in one place.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "src/diff/diff.h"
#include "src/diff/skeleton_diff.h"
#include "src/merge/merge.h"
#include "src/model/asset.h"
#include "src/model/skeleton.h"
#include "src/records/triangle_records.h"
#include "tools/pipeline/pipeline.h"
#include "tools/pipeline/publish.h"

namespace meshpress::pipeline {

// The optimizer's report (the `optimize --report` file), with a final newline.
std::string OptimizeReportJson(const merge::MergeReport& report);
// The publish report (the `publish --report` file).
std::string PublishReportJson(const PublishReport& report);
// `diff --json`: the comparison of the files `a` and `b`.
std::string DiffJson(const std::string& a, const std::string& b, const diff::DiffReport& report);
// `info --json`: what the mesh file `path` holds, and how its skeleton link resolved.
// With `bundle` (read with LoadRequest::read_materials): `materials`, each material the mesh
// names with where it is defined and its textures' files.
std::string InfoJson(const std::string& path, const model::Asset& asset,
                     const std::optional<SkeletonLink>& link = std::nullopt,
                     const model::Bundle* bundle = nullptr);
// `info --json` of a skeleton file; `findings` are CheckSkeleton's non-errors.
// `info X.material --json`: the script's materials with their techniques, passes and units.
std::string MaterialScriptInfoJson(const std::string& path,
                                   const model::BundleMaterialScript& script);

std::string SkeletonInfoJson(const std::string& path, const model::Skeleton& skeleton,
                             const std::vector<model::SkeletonFinding>& findings);
// `diff --json` of two skeletons.
std::string SkeletonDiffJson(const std::string& a, const std::string& b,
                             const diff::SkeletonDiffReport& report);
// `records --json`: every region's records and boundary loops.
std::string RecordsJson(const std::string& path, const model::Asset& asset,
                        const records::AssetRecords& records);

}  // namespace meshpress::pipeline
