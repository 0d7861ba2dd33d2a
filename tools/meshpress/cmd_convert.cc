// SPDX-License-Identifier: GPL-3.0-or-later
// `meshpress convert IN OUT`: format, version and byte-order conversion without loss, of a
// mesh or a skeleton.
#include <CLI/CLI.hpp>

#include "tools/meshpress/cli.h"

namespace meshpress::cli {

void AddConvertCommand(CLI::App& app, int& exit_code) {
  struct Args {
    std::string in, out, version, endian, skeleton;
    bool strict = false;
    InputOptions input;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd =
      app.add_subcommand("convert", "Convert a mesh or skeleton between formats and versions");
  cmd->add_option("IN", args->in, "Input file")->required();
  cmd->add_option("OUT", args->out, "Output file (format from its extension)")->required();
  cmd->add_option("--format-version", args->version,
                  "Output format version (Ogre .mesh: 1.100, 1.8, 1.7, 1.4, 1.0; .skeleton: 1.8, "
                  "1.10); default: the input's")
      ->check(CLI::IsMember(
          {"1.100", "1.10", "1.8", "1.80", "1.7", "1.41", "1.4", "1.40", "1.1", "1.0", "1.30"}));
  cmd->add_option("--endian", args->endian, "Output byte order; default: the input's")
      ->check(CLI::IsMember({"little", "big"}));
  cmd->add_flag("--strict", args->strict,
                "Refuse (exit 5, nothing written) when the output cannot hold everything");
  cmd->add_option("--skeleton", args->skeleton,
                  "The mesh's skeleton file, checked against its bone assignments (default: the "
                  "one its link names, next to it)");
  AddInputOptions(cmd, args->input);
  cmd->callback([args, &exit_code] {
    pipeline::ConvertRequest request;
    request.input = Input(args->in, args->input);
    request.input.skeleton_path = args->skeleton;
    request.output.path = args->out;
    request.output.options.version = args->version;
    request.output.options.axis_conversion = !args->input.no_axis_conversion;
    if (!args->endian.empty())
      request.output.options.byte_order =
          args->endian == "big" ? ByteOrder::kBig : ByteOrder::kLittle;
    request.output.strict = args->strict;
    exit_code = Finish(pipeline::Convert(request).outcome);
  });
}

}  // namespace meshpress::cli
