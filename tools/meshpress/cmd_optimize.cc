// SPDX-License-Identifier: GPL-3.0-or-later
// `meshpress optimize IN OUT [--report FILE.json]`: the lossless coplanar merge.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "src/merge/merge.h"
#include "tools/meshpress/cli.h"

namespace meshpress::cli {

void AddOptimizeCommand(CLI::App& app, int& exit_code) {
  struct Args {
    std::string in, out, report;
    double angle = 0, distance = 0;
    bool strict = false;
    InputOptions input;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "optimize", "Merge coplanar triangles losslessly into the fewest triangles");
  cmd->add_option("IN", args->in, "Input file")->required();
  cmd->add_option("OUT", args->out, "Output file (format from its extension)")->required();
  cmd->add_option("--report", args->report, "Write the JSON report to this file");
  cmd->add_option("--angle", args->angle,
                  "Merge near-planar faces: normal angle tolerance in degrees (default: exact; "
                  "alone: any distance)")
      ->check(CLI::Range(0.0, 90.0));
  cmd->add_option("--distance", args->distance,
                  "Merge near-planar faces: distance to the plane in model units (alone: any "
                  "angle)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--strict", args->strict,
                "Refuse (exit 5, nothing written) when derived data would be dropped");
  AddInputOptions(cmd, args->input);
  cmd->callback([args, &exit_code] {
    pipeline::OptimizeRequest request;
    request.input = Input(args->in, args->input);
    request.options.angle_degrees = args->angle;
    request.options.distance = args->distance;
    request.output.path = args->out;
    request.output.options.axis_conversion = !args->input.no_axis_conversion;  // .3ds as it came
    request.output.strict = args->strict;
    request.report_path = args->report;
    pipeline::OptimizeResult result = pipeline::Optimize(request);
    exit_code = Finish(result.outcome);
    if (exit_code != kExitOk) return;
    const merge::MergeReport& r = result.report;
    std::fprintf(stderr,
                 "meshpress: optimize: %llu -> %llu triangles (lower bound %llu), %llu -> %llu "
                 "vertices, %llu of %llu regions merged, %zu skipped, %.3f s\n",
                 static_cast<unsigned long long>(r.triangles_before),
                 static_cast<unsigned long long>(r.triangles_after),
                 static_cast<unsigned long long>(r.lower_bound_triangles),
                 static_cast<unsigned long long>(r.vertices_before),
                 static_cast<unsigned long long>(r.vertices_after),
                 static_cast<unsigned long long>(r.regions_merged),
                 static_cast<unsigned long long>(r.regions), r.regions_skipped.size(), r.seconds);
  });
}

}  // namespace meshpress::cli
