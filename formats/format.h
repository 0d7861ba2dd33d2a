// SPDX-License-Identifier: GPL-3.0-or-later
// The plug-in interface every file format implements: memory in, Asset out, and back.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "src/base/byte_io.h"
#include "src/base/diagnostics.h"
#include "src/base/output.h"
#include "src/base/status.h"
#include "src/model/asset.h"
#include "src/model/skeleton.h"
#include "src/model/web_material.h"

namespace meshpress::formats {

struct ReadOptions {
  bool ignore_lengths = false;  // Ogre binary: accept v1.100 files with wrong chunk lengths
  // Formats whose up axis is not Ogre's (.3ds is Z-up): rotate into Y-up on read and back on
  // write. false keeps the file's coordinates (--no-axis-conversion).
  bool axis_conversion = true;
  bool salvage = false;  // .3ds: keep the complete part of a damaged file, with warnings
};

struct WriteOptions {
  // Format version as the user names it ("1.8" for Ogre binary); empty = keep or latest.
  std::string version;
  std::optional<ByteOrder> byte_order;
  bool axis_conversion = true;  // see ReadOptions::axis_conversion
  // .drc/.glb: Draco compression (a .glb without it is plain glTF) and the largest position
  // error quantization may introduce, in model units (<= 0: 1e-4 of the box diagonal).
  bool draco = true;
  double max_error = 0;
  // .glb: the materials and images to embed (publish resolves them); nullptr: materials by
  // name, with the colours the Asset's own EmbeddedMaterial list carries.
  const model::WebMaterials* materials = nullptr;
};

// A plug-in reads and writes meshes (model::Asset) or skeletons (model::Skeleton): the
// pointers of the other kind are nullptr.
struct Format {
  std::string_view id;                       // "ogre-mesh", "ogre-xml", "ogre-skeleton", ...
  std::vector<std::string_view> extensions;  // lower case, with the dot: ".mesh"
  // 0 = not this format, 100 = certainly this format.
  int (*probe)(std::span<const std::uint8_t> head);
  Result<model::Asset> (*read)(std::span<const std::uint8_t> bytes, Diagnostics& diag,
                               const ReadOptions& options);
  // Writes the file into `out` as it is made (a text format a buffer at a time, so that a
  // document never sits whole in memory). nullptr when the format cannot be written.
  Status (*write)(const model::Asset& asset, const WriteOptions& options, Diagnostics& diag,
                  ByteOutput& out);
  // The options `write` refuses (kUnsupported), without an asset: a caller can reject them
  // before any work (`write` checks them too). nullptr when the format cannot be written.
  Status (*check_write)(const WriteOptions& options);
  // Skeleton formats (.skeleton, .skeleton.xml); `read` and `write` are then nullptr.
  Result<model::Skeleton> (*read_skeleton)(std::span<const std::uint8_t> bytes, Diagnostics& diag,
                                           const ReadOptions& options) = nullptr;
  Status (*write_skeleton)(const model::Skeleton& skeleton, const WriteOptions& options,
                           Diagnostics& diag, ByteOutput& out) = nullptr;
  bool is_skeleton() const { return read_skeleton != nullptr; }
};

// The whole file in memory (format.write or format.write_skeleton into a VectorOutput).
Result<std::vector<std::uint8_t>> WriteToMemory(const Format& format, const model::Asset& asset,
                                                const WriteOptions& options, Diagnostics& diag);
Result<std::vector<std::uint8_t>> WriteToMemory(const Format& format,
                                                const model::Skeleton& skeleton,
                                                const WriteOptions& options, Diagnostics& diag);

}  // namespace meshpress::formats
