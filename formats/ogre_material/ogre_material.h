// SPDX-License-Identifier: GPL-3.0-or-later
// Ogre .material scripts (ogre-material-script.md): read as Ogre 1.12's script compiler reads
// them, and written back.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "src/base/diagnostics.h"
#include "src/base/status.h"
#include "src/model/material.h"

namespace meshpress::formats::ogre_material {

struct ScriptReadOptions {
  // The bytes of the script an `import` names (its file name as written), or an error:
  // Ogre opens it through its resource group. Each script is opened once per ReadScript.
  // Unset: no import can be opened (a warning each, as for a script that is not there).
  std::function<Result<std::vector<std::uint8_t>>(const std::string& name)> open;
  // Imports nested deeper than this are an error (Ogre has no limit and recurses on a cycle;
  // cycles are an error here at any depth).
  int max_import_depth = 16;
};

// One script's materials, in file order: the non-abstract `material` objects after imports
// (section 3.3), inheritance (3.1) and variables (3.2), translated as Ogre translates them
// (sections 5-8). `file` names the script in messages and in ScriptPlace.
//
// Errors (kInvalidInput, located "file:line:column"): what makes Ogre lose part of the file,
// abort or crash (an unmatched brace, an unterminated quote or block comment, the end of the
// file inside an object, a malformed `import` or `set`, an import cycle, a material without
// a name, two materials of one name in the script). Warnings: what Ogre reports and then
// reads differently from how it looks (an import whose script cannot be opened or has no such
// object; a base not found: the material is empty, as in Ogre; an undefined variable; an
// invalid value, which leaves the default; a number with trailing characters, e.g. "0,5"
// read as 0). Notes, one per kind and name with
// a count: unknown properties and objects (kept in the model's `unknown`), and objects that
// are skipped (programs, compositors, particle systems...).
Result<std::vector<model::Material>> ReadScript(std::span<const std::uint8_t> bytes,
                                                const std::string& file, Diagnostics& diag,
                                                const ScriptReadOptions& options = {});

// A script that ReadScript reads back into `materials` (every field but ScriptPlace and
// `parents`): flattened (no inheritance, no variables), one property per line, only what differs
// from Ogre's defaults but for ambient and diffuse (section 14.3). Names that cannot be written
// (empty, containing '"', ending in a backslash) are errors (kUnsupported).
Result<std::string> WriteScript(const std::vector<model::Material>& materials);

// 100 when `head` starts like a material script (after comments and blanks, a top-level
// keyword: material, abstract, import, set, vertex_program...), 0 otherwise.
int Probe(std::span<const std::uint8_t> head);

}  // namespace meshpress::formats::ogre_material
