// SPDX-License-Identifier: GPL-3.0-or-later
// The Ogre binary .mesh plug-in: reader and writer for every version and both byte orders.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "src/base/diagnostics.h"
#include "src/base/status.h"
#include "src/model/asset.h"

namespace meshpress::formats::ogre_binary {

// One chunk as the reader found it (for `meshpress info --chunks` and tests).
struct ChunkSpan {
  std::size_t offset = 0;  // of the chunk header
  std::uint16_t id = 0;
  std::uint32_t stored_length = 0;
  std::uint64_t parsed_length = 0;  // what the content took
  int depth = 0;                    // 0 for M_MESH
};

struct ReadOptions {
  // Files whose version is written with exact chunk lengths (v1.100) are rejected when a
  // stored length disagrees with the content, which catches truncation and corruption.
  // true accepts such files as Ogre does (parse by content, lengths are diagnostics).
  bool ignore_lengths = false;
  // When set, receives every chunk read, in file order.
  std::vector<ChunkSpan>* chunk_map = nullptr;
};

// Parses a whole .mesh file. Errors (code kInvalidInput) carry the byte offset and chunk
// path. Warnings (kept unknown chunks, wrong lengths in old files...) go to `diag`.
Result<model::Asset> Read(std::span<const std::uint8_t> bytes, Diagnostics& diag,
                          const ReadOptions& options = {});

struct WriteOptions {
  // Exact header string of the version to write; empty means the asset's own version when
  // it came from a binary .mesh of a writable version, else the latest.
  std::string version;
  std::optional<ByteOrder> byte_order;  // default: the asset's
};

// Serialises `asset`. Lengths are computed exactly. What the target version cannot hold is
// converted or dropped with one warning per kind of loss in `diag` (the warning's part names
// what was affected). Errors: kUnsupported (e.g. legacy versions), kProcessing (asset is
// inconsistent: buffer sizes, 16-bit index overflow, names with line feeds).
Result<std::vector<std::uint8_t>> Write(const model::Asset& asset, const WriteOptions& options,
                                        Diagnostics& diag);

// 100 when `head` starts like an Ogre mesh of a known version, 50 for the mesh header with
// an unknown version, 0 otherwise.
int Probe(std::span<const std::uint8_t> head);

}  // namespace meshpress::formats::ogre_binary
