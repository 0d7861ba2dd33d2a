// SPDX-License-Identifier: GPL-3.0-or-later
// The web formats (.drc, .glb) as a plug-in module, loaded by the registry the first time a
// job reads or writes one of them.
//
// Why: they need Debian's shared libdraco, which is linked with BIND_NOW; loading it binds
// about 2,500 symbols and costs every process 1.3 ms on these machines, more than a small
// skeleton's whole conversion. Jobs that never touch .drc or .glb now never load it.
//
// The module, meshpress_web.so, holds the web plug-ins (formats/draco, formats/drc,
// formats/gltf), its own copy of the model and base layers (hidden: it exports one symbol)
// and links libdraco. Probes and option checks stay in meshpress::formats, so telling a
// file's format or refusing an option never loads it. Tests, fuzzers and benchmarks that call
// the web plug-ins directly link meshpress::formats_web instead.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "formats/format.h"
#include "formats/image/image.h"

// Set by the build for the loader and the module (cmake: meshpress_build_key).
#ifndef MESHPRESS_BUILD_KEY
#define MESHPRESS_BUILD_KEY "unknown"
#endif

namespace meshpress::formats::web {

// What the module gives: the formats' read and write, as in Format.
struct Plugin {
  Result<model::Asset> (*read_drc)(std::span<const std::uint8_t> bytes, Diagnostics& diag);
  Status (*write_drc)(const model::Asset& asset, const WriteOptions& options, Diagnostics& diag,
                      ByteOutput& out);
  Result<model::Asset> (*read_glb)(std::span<const std::uint8_t> bytes, Diagnostics& diag);
  Status (*write_glb)(const model::Asset& asset, const WriteOptions& options, Diagnostics& diag,
                      ByteOutput& out);
  // formats/image's ToWebImage: the textures of a .glb are the module's too (libsquish,
  // libpng and zlib stay out of other jobs' start-up as libdraco does).
  Result<image::WebImage> (*to_web_image)(std::span<const std::uint8_t> bytes,
                                          std::string_view file_name, Diagnostics& diag);
};

// The module's one exported symbol, extern "C":
//   const Plugin* meshpress_web_plugin(const char* key);
// It gives nullptr when `key` is not its own AbiKey(): a module of another build, whose
// types may differ, is refused instead of called.
inline constexpr const char* kEntryPoint = "meshpress_web_plugin";
using EntryPoint = const Plugin* (*)(const char* key);

// The version of this interface (bump it when Plugin changes), the build's key (version,
// build type, sanitizers: MESHPRESS_BUILD_KEY) and the sizes of the types that cross.
inline std::string AbiKey() {
  return std::string("web-plugin-2 ") + MESHPRESS_BUILD_KEY + " " + std::to_string(sizeof(Plugin)) +
         " " + std::to_string(sizeof(model::Asset)) + " " + std::to_string(sizeof(model::SubMesh)) +
         " " + std::to_string(sizeof(model::VertexData)) + " " +
         std::to_string(sizeof(WriteOptions)) + " " + std::to_string(sizeof(Diagnostics)) + " " +
         std::to_string(sizeof(Status)) + " " + std::to_string(sizeof(model::WebMaterial)) + " " +
         std::to_string(sizeof(model::WebImage)) + " " + std::to_string(sizeof(image::WebImage));
}

// A texture as a .glb embeds it (formats/image/image.h, ToWebImage), through the module.
Result<image::WebImage> ToWebImage(std::span<const std::uint8_t> bytes, std::string_view file_name,
                                   Diagnostics& diag);

// The module, loaded once (thread-safe) from $MESHPRESS_WEB_PLUGIN (a file) when that is
// set, else from the first of: <program's folder>/../<libdir>/meshpress/meshpress_web.so (the
// installed and the build tree's layout), the build tree's module, the configured install
// location. kUnsupported, naming every place tried and why, when none loads.
Result<const Plugin*> Load();

}  // namespace meshpress::formats::web
