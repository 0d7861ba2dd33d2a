// SPDX-License-Identifier: GPL-3.0-or-later
// The multi-file asset of a job: its meshes, each with the file it came from, and every
// reference a part makes to another file, with what it resolved to.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "src/model/asset.h"
#include "src/model/material.h"
#include "src/model/skeleton.h"

namespace meshpress::model {

// The file a mesh was read from.
struct SourceFile {
  std::filesystem::path path;  // as the caller named it
  std::string format;          // plug-in id: "ogre-mesh", "3ds", ...
};

struct BundleMesh {
  SourceFile file;
  Asset asset;
};

struct BundleSkeleton {
  SourceFile file;
  Skeleton skeleton;
};

// A material script (.material) and the materials it defines, in file order.
struct BundleMaterialScript {
  SourceFile file;
  std::vector<Material> materials;
};

enum class ReferenceKind : std::uint8_t {
  kSkeleton,        // an Ogre .skeleton (M_MESH_SKELETON_LINK)
  kMaterialScript,  // an Ogre .material script
  kTexture,         // an image a material names
  kMesh,            // a mesh a scene names
};

// How a referenced name was matched to a file: the leniencies Ogre's resource locations (and
// the file systems of old exporters) allow, so that a caller can say which one was needed.
// All false with a path: found under exactly its name.
struct Resolution {
  bool letter_case = false;  // a file whose name differs in letter case only
  bool backslashes = false;  // the name's '\' read as '/' (old Windows exports)
  bool base_name = false;    // the name's folders dropped: its last component alone
  bool exact() const { return !letter_case && !backslashes && !base_name; }
  bool operator==(const Resolution&) const = default;
};

// A name one part of a mesh gives to another file.
struct Reference {
  ReferenceKind kind = ReferenceKind::kSkeleton;
  std::string name;      // as written in the file
  std::size_t mesh = 0;  // index in Bundle::meshes of the mesh whose part made it
  std::string part;      // that part, in Warning::part's words: "skeleton", "materials"...
  std::optional<std::filesystem::path> path;  // the file it resolved to; none: not found
  Resolution resolution;                      // how `path` was found
  bool from_caller = false;  // `path` was given by the caller (--skeleton), not resolved
  // When the file was read: its index in the Bundle's list of its kind (skeletons...).
  std::optional<std::size_t> loaded;
  std::string load_error;  // why a found file could not be read; empty when read or not tried
  // kMaterialScript: `name` is the material, `path` the script defining it (at `line`), and
  // `loaded` indexes material_scripts; none of them for Ogre's built-in materials.
  bool built_in = false;
  int line = 0;
  // kTexture: the material whose chosen pass uses it and what for (TextureRoleName).
  std::string material;
  std::string role;
};

// A job's files: a mesh with what it links, or a skeleton file of its own.
struct Bundle {
  std::vector<BundleMesh> meshes;         // one per mesh file of the job (one today)
  std::vector<BundleSkeleton> skeletons;  // linked by a mesh, or the job's own file
  // The job's own script (info X.material), or every script read to resolve a mesh's
  // materials.
  std::vector<BundleMaterialScript> material_scripts;
  std::vector<Reference> references;

  // The reference of `kind` made by mesh `mesh`, or nullptr.
  const Reference* Find(ReferenceKind kind, std::size_t mesh = 0) const {
    for (const Reference& r : references)
      if (r.kind == kind && r.mesh == mesh) return &r;
    return nullptr;
  }
};

}  // namespace meshpress::model
