// SPDX-License-Identifier: GPL-3.0-or-later
// The meshpress command line: parse arguments, run one command, map the result to an exit code.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "tools/meshpress/cli.h"

#ifndef MESHPRESS_VERSION
#define MESHPRESS_VERSION "unknown"
#endif

int main(int argc, char** argv) {
  namespace cli = meshpress::cli;
  CLI::App app{"meshpress: lossless Ogre3D / 3DS mesh conversion and optimisation"};
  app.set_version_flag("--version", "meshpress " MESHPRESS_VERSION);
  app.require_subcommand(1);
  int exit_code = cli::kExitOk;
  cli::AddConvertCommand(app, exit_code);
  cli::AddInfoCommand(app, exit_code);
  cli::AddDiffCommand(app, exit_code);
  cli::AddRecordsCommand(app, exit_code);
  cli::AddOptimizeCommand(app, exit_code);
  cli::AddPublishCommand(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return cli::kExitUsage;
  }
  return exit_code;
}
