// SPDX-License-Identifier: GPL-3.0-or-later
// Draco's own bitstream (.drc) on Debian's Draco library: one Draco mesh per file.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "formats/draco/draco_mesh.h"
#include "src/base/diagnostics.h"
#include "src/base/status.h"
#include "src/model/asset.h"

namespace meshpress::formats::drc {

int Probe(std::span<const std::uint8_t> head);

// Every triangle submesh goes into the one mesh of the file: their vertices side by side, a
// GENERIC attribute named "meshpress:submesh" in its metadata (the submesh number of each
// point; Draco's bitstream has no material type) and metadata entries
// "meshpress:submesh:<k>:name" / "...:material". Positions are quantized on one grid of
// GridSpacing(max_error); normals with 8 bits, texture coordinates 12, tangents 8. Attributes
// that only some submeshes have are filled with zeros for the others (with a warning).
// Texture coordinates are stored as the Asset has them (Ogre's = glTF's origin).
Result<std::vector<std::uint8_t>> Write(const model::Asset& asset,
                                        const draco_io::WebWriteOptions& options,
                                        Diagnostics& diag);

// Decodes a .drc mesh (or point cloud: an error) into an Asset: shared float geometry, one
// submesh per value of that attribute (or of a MATERIAL one), in value order, names and
// materials from our metadata when present.
Result<model::Asset> Read(std::span<const std::uint8_t> bytes, Diagnostics& diag);

}  // namespace meshpress::formats::drc
