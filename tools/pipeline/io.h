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
  // A skeleton file (.skeleton, .skeleton.xml) is a valid input of the job (info, convert,
  // diff); otherwise it is refused (kInvalidInput) as "not a mesh".
  bool accept_skeleton = false;
  // A material script (.material) is a valid input of the job (info); otherwise refused.
  bool accept_material_script = false;
  // Read the skeleton the mesh links (when it resolves) into the bundle. A skeleton that
  // cannot be read is then a note and a Reference::load_error, not a failure of the job.
  bool read_skeleton = false;
  // The mesh's skeleton is this file instead of the one its link names (--skeleton); read
  // when read_skeleton, and then a failure to read it is the job's error.
  std::string skeleton_path;
  // Resolve the mesh's materials (materials.h): every script in the mesh's folder and in
  // material_folders, then each texture in the defining script's folder, the mesh's and
  // texture_folders (--materials, --textures).
  bool read_materials = false;
  std::vector<std::filesystem::path> material_folders;
  std::vector<std::filesystem::path> texture_folders;
};

// Reads the file of `request.path`: a mesh into a one-mesh bundle, or (accept_skeleton) a
// skeleton into a one-skeleton bundle. For a mesh it resolves the files its parts name: today
// the skeleton link (Asset::skeleton), looked for in the mesh's folder first
// (pipeline::Resolver), and reads it when asked. A name that resolves to no file is a
// reference without a path, not an error. Errors name the file: "PATH, offset 0x..: ...".
Result<model::Bundle> Load(const LoadRequest& request, Diagnostics& diag);

// Reads one material script; its imports are looked for in its own folder, then in
// `search_folders` (as Ogre opens them through its resource group).
Result<model::BundleMaterialScript> LoadMaterialScript(
    const std::string& path, const std::vector<std::filesystem::path>& search_folders,
    Diagnostics& diag);

// Reads one skeleton file (the format from its extension, confirmed by its content).
Result<model::BundleSkeleton> LoadSkeleton(const std::string& path,
                                           const formats::ReadOptions& options, Diagnostics& diag);

struct SaveRequest {
  std::string path;  // the format from its extension
  formats::WriteOptions options;
  // Refuse (kStrict, nothing written) when reading or writing lost anything (a warning that
  // is a loss in the job's diagnostics).
  bool strict = false;
};

// Serialises `asset` in the format of `request.path` straight into a temporary file beside
// it, which replaces `request.path` only when complete and allowed by the strict rule (see
// WriteOutput): a failure leaves no file. An unknown extension, or one of a skeleton format,
// is kUnsupported, and so are options the format refuses (before anything is created).
Status Save(const model::Asset& asset, const SaveRequest& request, Diagnostics& diag);
// The same for a skeleton (.skeleton, .skeleton.xml).
Status Save(const model::Skeleton& skeleton, const SaveRequest& request, Diagnostics& diag);

// The one place of the strict rule: writes `bytes` to `path` atomically (WriteFileAtomic),
// unless `strict` and `diag` holds a loss (kStrict, nothing written).
Status WriteOutput(const std::string& path, std::span<const std::uint8_t> bytes, bool strict,
                   const Diagnostics& diag);

// Writes a report (JSON text) atomically.
Status WriteText(const std::string& path, const std::string& text);

}  // namespace meshpress::pipeline
