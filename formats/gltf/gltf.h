// SPDX-License-Identifier: GPL-3.0-or-later
// glTF 2.0 binary (.glb) through Draco's glTF encoder and decoder (Debian's libdraco).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "formats/draco/draco_mesh.h"
#include "src/base/diagnostics.h"
#include "src/base/status.h"
#include "src/model/asset.h"

namespace meshpress::formats::gltf {

int Probe(std::span<const std::uint8_t> head);

// One scene node per triangle submesh, named after the submesh, holding a glTF mesh of the
// same name with one primitive; materials by name (metallic 0, roughness 1; the base colour
// is the diffuse colour when the Asset defines the material). Positions, normals,
// TEXCOORD_n, COLOR_0, TANGENT. With options.compress the primitives are Draco-compressed
// (KHR_draco_mesh_compression) on one position grid for the whole scene.
Result<std::vector<std::uint8_t>> Write(const model::Asset& asset,
                                        const draco_io::WebWriteOptions& options,
                                        Diagnostics& diag);

// Reads a .glb (plain or KHR_draco_mesh_compression) into an Asset: one submesh with its own
// float geometry per primitive instance, node transforms applied, submesh names from the
// glTF mesh (or node) names, material names and base colours.
Result<model::Asset> Read(std::span<const std::uint8_t> bytes, Diagnostics& diag);

}  // namespace meshpress::formats::gltf
