// SPDX-License-Identifier: GPL-3.0-or-later
// One structural difference between two files, shared by the mesh and the skeleton diffs.
#pragma once

#include <string>

namespace meshpress::diff {

struct StructuralChange {
  std::string what;  // "material of submesh 2: 'A' vs 'B'"
  bool significant;  // changes what the mesh is (counts and versions are not)
};

}  // namespace meshpress::diff
