// SPDX-License-Identifier: GPL-3.0-or-later
// A mesh's materials found as Ogre's resource locations find them (ogre-material-script.md
// sections 3.4 and 10.4): the scripts that define them and the texture files they use.
#pragma once

#include "src/base/diagnostics.h"
#include "src/base/status.h"
#include "src/model/bundle.h"
#include "tools/pipeline/io.h"

namespace meshpress::pipeline {

// Reads every .material script in the folder of mesh 0 (its own stem first, then by name)
// and in request.material_folders (by name), and adds to `bundle`:
// - the scripts (material_scripts); one that does not read is a warning, its materials
//   missing;
// - per material the mesh names, in submesh order, a kMaterialScript reference: the first
//   definition by exact name, else one differing in letter case only (a note), else Ogre's
//   built-in BaseWhite/BaseWhiteNoLighting; a name defined nowhere is a loss warning (Ogre
//   renders it white, and so will the output), and a second definition a warning naming both;
// - per texture of its chosen pass (model::TextureUses), a kTexture reference looked for in
//   the defining script's folder, the mesh's, then request.texture_folders (Resolver's
//   rules, then the same stem with another image extension, noted); not found is a loss
//   warning. The warnings of the scripts that define the mesh's materials are passed on.
Status AddMaterials(const LoadRequest& request, model::Bundle& bundle, Diagnostics& diag);

// The glTF materials and images of a bundle read with AddMaterials: each material mesh 0
// names, mapped by model::ToWebMaterial (the default material where none is defined), its
// texture slots pointing at images read from the files they resolved to and made web
// images (formats::image::ToWebImage: PNG and JPEG as they are, the others as PNG), each
// file once. A slot whose file is missing or does not decode is left empty, with a warning.
model::WebMaterials WebMaterialsOf(const model::Bundle& bundle, Diagnostics& diag);

}  // namespace meshpress::pipeline
