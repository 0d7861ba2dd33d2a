// SPDX-License-Identifier: GPL-3.0-or-later
// Every JSON document meshpress writes (reports and --json output), built in one place.
#pragma once

#include <string>

#include "src/diff/diff.h"
#include "src/merge/merge.h"
#include "src/model/asset.h"
#include "src/records/triangle_records.h"
#include "tools/pipeline/publish.h"

namespace meshpress::pipeline {

// The optimizer's report (the `optimize --report` file), with a final newline.
std::string OptimizeReportJson(const merge::MergeReport& report);
// The publish report (the `publish --report` file).
std::string PublishReportJson(const PublishReport& report);
// `diff --json`: the comparison of the files `a` and `b`.
std::string DiffJson(const std::string& a, const std::string& b, const diff::DiffReport& report);
// `info --json`: what the file `path` holds.
std::string InfoJson(const std::string& path, const model::Asset& asset);
// `records --json`: every region's records and boundary loops.
std::string RecordsJson(const std::string& path, const model::Asset& asset,
                        const records::AssetRecords& records);

}  // namespace meshpress::pipeline
