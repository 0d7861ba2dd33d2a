// SPDX-License-Identifier: GPL-3.0-or-later
// The Asset <-> draco::Mesh conversions shared by the .drc and .glb plug-ins. Draco headers
// stay in the .cc files: this header only forward-declares draco::Mesh.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "formats/draco/error_bound.h"
#include "src/base/diagnostics.h"
#include "src/base/status.h"
#include "src/model/asset.h"
#include "src/model/web_material.h"

namespace draco {
class Mesh;
class ExpertEncoder;
}  // namespace draco

namespace meshpress::formats::draco_io {

// Options of the Draco-based writers (.drc, .glb).
struct WebWriteOptions {
  bool compress = true;  // Draco-compress (a .glb without it is plain glTF)
  // Largest position error in model units that quantization may introduce; <= 0 chooses
  // 1e-4 of the bounding-box diagonal. All submeshes share one grid (crack-free).
  double max_error = 0;
  // Draco compression level 0..10 (10: smallest files, slowest encoder).
  int compression_level = 10;
  // .glb: formats::WriteOptions::materials.
  const model::WebMaterials* materials = nullptr;
};

// One triangle submesh as a Draco mesh.
struct SubmeshMesh {
  std::unique_ptr<draco::Mesh> mesh;
  std::size_t submesh = 0;  // index in Asset::submeshes
  std::string name;         // submesh name, or "submesh<i>"
  std::string material;
  // With VOrigin::kFlipped: the unflipped v of each texture coordinate set, per point.
  std::vector<std::vector<float>> exact_v;
};

// Whether V is flipped between our (Ogre's = glTF's) texture origin and the mesh: Draco's
// glTF encoder writes 1 - v of the mesh's texture coordinates, so meshes for it are flipped.
enum class VOrigin { kAsIs, kFlipped };

// Every triangle list/strip/fan submesh as a Draco mesh of the vertices it uses: positions,
// normals (unit length), texture coordinate sets of two components, diffuse colour (RGBA
// bytes), tangents (4 components). One warning each for what a Draco mesh cannot carry
// (point/line submeshes, skinning, poses, morph/pose animation, LOD, edge lists, other
// vertex elements...), naming `format`.
Result<std::vector<SubmeshMesh>> ToDracoMeshes(const model::Asset& asset, VOrigin v,
                                               std::string_view format, Diagnostics& diag);

// A Draco mesh (positions, normals, texture coordinates, colours, tangents) as a submesh
// with its own float geometry; `transform` is a column-major 4x4 applied to positions
// (normals and tangents by its inverse transpose), nullptr for none.
Result<model::SubMesh> FromDracoMesh(const draco::Mesh& mesh, VOrigin v, const double* transform,
                                     std::string material);

// How the attributes of an encoded mesh are quantized: positions on an explicit grid (one
// for the whole scene), normals octahedral, other float attributes (texture coordinates,
// float colours, tangents) on a box computed once from their own values and then given to
// the encoder explicitly, so that PrepareForEncoding and the encoder agree to the bit.
struct Quantization {
  int position_bits = 11;
  float position_origin[3] = {0, 0, 0};
  float position_range = 1;
  int normal_bits = 8;
  int texcoord_bits = 12;
  int other_bits = 8;  // float colours, tangents, other float generics
  // By attribute id: the box (minimum per component, range) of each float attribute other
  // than position and normal, filled by PrepareForEncoding from the values before merging.
  std::map<int, std::pair<std::vector<float>, float>> boxes;
};

// Gives `encoder` (built on `mesh`) the quantization of every float attribute of `mesh`
// (after PrepareForEncoding with the same `q`).
void SetQuantization(draco::ExpertEncoder& encoder, const draco::Mesh& mesh, const Quantization& q);

// Encodes `mesh` (after PrepareForEncoding with `q`) at `level` 0..10 (Draco's speed is 10 -
// level). At level 10 the smallest of a search is kept: Draco picks each attribute's
// prediction from the speed alone, and its choice at speed 0 is often not its smallest
// (publish on the corpus: models_knot.mesh 24% smaller after gzip, models_ShaderSystem.mesh
// 23%, all 50 meshes 3.8%). The search starts from Draco's speed 0 and tries, one attribute
// at a time, the other predictions (difference, parallelogram, constrained multi-
// parallelogram), keeping each that is smaller;
// Draco's speed 3 is a candidate too. Only bitstreams with all the mesh's points and faces
// are kept; every candidate decodes to the same quantized mesh.
struct Encoded {
  std::vector<std::uint8_t> bytes;
  std::uint32_t points = 0, faces = 0;  // as encoded
};
Result<Encoded> Encode(const draco::Mesh& mesh, const Quantization& q, int level);

// Merges equal attribute values and equal points (lossless): Draco builds connectivity on
// position values, so seams with distinct UVs or normals would otherwise cut the mesh apart.
// Then, per float attribute, merges the values that quantize to the same integers under `q`
// into one, moved to its cell's centre (the decoded values are the same whether merged or
// not), and the points that became equal; position values are not merged where a face would
// get two corners at one position. Fills `q.boxes`. Returns the faces with two corners at one
// position (before quantization), which Draco's encoder drops.
std::uint64_t PrepareForEncoding(draco::Mesh& mesh, Quantization& q);
std::string DegenerateMessage(std::uint64_t faces);

// Appends a submesh name entry to `asset` (creating the name table).
void AddSubmeshName(model::Asset& asset, std::uint16_t index, std::string name);

}  // namespace meshpress::formats::draco_io
