// SPDX-License-Identifier: GPL-3.0-or-later
// The entry point of meshpress_web.so (web_plugin.h): the .drc and .glb plug-ins behind the
// Plugin table. The only file of the module that is not also in meshpress::formats_web.
#include "formats/web_plugin.h"

#include <cstring>

#include "formats/drc/drc.h"
#include "formats/gltf/gltf.h"

namespace meshpress::formats::web {
namespace {

draco_io::WebWriteOptions WebOptions(const WriteOptions& options) {
  draco_io::WebWriteOptions o;
  o.compress = options.draco;
  o.max_error = options.max_error;
  o.materials = options.materials;
  return o;
}

Result<model::Asset> ReadDrc(std::span<const std::uint8_t> bytes, Diagnostics& diag) {
  return drc::Read(bytes, diag);
}
Status WriteDrc(const model::Asset& asset, const WriteOptions& options, Diagnostics& diag,
                ByteOutput& out) {
  return WriteResult(drc::Write(asset, WebOptions(options), diag), out);
}
Result<model::Asset> ReadGlb(std::span<const std::uint8_t> bytes, Diagnostics& diag) {
  return gltf::Read(bytes, diag);
}
Status WriteGlb(const model::Asset& asset, const WriteOptions& options, Diagnostics& diag,
                ByteOutput& out) {
  return WriteResult(gltf::Write(asset, WebOptions(options), diag), out);
}

Result<image::WebImage> ToWebImage(std::span<const std::uint8_t> bytes, std::string_view file_name,
                                   Diagnostics& diag) {
  return image::ToWebImage(bytes, file_name, diag);
}

constexpr Plugin kPlugin = {&ReadDrc, &WriteDrc, &ReadGlb, &WriteGlb, &ToWebImage};

}  // namespace
}  // namespace meshpress::formats::web

extern "C" __attribute__((visibility("default"))) const meshpress::formats::web::Plugin*
meshpress_web_plugin(const char* key) {
  using meshpress::formats::web::AbiKey;
  return key != nullptr && AbiKey() == key ? &meshpress::formats::web::kPlugin : nullptr;
}
