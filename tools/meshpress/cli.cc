// SPDX-License-Identifier: GPL-3.0-or-later
// The input options, and how every command ends: warnings, the error with its flag, the exit
// code.
#include "tools/meshpress/cli.h"

#include <CLI/CLI.hpp>
#include <cstdio>

namespace meshpress::cli {
namespace {

// The flag a library setting is, as the end of an error message.
const char* FlagOf(Setting setting) {
  switch (setting) {
    case Setting::kNone:
      return "";
    case Setting::kIgnoreLengths:
      return "; try --ignore-lengths";
    case Setting::kVersionOrByteOrder:
      return " (--format-version, --endian)";
    case Setting::kDraco:
      return " (--no-draco)";
    case Setting::kMaxError:
      return " (--max-error)";
  }
  return "";
}

}  // namespace

void AddInputOptions(CLI::App* cmd, InputOptions& input) {
  cmd->add_flag("--ignore-lengths", input.ignore_lengths,
                "Accept v1.100 files whose stored chunk lengths are wrong (parse by content)");
  cmd->add_flag("--no-axis-conversion", input.no_axis_conversion,
                ".3ds: keep 3DS's Z-up coordinates and texture origin instead of converting "
                "to and from Ogre's Y-up");
  cmd->add_flag("--salvage", input.salvage,
                ".3ds: read what is complete in a damaged file (warnings say what was skipped)");
}

pipeline::LoadRequest Input(const std::string& path, const InputOptions& input) {
  pipeline::LoadRequest r;
  r.path = path;
  r.options.ignore_lengths = input.ignore_lengths;
  r.options.axis_conversion = !input.no_axis_conversion;
  r.options.salvage = input.salvage;
  return r;
}

int ExitCodeOf(const Status& status, pipeline::Step step) {
  switch (status.code()) {
    case ErrorCode::kOk:
      return kExitOk;
    case ErrorCode::kInvalidInput:
      return kExitInput;
    case ErrorCode::kIoError:
      return step == pipeline::Step::kSave ? kExitOutput : kExitInput;
    case ErrorCode::kStrict:
      return kExitStrict;
    case ErrorCode::kUnsupported:
    case ErrorCode::kProcessing:
      return kExitProcessing;
  }
  return kExitProcessing;
}

int Finish(const pipeline::Outcome& outcome, ErrorExits rule) {
  for (const Warning& w : outcome.diagnostics.warnings())
    std::fprintf(stderr, "meshpress: %s: [%s] %s\n", w.loss ? "warning" : "note", w.part.c_str(),
                 w.message.c_str());
  const Status& s = outcome.status;
  if (s.ok()) return kExitOk;
  // The libraries name no flag: a strict refusal gets --strict's name, a failure about one of
  // their settings the flag that sets it.
  std::fprintf(stderr, "meshpress: error: %s%s%s\n",
               s.code() == ErrorCode::kStrict ? "refused under --strict: " : "",
               s.ToString().c_str(), FlagOf(s.setting()));
  return rule == ErrorExits::kAllInput ? kExitInput : ExitCodeOf(s, outcome.step);
}

}  // namespace meshpress::cli
