// SPDX-License-Identifier: GPL-3.0-or-later
// Loading through the registry with references resolved, saving atomically under --strict's
// rule.
#include "tools/pipeline/io.h"

#include "formats/registry.h"
#include "src/base/file_io.h"
#include "tools/pipeline/resolve.h"

namespace meshpress::pipeline {

Result<model::Bundle> Load(const LoadRequest& request, Diagnostics& diag) {
  const std::string& path = request.path;
  ASSIGN_OR_RETURN(FileBytes file, FileBytes::Open(path));
  Result<model::Asset> asset = formats::ReadAsset(path, file.bytes(), diag, request.options);
  if (!asset.ok()) {
    const Status& s = asset.status();
    return s.At(path + (s.location().empty() ? "" : ", " + s.location()));
  }
  model::Bundle bundle;
  model::BundleMesh& mesh = bundle.meshes.emplace_back();
  mesh.file.path = path;
  mesh.file.format = asset->source.format;
  mesh.asset = std::move(asset).value();

  std::vector<std::filesystem::path> folders{std::filesystem::path(path).parent_path()};
  folders.insert(folders.end(), request.search_folders.begin(), request.search_folders.end());
  const Resolver resolver(std::move(folders));
  if (mesh.asset.skeleton) {
    model::Reference& r = bundle.references.emplace_back();
    r.kind = model::ReferenceKind::kSkeleton;
    r.name = *mesh.asset.skeleton;
    r.mesh = 0;
    r.part = "skeleton";
    if (std::optional<Found> found = resolver.Find(r.name)) {
      r.path = std::move(found->path);
      r.resolution = found->resolution;
    }
  }
  return bundle;
}

Status Save(const model::Asset& asset, const SaveRequest& request, Diagnostics& diag) {
  const formats::Format* format = formats::FindFormatByPath(request.path);
  if (format == nullptr || format->write == nullptr)
    return {ErrorCode::kUnsupported,
            "cannot write '" + request.path + "': unknown output extension"};
  ASSIGN_OR_RETURN(std::vector<std::uint8_t> bytes, format->write(asset, request.options, diag));
  return WriteOutput(request.path, bytes, request.strict, diag);
}

Status WriteOutput(const std::string& path, std::span<const std::uint8_t> bytes, bool strict,
                   const Diagnostics& diag) {
  if (strict && diag.HasLoss())
    return {ErrorCode::kStrict, "the output would lose what the warnings name; nothing written"};
  return WriteFileAtomic(path, bytes);
}

Status WriteText(const std::string& path, const std::string& text) {
  return WriteFileAtomic(path, std::vector<std::uint8_t>(text.begin(), text.end()));
}

}  // namespace meshpress::pipeline
