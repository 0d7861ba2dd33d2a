// SPDX-License-Identifier: GPL-3.0-or-later
// Shared pieces of the meshpress command line: exit codes, input options, how a command ends.
#pragma once

#include <string>

#include "src/base/status.h"
#include "tools/pipeline/pipeline.h"

namespace CLI {
class App;
}

namespace meshpress::cli {

// Documented exit codes (README.md, "Exit codes").
enum ExitCode : int {
  kExitOk = 0,
  kExitUsage = 1,
  kExitInput = 2,       // input unreadable or invalid
  kExitProcessing = 3,  // processing failed
  kExitOutput = 4,      // output not written
  kExitStrict = 5,      // refused under --strict
};

// Options every command that reads a file understands.
struct InputOptions {
  bool ignore_lengths = false;
  bool no_axis_conversion = false;  // .3ds: keep Z-up (also for the output of convert)
  bool salvage = false;             // .3ds: read the complete part of a damaged file
};

// Adds the options every reading command has (--ignore-lengths, --no-axis-conversion,
// --salvage) to `cmd`.
void AddInputOptions(CLI::App* cmd, InputOptions& input);
// The load step of `path` with these options.
pipeline::LoadRequest Input(const std::string& path, const InputOptions& input);

// How a command's errors become exit codes: by the error's kind and the step that failed
// (README.md, "Exit codes"), or, for `diff`, whose 0 and 1 are its answers, 2 for every one.
enum class ErrorExits { kByKind, kAllInput };

// The exit code of a failure `status` in `step` (kByKind).
int ExitCodeOf(const Status& status, pipeline::Step step);

// Ends a command: prints every warning of the job once ("meshpress: warning: [part] ...",
// notes as "note"), then its error if it failed ("meshpress: error: ...", with the flag that
// the library's setting is about), and returns the exit code; kExitOk when it succeeded.
int Finish(const pipeline::Outcome& outcome, ErrorExits rule = ErrorExits::kByKind);

void AddConvertCommand(CLI::App& app, int& exit_code);
void AddInfoCommand(CLI::App& app, int& exit_code);
void AddDiffCommand(CLI::App& app, int& exit_code);
void AddRecordsCommand(CLI::App& app, int& exit_code);
void AddOptimizeCommand(CLI::App& app, int& exit_code);
void AddPublishCommand(CLI::App& app, int& exit_code);

}  // namespace meshpress::cli
