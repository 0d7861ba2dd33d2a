// SPDX-License-Identifier: GPL-3.0-or-later
// Loading through the registry with references resolved, saving atomically under --strict's
// rule.
#include "tools/pipeline/io.h"

#include <cctype>

#include "formats/ogre_material/ogre_material.h"
#include "formats/registry.h"
#include "src/base/file_io.h"
#include "tools/pipeline/materials.h"
#include "tools/pipeline/resolve.h"

namespace meshpress::pipeline {
namespace {

// "PATH, offset 0x..: ..." for an error of reading `path`.
Status InFile(const Status& s, const std::string& path) {
  return s.At(path + (s.location().empty() ? "" : ", " + s.location()));
}

// Resolves (or takes from the caller) the skeleton mesh 0 links, and reads it when asked.
Status AddSkeleton(const LoadRequest& request, const Resolver& resolver, model::Bundle& bundle,
                   Diagnostics& diag) {
  const model::Asset& mesh = bundle.meshes[0].asset;
  if (!mesh.skeleton && request.skeleton_path.empty()) return Status();
  model::Reference& r = bundle.references.emplace_back();
  r.kind = model::ReferenceKind::kSkeleton;
  r.name = mesh.skeleton.value_or("");
  r.mesh = 0;
  r.part = "skeleton";
  if (!request.skeleton_path.empty()) {
    r.path = request.skeleton_path;
    r.from_caller = true;
  } else if (std::optional<Found> found = resolver.Find(r.name)) {
    r.path = std::move(found->path);
    r.resolution = found->resolution;
  }
  if (!request.read_skeleton || !r.path) return Status();
  Diagnostics skeleton_diag;
  Result<model::BundleSkeleton> skeleton =
      LoadSkeleton(r.path->string(), request.options, skeleton_diag);
  if (!skeleton.ok()) {
    if (r.from_caller) return skeleton.status();
    r.load_error = skeleton.status().ToString();
    diag.Note("skeleton", "the linked skeleton '" + r.name + "' cannot be read: " + r.load_error);
    return Status();
  }
  for (const Warning& w : skeleton_diag.warnings())
    diag.Note(w.part, r.path->filename().string() + ": " + w.message);
  r.loaded = bundle.skeletons.size();
  bundle.skeletons.push_back(std::move(skeleton).value());
  return Status();
}

}  // namespace

Result<model::BundleSkeleton> LoadSkeleton(const std::string& path,
                                           const formats::ReadOptions& options, Diagnostics& diag) {
  ASSIGN_OR_RETURN(FileBytes file, FileBytes::Open(path));
  Result<model::Skeleton> skeleton = formats::ReadSkeleton(path, file.bytes(), diag, options);
  if (!skeleton.ok()) return InFile(skeleton.status(), path);
  model::BundleSkeleton out;
  out.file.path = path;
  out.file.format = skeleton->source.format;
  out.skeleton = std::move(skeleton).value();
  return out;
}

Result<model::BundleMaterialScript> LoadMaterialScript(
    const std::string& path, const std::vector<std::filesystem::path>& search_folders,
    Diagnostics& diag) {
  ASSIGN_OR_RETURN(FileBytes file, FileBytes::Open(path));
  std::vector<std::filesystem::path> folders{std::filesystem::path(path).parent_path()};
  folders.insert(folders.end(), search_folders.begin(), search_folders.end());
  const Resolver resolver(std::move(folders));
  formats::ogre_material::ScriptReadOptions options;
  options.open = [&](const std::string& name) -> Result<std::vector<std::uint8_t>> {
    std::optional<Found> found = resolver.Find(name);
    if (!found) return Status(ErrorCode::kIoError, "not found next to the script");
    if (!found->resolution.exact())
      diag.Note("material", "import '" + name + "' found as " + found->path.string());
    return ReadFile(found->path.string());
  };
  Result<std::vector<model::Material>> materials =
      formats::ogre_material::ReadScript(file.bytes(), path, diag, options);
  if (!materials.ok()) return materials.status();  // located "path:line:column"
  model::BundleMaterialScript out;
  out.file.path = path;
  out.file.format = "ogre-material";
  out.materials = std::move(materials).value();
  return out;
}

namespace {

bool IsMaterialScript(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".material";
}

}  // namespace

Result<model::Bundle> Load(const LoadRequest& request, Diagnostics& diag) {
  const std::string& path = request.path;
  if (IsMaterialScript(path)) {
    if (!request.accept_material_script)
      return InvalidInput("'" + path + "' is a material script; this command needs a mesh");
    ASSIGN_OR_RETURN(model::BundleMaterialScript script,
                     LoadMaterialScript(path, request.search_folders, diag));
    model::Bundle bundle;
    bundle.material_scripts.push_back(std::move(script));
    return bundle;
  }
  const formats::Format* format = formats::FindFormatByPath(path);
  if (format != nullptr && format->is_skeleton()) {
    if (!request.accept_skeleton)
      return InvalidInput("'" + path + "' is a skeleton (" + std::string(format->id) +
                          "); this command needs a mesh");
    ASSIGN_OR_RETURN(model::BundleSkeleton skeleton, LoadSkeleton(path, request.options, diag));
    model::Bundle bundle;
    bundle.skeletons.push_back(std::move(skeleton));
    return bundle;
  }
  ASSIGN_OR_RETURN(FileBytes file, FileBytes::Open(path));
  Result<model::Asset> asset = formats::ReadAsset(path, file.bytes(), diag, request.options);
  if (!asset.ok()) return InFile(asset.status(), path);
  model::Bundle bundle;
  model::BundleMesh& mesh = bundle.meshes.emplace_back();
  mesh.file.path = path;
  mesh.file.format = asset->source.format;
  mesh.asset = std::move(asset).value();

  std::vector<std::filesystem::path> folders{std::filesystem::path(path).parent_path()};
  folders.insert(folders.end(), request.search_folders.begin(), request.search_folders.end());
  const Resolver resolver(std::move(folders));
  RETURN_IF_ERROR(AddSkeleton(request, resolver, bundle, diag));
  if (request.read_materials) RETURN_IF_ERROR(AddMaterials(request, bundle, diag));
  return bundle;
}

namespace {

// The strict rule: kStrict when the job's diagnostics hold a loss.
Status CheckStrict(bool strict, const Diagnostics& diag) {
  if (strict && diag.HasLoss())
    return {ErrorCode::kStrict, "the output would lose what the warnings name; nothing written"};
  return Status::Ok();
}

// `write(out)` makes the file straight into the temporary file of `path`, which becomes
// `path` only when it is complete and the strict rule allows it.
template <typename WriteFn>
Status WriteStreamed(const std::string& path, bool strict, const Diagnostics& diag, WriteFn write) {
  ASSIGN_OR_RETURN(AtomicFile file, AtomicFile::Create(path));
  RETURN_IF_ERROR(write(file));
  RETURN_IF_ERROR(CheckStrict(strict, diag));
  return file.Commit();
}

}  // namespace

Status Save(const model::Asset& asset, const SaveRequest& request, Diagnostics& diag) {
  const formats::Format* format = formats::FindFormatByPath(request.path);
  if (format != nullptr && format->is_skeleton())
    return {ErrorCode::kUnsupported,
            "cannot write a mesh as '" + request.path + "': that is a skeleton format"};
  if (format == nullptr || format->write == nullptr)
    return {ErrorCode::kUnsupported,
            "cannot write '" + request.path + "': unknown output extension"};
  if (format->check_write != nullptr) RETURN_IF_ERROR(format->check_write(request.options));
  return WriteStreamed(request.path, request.strict, diag, [&](ByteOutput& out) {
    return format->write(asset, request.options, diag, out);
  });
}

Status Save(const model::Skeleton& skeleton, const SaveRequest& request, Diagnostics& diag) {
  const formats::Format* format = formats::FindFormatByPath(request.path);
  if (format == nullptr || !format->is_skeleton() || format->write_skeleton == nullptr)
    return {ErrorCode::kUnsupported,
            "cannot write a skeleton as '" + request.path + "': use .skeleton or .skeleton.xml"};
  if (format->check_write != nullptr) RETURN_IF_ERROR(format->check_write(request.options));
  return WriteStreamed(request.path, request.strict, diag, [&](ByteOutput& out) {
    return format->write_skeleton(skeleton, request.options, diag, out);
  });
}

Status WriteOutput(const std::string& path, std::span<const std::uint8_t> bytes, bool strict,
                   const Diagnostics& diag) {
  RETURN_IF_ERROR(CheckStrict(strict, diag));
  return WriteFileAtomic(path, bytes);
}

Status WriteText(const std::string& path, const std::string& text) {
  return WriteFileAtomic(path, std::vector<std::uint8_t>(text.begin(), text.end()));
}

}  // namespace meshpress::pipeline
