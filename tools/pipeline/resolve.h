// SPDX-License-Identifier: GPL-3.0-or-later
// Finding the files a mesh refers to by name (its skeleton, later materials and textures) in
// an ordered list of folders, the way Ogre's resource locations find them.
#pragma once

#include <filesystem>
#include <optional>
#include <string_view>
#include <vector>

#include "src/model/bundle.h"

namespace meshpress::pipeline {

struct Found {
  std::filesystem::path path;  // the folder joined with the names as they are on disk
  model::Resolution resolution;
};

// Ogre looks a resource up by name in every location of its group: a name as written first,
// then one that differs in letter case only (its index of case-insensitive archives). Files
// exported on Windows also name folders with '\': those are read as '/', and then the last
// component alone is tried (a texture "textures\Foo.png" exported beside its mesh).
class Resolver {
 public:
  // `folders` in order of precedence; an empty folder is the current one.
  explicit Resolver(std::vector<std::filesystem::path> folders) : folders_(std::move(folders)) {}

  // The file `name` refers to, or none. Every rule is tried in every folder before the next,
  // more lenient rule: exact, letter case, backslashes as separators (exact, then letter
  // case), the base name (exact, then letter case). A name that is absolute or climbs out
  // with ".." is only looked for by its base name: a reference never leaves the folders.
  std::optional<Found> Find(std::string_view name) const;

 private:
  std::vector<std::filesystem::path> folders_;
};

}  // namespace meshpress::pipeline
