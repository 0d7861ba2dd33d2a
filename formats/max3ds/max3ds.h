// SPDX-License-Identifier: GPL-3.0-or-later
// The Autodesk 3D Studio .3ds plug-in: a chunk reader that survives damaged files and a writer
// that 3ds Max, assimp and lib3ds read (../shared/docs/3ds-format.md).
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "src/base/diagnostics.h"
#include "src/base/status.h"
#include "src/model/asset.h"

namespace meshpress::formats::max3ds {

// Material name given to faces that no MSH_MAT_GROUP names (assimp says "%%%DEFAULT", lib3ds
// leaves the name empty). The writer defines it like any other material when it is used.
inline constexpr const char* kDefaultMaterial = "3ds_default";

// One triangle mesh (N_TRI_OBJECT) as stored in the file, for tests and `info`.
struct ObjectInfo {
  std::string name;
  std::uint32_t points = 0;        // POINT_ARRAY count
  std::uint32_t tex_verts = 0;     // TEX_VERTS count
  std::uint32_t faces = 0;         // FACE_ARRAY count
  std::uint32_t faces_kept = 0;    // faces in the Asset (faces with bad indices are dropped)
  bool has_matrix = false;         // MESH_MATRIX present
  std::array<float, 12> matrix{};  // local X, Y, Z axes and origin, in world coordinates
};

struct ReadOptions {
  // 3DS is Z-up, the Asset (like Ogre) Y-up: positions and normals are rotated by
  // (x, y, z) -> (x, z, -y) and texture v becomes 1 - v. false keeps the file's values.
  bool axis_conversion = true;
  // Structural damage (a chunk shorter than its header, a chunk or array running past its
  // parent, a name without terminator) is an error by default. Salvage mode keeps what is
  // complete instead: the overrunning chunk is cut at its parent's end, only whole elements
  // are read, the rest of a broken level is skipped, and a "damaged" warning says where.
  bool salvage = false;
  // When set, receives every triangle mesh of the file, in file order.
  std::vector<ObjectInfo>* objects = nullptr;
};

// Parses a whole .3ds file into an Asset: one submesh per (object, material), with FLOAT3
// positions, FLOAT3 normals from the smoothing groups and FLOAT2 UVs (when the object has
// them) in one buffer, the smoothing masks and face flags per triangle, the object names as
// submesh names, the material definitions and bounds. Errors (kInvalidInput) carry
// "offset 0x.., MAIN/MDATA/..." locations. What the Asset cannot hold (lights, cameras, the
// keyframer, unknown chunks) is skipped with a note; dropped damaged content with a warning.
Result<model::Asset> Read(std::span<const std::uint8_t> bytes, Diagnostics& diag,
                          const ReadOptions& options = {});

struct WriteOptions {
  // The inverse of the reader's conversion: (x, y, z) -> (x, -z, y) and v -> 1 - v.
  bool axis_conversion = true;
};

// Serialises any Asset as .3ds (3ds-format.md 10.2): materials before objects, one object
// per run of submeshes with the same submesh name (or per submesh), vertices with equal
// position and UV welded, objects split at 65,535 vertices or faces, names cut to 10
// (objects) and 16 (materials) characters and kept unique, identity MESH_MATRIX, smoothing
// groups as stored or derived from the normals, and a keyframer with identity tracks.
// Every kind of loss (bone assignments, extra UV sets, names changed...) is one warning.
// Errors: kProcessing when nothing can be written (no triangles).
Result<std::vector<std::uint8_t>> Write(const model::Asset& asset, const WriteOptions& options,
                                        Diagnostics& diag);

// 100 for a MAIN chunk whose first child is a known one, 50 for a MAIN chunk header alone,
// 0 otherwise.
int Probe(std::span<const std::uint8_t> head);

}  // namespace meshpress::formats::max3ds
