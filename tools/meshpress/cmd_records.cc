// SPDX-License-Identifier: GPL-3.0-or-later
// `meshpress records IN [--json]`: the paper's view of a mesh: JL_triangle records per
// submesh, JL_group1 (no mergeable neighbour), JL_group2 and its regions.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "src/base/json.h"
#include "src/records/triangle_records.h"
#include "tools/meshpress/cli.h"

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
    Diagnostics diag;
    Result<model::Asset> asset = LoadAsset(args->in, diag, args->input);
    PrintWarnings(diag);
    if (!asset.ok()) {
      exit_code = Fail(asset.status(), true);
      return;
    }
    records::RecordOptions ro;
    ro.angle_degrees = args->angle;
    ro.distance = args->distance;
    Result<records::AssetRecords> rec = records::BuildRecords(*asset, ro);
    if (!rec.ok()) {
      exit_code = Fail(rec.status(), true);
      return;
    }
    if (!args->json) {
      std::printf("%-8s %-32s %10s %10s %10s %8s\n", "submesh", "material", "records", "group1",
                  "group2", "regions");
      for (const records::TriangleRecordSet& set : rec->submeshes) {
        std::printf("%-8u %-32s %10zu %10zu %10zu %8zu%s%s\n", set.submesh,
                    asset->submeshes[set.submesh].material.c_str(), set.records.size(),
                    set.group1.size(), set.group2.size(), set.regions.size(),
                    set.skip_reason.empty() ? "" : "  skipped: ", set.skip_reason.c_str());
      }
      exit_code = kExitOk;
      return;
    }
    JsonWriter j;
    j.BeginObject();
    j.String("file", args->in);
    j.BeginArray("submeshes");
    for (const records::TriangleRecordSet& set : rec->submeshes) {
      j.BeginObject();
      j.UInt("submesh", set.submesh);
      j.String("material", asset->submeshes[set.submesh].material);
      if (!set.skip_reason.empty()) j.String("skipped", set.skip_reason);
      j.UInt("records", set.records.size());
      j.UInt("group1", set.group1.size());
      j.UInt("group2", set.group2.size());
      j.UInt("regions", set.regions.size());
      j.BeginArray("region_list");
      for (std::uint32_t r = 0; r < set.regions.size(); ++r) {
        j.BeginObject();
        j.UInt("id", r);
        j.BeginArray("records");
        for (std::uint32_t t : set.regions[r]) j.UInt("", t);
        j.EndArray();
        j.BeginArray("boundary_loops");
        for (const auto& loop : records::BoundaryLoops(set, r)) {
          j.BeginArray();
          for (std::uint32_t p : loop) {
            j.BeginArray();
            for (double c : rec->positions[p]) j.Double("", c);
            j.EndArray();
          }
          j.EndArray();
        }
        j.EndArray();
        j.EndObject();
      }
      j.EndArray();
      j.EndObject();
    }
    j.EndArray();
    j.EndObject();
    std::printf("%s\n", j.str().c_str());
    exit_code = kExitOk;
  });
}

}  // namespace meshpress::cli
