// SPDX-License-Identifier: GPL-3.0-or-later
// `meshpress records IN [--json]`: the paper's view of a mesh: JL_triangle records per
// submesh, JL_group1 (no mergeable neighbour), JL_group2 and its regions.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "src/records/triangle_records.h"
#include "tools/meshpress/cli.h"
#include "tools/pipeline/report_json.h"

namespace meshpress::cli {

void AddRecordsCommand(CLI::App& app, int& exit_code) {
  struct Args {
    std::string in;
    bool json = false;
    double angle = 0, distance = 0;
    InputOptions input;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "records", "Triangle records, JL_group1 / JL_group2 and merge regions per submesh");
  cmd->add_option("IN", args->in, "Input file")->required();
  cmd->add_flag("--json", args->json, "JSON with every region's records and boundary loops");
  cmd->add_option("--angle", args->angle,
                  "Normal angle tolerance in degrees (default exact; alone: any distance)")
      ->check(CLI::Range(0.0, 90.0));
  cmd->add_option("--distance", args->distance,
                  "Plane distance tolerance in model units (alone: any angle)")
      ->check(CLI::NonNegativeNumber);
  AddInputOptions(cmd, args->input);
  cmd->callback([args, &exit_code] {
    pipeline::RecordsRequest request;
    request.input = Input(args->in, args->input);
    request.options.angle_degrees = args->angle;
    request.options.distance = args->distance;
    pipeline::RecordsResult r = pipeline::Records(request);
    exit_code = Finish(r.outcome);
    if (exit_code != kExitOk) return;
    const model::Asset& asset = r.bundle.meshes[0].asset;
    if (args->json) {
      std::printf("%s\n", pipeline::RecordsJson(args->in, asset, r.records).c_str());
      return;
    }
    std::printf("%-8s %-32s %10s %10s %10s %8s\n", "submesh", "material", "records", "group1",
                "group2", "regions");
    for (const records::TriangleRecordSet& set : r.records.submeshes) {
      std::printf("%-8u %-32s %10zu %10zu %10zu %8zu%s%s\n", set.submesh,
                  asset.submeshes[set.submesh].material.c_str(), set.records.size(),
                  set.group1.size(), set.group2.size(), set.regions.size(),
                  set.skip_reason.empty() ? "" : "  skipped: ", set.skip_reason.c_str());
    }
  });
}

}  // namespace meshpress::cli
