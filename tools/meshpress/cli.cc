// SPDX-License-Identifier: GPL-3.0-or-later
// Reading, writing and reporting shared by the meshpress commands.
#include "tools/meshpress/cli.h"

#include <CLI/CLI.hpp>
#include <cstdio>

#include "formats/registry.h"
#include "src/base/file_io.h"

namespace meshpress::cli {

void AddInputOptions(CLI::App* cmd, InputOptions& input) {
  cmd->add_flag("--ignore-lengths", input.ignore_lengths,
                "Accept v1.100 files whose stored chunk lengths are wrong (parse by content)");
  cmd->add_flag("--no-axis-conversion", input.no_axis_conversion,
                ".3ds: keep 3DS's Z-up coordinates and texture origin instead of converting "
                "to and from Ogre's Y-up");
  cmd->add_flag("--salvage", input.salvage,
                ".3ds: read what is complete in a damaged file (warnings say what was skipped)");
}

int Fail(const Status& status, bool reading) {
  std::fprintf(stderr, "meshpress: error: %s\n", status.ToString().c_str());
  switch (status.code()) {
    case ErrorCode::kOk:
      return kExitOk;
    case ErrorCode::kInvalidInput:
      return kExitInput;
    case ErrorCode::kIoError:
      return reading ? kExitInput : kExitOutput;
    case ErrorCode::kStrict:
      return kExitStrict;
    case ErrorCode::kUnsupported:
    case ErrorCode::kProcessing:
      return kExitProcessing;
  }
  return kExitProcessing;
}

void PrintWarnings(const Diagnostics& diag) {
  for (const Warning& w : diag.warnings())
    std::fprintf(stderr, "meshpress: %s: [%s] %s\n", w.loss ? "warning" : "note", w.part.c_str(),
                 w.message.c_str());
}

Result<model::Asset> LoadAsset(const std::string& path, Diagnostics& diag,
                               const InputOptions& options) {
  ASSIGN_OR_RETURN(FileBytes file, FileBytes::Open(path));
  formats::ReadOptions ro;
  ro.ignore_lengths = options.ignore_lengths;
  ro.axis_conversion = !options.no_axis_conversion;
  ro.salvage = options.salvage;
  Result<model::Asset> asset = formats::ReadAsset(path, file.bytes(), diag, ro);
  if (!asset.ok()) {
    const Status& s = asset.status();
    return Status(s.code(), s.message(), path + (s.location().empty() ? "" : ", " + s.location()));
  }
  return asset;
}

Status SaveAsset(const model::Asset& asset, const std::string& path,
                 const formats::WriteOptions& options, bool strict, Diagnostics& diag) {
  const formats::Format* format = formats::FindFormatByPath(path);
  if (format == nullptr || format->write == nullptr)
    return {ErrorCode::kUnsupported, "cannot write '" + path + "': unknown output extension"};
  ASSIGN_OR_RETURN(std::vector<std::uint8_t> bytes, format->write(asset, options, diag));
  if (strict && diag.HasLoss())
    return {ErrorCode::kStrict,
            "refused under --strict: the output would lose what the "
            "warnings name; nothing written"};
  return WriteFileAtomic(path, bytes);
}

}  // namespace meshpress::cli
