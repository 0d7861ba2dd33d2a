// SPDX-License-Identifier: GPL-3.0-or-later
// The meshpress command line: parse arguments, run one command, map the result to an exit code.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstring>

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
  static constexpr struct {
    const char* name;
    void (*add)(CLI::App&, int&);
  } kCommands[] = {{"convert", &cli::AddConvertCommand},   {"info", &cli::AddInfoCommand},
                   {"diff", &cli::AddDiffCommand},         {"records", &cli::AddRecordsCommand},
                   {"optimize", &cli::AddOptimizeCommand}, {"publish", &cli::AddPublishCommand}};
  // A run names its command first: only that one is built (CLI11 builds every option of every
  // command it is given, a third of a small job's start-up). Anything else (--help, a
  // mistyped command) gets them all, for the full help and CLI11's own messages.
  bool one = false;
  for (const auto& c : kCommands)
    if (argc > 1 && std::strcmp(argv[1], c.name) == 0) {
      c.add(app, exit_code);
      one = true;
    }
  if (!one)
    for (const auto& c : kCommands) c.add(app, exit_code);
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
