// SPDX-License-Identifier: GPL-3.0-or-later
// `meshpress publish IN OUT.glb|OUT.drc`: optimize losslessly, compress with Draco, measure.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "tools/meshpress/cli.h"

namespace meshpress::cli {

void AddPublishCommand(CLI::App& app, int& exit_code) {
  struct Args {
    std::string in, out, report;
    std::vector<std::string> materials, textures;
    double max_error = 0;
    bool no_optimize = false, no_draco = false, strict = false;
    InputOptions input;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "publish",
      "Optimize, then compress for the web: glTF .glb (KHR_draco_mesh_compression) "
      "or Draco .drc; the decoded result's error is measured and reported");
  cmd->add_option("IN", args->in, "Input file")->required();
  cmd->add_option("OUT", args->out, "Output file: .glb or .drc")->required();
  cmd->add_option("--max-error", args->max_error,
                  "Largest position error quantization may introduce, in model units "
                  "(default: 1e-4 of the bounding-box diagonal)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--no-optimize", args->no_optimize, "Skip the lossless coplanar merge");
  cmd->add_flag("--no-draco", args->no_draco,
                ".glb: plain glTF without Draco compression (exact floats)");
  cmd->add_option("--report", args->report, "Write the JSON report to this file");
  cmd->add_flag("--strict", args->strict,
                "Refuse (exit 5, nothing written) when the output cannot carry part of the input");
  cmd->add_option("--materials", args->materials,
                  ".glb: a folder of .material scripts, after the mesh's own (repeatable)");
  cmd->add_option("--textures", args->textures,
                  ".glb: a folder of textures, after the script's and the mesh's (repeatable)");
  AddInputOptions(cmd, args->input);
  cmd->callback([args, &exit_code] {
    pipeline::PublishRequest request;
    request.input = Input(args->in, args->input);
    request.input.material_folders.assign(args->materials.begin(), args->materials.end());
    request.input.texture_folders.assign(args->textures.begin(), args->textures.end());
    request.output = args->out;
    request.options.optimize = !args->no_optimize;
    request.options.draco = !args->no_draco;
    request.options.max_error = args->max_error;
    request.strict = args->strict;
    request.report_path = args->report;
    pipeline::PublishResult result = pipeline::Publish(request);
    exit_code = Finish(result.outcome);
    if (exit_code != kExitOk) return;
    const pipeline::PublishReport& report = result.report;
    std::fprintf(
        stderr,
        "meshpress: publish: %llu triangles in %zu mesh(es), %llu bytes (%s), max error "
        "%.3g achieved (%.3g requested, %.2g of the diagonal), %.3f s\n",
        static_cast<unsigned long long>(report.triangles), report.meshes.size(),
        static_cast<unsigned long long>(report.bytes), report.draco ? "Draco" : "uncompressed",
        report.max_error_achieved, report.max_error_requested,
        report.diagonal > 0 ? report.max_error_achieved / report.diagonal : 0.0, report.seconds);
  });
}

}  // namespace meshpress::cli
