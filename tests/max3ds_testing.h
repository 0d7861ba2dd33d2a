// SPDX-License-Identifier: GPL-3.0-or-later
// Helpers of the .3ds tests: a chunk builder for hand-made files, what the real clients
// (assimp, lib3ds) read, the triangles of an Asset, and a validity check of read Assets.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "src/model/asset.h"

namespace meshpress::testing {

// Builds .3ds bytes: Begin/End nest chunks and back-patch their lengths.
class ChunkBuilder {
 public:
  ChunkBuilder& Begin(std::uint16_t id);
  ChunkBuilder& End();
  ChunkBuilder& U16(std::uint16_t v);
  ChunkBuilder& U32(std::uint32_t v);
  ChunkBuilder& F32(float v);
  ChunkBuilder& Str(const std::string& s);  // with its terminating zero
  std::vector<std::uint8_t> Take() { return std::move(bytes_); }

 private:
  std::vector<std::uint8_t> bytes_;
  std::vector<std::size_t> open_;
};

// A triangle mesh for ChunkBuilder files.
struct TestMesh {
  std::string name = "obj";
  std::vector<std::array<float, 3>> points;
  std::vector<std::array<float, 2>> uvs;
  std::vector<std::array<std::uint16_t, 3>> faces;
  std::vector<std::uint32_t> masks;  // empty: no SMOOTH_GROUP chunk
  std::vector<std::pair<std::string, std::vector<std::uint16_t>>> groups;
};
// MAIN { MDATA { NAMED_OBJECT { N_TRI_OBJECT {...} }... } } with face flags 7.
std::vector<std::uint8_t> Build3ds(const std::vector<TestMesh>& meshes);

// One corner of a triangle as an Asset holds it (decoded floats).
struct Corner {
  std::array<float, 3> position{};
  std::array<float, 3> normal{};
  std::array<float, 2> uv{};
  bool has_normal = false, has_uv = false;
};
// The corners of submesh `s` (three per triangle, triangle lists only).
std::vector<Corner> Corners(const model::Asset& a, std::size_t s);

// "" when every submesh of `a` is a triangle list whose indices address its own geometry,
// buffers have the declared size, and the per-triangle lists match the triangle count.
std::string Invalidity(const model::Asset& a);

// What `assimp info FILE -r` prints (raw import, no post-processing).
struct AssimpInfo {
  bool ok = false;
  std::string error;
  std::uint64_t meshes = 0, materials = 0, vertices = 0, faces = 0;
  std::vector<std::string> material_names;
};
AssimpInfo RunAssimpInfo(const std::filesystem::path& file);

// What lib3ds 1.3 reads (tests/lib3ds_oracle.c), run in a subprocess with a timeout.
struct Lib3dsMesh {
  std::string name;
  std::uint64_t points = 0, texels = 0, faces = 0;
  std::vector<std::pair<std::string, std::uint64_t>> groups;  // material -> faces
};
struct Lib3dsInfo {
  bool ok = false;
  std::string error;
  std::vector<std::pair<std::string, std::string>> materials;  // name, texture
  std::vector<Lib3dsMesh> meshes;
};
// Empty path when the oracle was not built (lib3ds-dev missing).
std::string Lib3dsOracle();
Lib3dsInfo RunLib3ds(const std::filesystem::path& file);

}  // namespace meshpress::testing
