// SPDX-License-Identifier: GPL-3.0-or-later
// The load and save steps every job shares: files in through the format registry (the
// plug-ins see memory, never a path), references resolved, files out atomically.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "formats/format.h"
#include "src/base/diagnostics.h"
#include "src/base/status.h"
#include "src/model/asset.h"
#include "src/model/bundle.h"

namespace meshpress::pipeline {

struct LoadRequest {
  std::string path;  // the format from its extension, confirmed by its content
  formats::ReadOptions options;
  // Where referenced files are looked for after the mesh's own folder (as Ogre finds a
  // skeleton by name among its resource locations).
  std::vector<std::filesystem::path> search_folders;
};

// Reads the mesh of `request.path` into a one-mesh bundle and resolves the files its parts
// name, without reading them: today the skeleton link (Asset::skeleton), looked for in the
// mesh's folder first (pipeline::Resolver). A name that resolves to no file is a reference
// without a path, not an error. Errors name the file: "PATH, offset 0x..: ...".
Result<model::Bundle> Load(const LoadRequest& request, Diagnostics& diag);

struct SaveRequest {
  std::string path;  // the format from its extension
  formats::WriteOptions options;
  // Refuse (kStrict, nothing written) when reading or writing lost anything (a warning that
  // is a loss in the job's diagnostics).
  bool strict = false;
};

// Serialises `asset` in the format of `request.path` and writes it (WriteOutput). An unknown
// extension is kUnsupported.
Status Save(const model::Asset& asset, const SaveRequest& request, Diagnostics& diag);

// The one place of the strict rule: writes `bytes` to `path` atomically (WriteFileAtomic),
// unless `strict` and `diag` holds a loss (kStrict, nothing written).
Status WriteOutput(const std::string& path, std::span<const std::uint8_t> bytes, bool strict,
                   const Diagnostics& diag);

// Writes a report (JSON text) atomically.
Status WriteText(const std::string& path, const std::string& text);

}  // namespace meshpress::pipeline
