// SPDX-License-Identifier: GPL-3.0-or-later
// Shared pieces of the meshpress command line: exit codes, reading inputs, writing outputs.
#pragma once

#include <string>

#include "formats/format.h"
#include "src/base/diagnostics.h"
#include "src/base/status.h"
#include "src/model/asset.h"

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

// Prints "meshpress: error: <status>" and returns the exit code for it; `reading` tells
// whether the failure concerns an input (2) or an output (4) when the code is kIoError.
int Fail(const Status& status, bool reading);
// Prints every warning as "meshpress: warning: ..." (notes as "note").
void PrintWarnings(const Diagnostics& diag);

// Reads and parses `path`, choosing the format by extension confirmed by content.
Result<model::Asset> LoadAsset(const std::string& path, Diagnostics& diag,
                               const InputOptions& options);

// Serialises `asset` in the format of `path`'s extension and writes it atomically. Under
// `strict`, refuses (kStrict, nothing written) when reading or writing lost anything.
Status SaveAsset(const model::Asset& asset, const std::string& path,
                 const formats::WriteOptions& options, bool strict, Diagnostics& diag);

void AddConvertCommand(CLI::App& app, int& exit_code);
void AddInfoCommand(CLI::App& app, int& exit_code);
void AddDiffCommand(CLI::App& app, int& exit_code);
void AddRecordsCommand(CLI::App& app, int& exit_code);
void AddOptimizeCommand(CLI::App& app, int& exit_code);
void AddPublishCommand(CLI::App& app, int& exit_code);

}  // namespace meshpress::cli
