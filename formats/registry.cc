// SPDX-License-Identifier: GPL-3.0-or-later
// Built-in plug-ins. No static self-registration: this list is the registry. The web formats
// read and write through the plug-in module (web_plugin.h), loaded on first use.
#include "formats/registry.h"

#include <algorithm>
#include <cctype>

#include "formats/drc/drc.h"
#include "formats/gltf/gltf.h"
#include "formats/max3ds/max3ds.h"
#include "formats/ogre_binary/ogre_binary.h"
#include "formats/ogre_binary/versions.h"
#include "formats/ogre_skeleton/ogre_skeleton.h"
#include "formats/ogre_xml/ogre_xml.h"
#include "formats/web_plugin.h"

namespace meshpress::formats {
namespace {

Result<model::Asset> ReadOgreBinary(std::span<const std::uint8_t> bytes, Diagnostics& diag,
                                    const ReadOptions& options) {
  ogre_binary::ReadOptions o;
  o.ignore_lengths = options.ignore_lengths;
  return ogre_binary::Read(bytes, diag, o);
}

Status CheckOgreBinary(const WriteOptions& options) {
  if (options.version.empty()) return Status();
  const ogre_binary::VersionTraits* v = ogre_binary::FindVersionByName(options.version);
  if (v == nullptr || !v->writable)
    return Status(ErrorCode::kUnsupported, "unknown Ogre mesh version '" + options.version +
                                               "' (use 1.100, 1.8, 1.7, 1.4 or 1.0)");
  return Status();
}

Status WriteOgreBinary(const model::Asset& asset, const WriteOptions& options, Diagnostics& diag,
                       ByteOutput& out) {
  RETURN_IF_ERROR(CheckOgreBinary(options));
  ogre_binary::WriteOptions o;
  if (!options.version.empty())
    o.version = std::string(ogre_binary::FindVersionByName(options.version)->header);
  o.byte_order = options.byte_order;
  return WriteResult(ogre_binary::Write(asset, o, diag), out);
}

// Formats with one version and byte order: the options that choose them are refused.
Status RejectBinaryOptions(const WriteOptions& options, const char* what) {
  if (!options.version.empty() || options.byte_order)
    return Status(ErrorCode::kUnsupported,
                  std::string("a format version and byte order do not apply to ") + what)
        .About(Setting::kVersionOrByteOrder);
  return Status();
}

Result<model::Asset> ReadOgreXml(std::span<const std::uint8_t> bytes, Diagnostics& diag,
                                 const ReadOptions&) {
  return ogre_xml::Read(bytes, diag);
}

Status CheckOgreXml(const WriteOptions& options) {
  if (!options.version.empty() || options.byte_order)
    return Status(ErrorCode::kUnsupported,
                  "a format version and byte order apply to binary .mesh output, not XML")
        .About(Setting::kVersionOrByteOrder);
  return Status();
}

Status WriteOgreXml(const model::Asset& asset, const WriteOptions& options, Diagnostics& diag,
                    ByteOutput& out) {
  RETURN_IF_ERROR(CheckOgreXml(options));
  return ogre_xml::Write(asset, diag, out);
}

Result<model::Skeleton> ReadOgreSkeleton(std::span<const std::uint8_t> bytes, Diagnostics& diag,
                                         const ReadOptions& options) {
  ogre_skeleton::ReadOptions o;
  o.ignore_lengths = options.ignore_lengths;
  return ogre_skeleton::Read(bytes, diag, o);
}

Status CheckOgreSkeleton(const WriteOptions& options) {
  if (!options.version.empty() && ogre_skeleton::FindVersionByName(options.version) == nullptr)
    return Status(ErrorCode::kUnsupported,
                  "unknown Ogre skeleton version '" + options.version + "' (use 1.8 or 1.10)")
        .About(Setting::kVersionOrByteOrder);
  return Status();
}

Status WriteOgreSkeleton(const model::Skeleton& skeleton, const WriteOptions& options,
                         Diagnostics& diag, ByteOutput& out) {
  RETURN_IF_ERROR(CheckOgreSkeleton(options));
  ogre_skeleton::WriteOptions o;
  if (!options.version.empty()) o.version = ogre_skeleton::FindVersionByName(options.version);
  o.byte_order = options.byte_order;
  return WriteResult(ogre_skeleton::Write(skeleton, o, diag), out);
}

Result<model::Skeleton> ReadOgreSkeletonXml(std::span<const std::uint8_t> bytes, Diagnostics& diag,
                                            const ReadOptions&) {
  return ogre_xml::ReadSkeleton(bytes, diag);
}

Status CheckOgreSkeletonXml(const WriteOptions& options) {
  return RejectBinaryOptions(options, ".skeleton.xml (they are for binary .skeleton output)");
}

Status WriteOgreSkeletonXml(const model::Skeleton& skeleton, const WriteOptions& options,
                            Diagnostics& diag, ByteOutput& out) {
  RETURN_IF_ERROR(CheckOgreSkeletonXml(options));
  return ogre_xml::WriteSkeleton(skeleton, diag, out);
}

Result<model::Asset> ReadMax3ds(std::span<const std::uint8_t> bytes, Diagnostics& diag,
                                const ReadOptions& options) {
  max3ds::ReadOptions o;
  o.axis_conversion = options.axis_conversion;
  o.salvage = options.salvage;
  return max3ds::Read(bytes, diag, o);
}

Status CheckMax3ds(const WriteOptions& options) {
  if (!options.version.empty() || options.byte_order)
    return Status(ErrorCode::kUnsupported, ".3ds has one version and byte order (little-endian)");
  return Status();
}

Status WriteMax3ds(const model::Asset& asset, const WriteOptions& options, Diagnostics& diag,
                   ByteOutput& out) {
  RETURN_IF_ERROR(CheckMax3ds(options));
  max3ds::WriteOptions o;
  o.axis_conversion = options.axis_conversion;
  return WriteResult(max3ds::Write(asset, o, diag), out);
}

Result<model::Asset> ReadDrc(std::span<const std::uint8_t> bytes, Diagnostics& diag,
                             const ReadOptions&) {
  ASSIGN_OR_RETURN(const web::Plugin* web, web::Load());
  return web->read_drc(bytes, diag);
}

Status CheckDrc(const WriteOptions& options) {
  RETURN_IF_ERROR(RejectBinaryOptions(options, ".drc"));
  if (!options.draco)
    return Status(ErrorCode::kUnsupported, "a .drc file is always Draco-compressed")
        .About(Setting::kDraco);
  return Status();
}

Status WriteDrc(const model::Asset& asset, const WriteOptions& options, Diagnostics& diag,
                ByteOutput& out) {
  RETURN_IF_ERROR(CheckDrc(options));
  ASSIGN_OR_RETURN(const web::Plugin* web, web::Load());
  return web->write_drc(asset, options, diag, out);
}

Result<model::Asset> ReadGlb(std::span<const std::uint8_t> bytes, Diagnostics& diag,
                             const ReadOptions&) {
  ASSIGN_OR_RETURN(const web::Plugin* web, web::Load());
  return web->read_glb(bytes, diag);
}

Status CheckGlb(const WriteOptions& options) { return RejectBinaryOptions(options, ".glb"); }

Status WriteGlb(const model::Asset& asset, const WriteOptions& options, Diagnostics& diag,
                ByteOutput& out) {
  RETURN_IF_ERROR(CheckGlb(options));
  ASSIGN_OR_RETURN(const web::Plugin* web, web::Load());
  return web->write_glb(asset, options, diag, out);
}

const std::vector<Format>& Registry() {
  static const std::vector<Format> kFormats = {
      {"ogre-mesh",
       {".mesh"},
       &ogre_binary::Probe,
       &ReadOgreBinary,
       &WriteOgreBinary,
       &CheckOgreBinary},
      {"ogre-xml",
       {".mesh.xml", ".xml"},
       &ogre_xml::Probe,
       &ReadOgreXml,
       &WriteOgreXml,
       &CheckOgreXml},
      {"3ds", {".3ds"}, &max3ds::Probe, &ReadMax3ds, &WriteMax3ds, &CheckMax3ds},
      {"drc", {".drc"}, &drc::Probe, &ReadDrc, &WriteDrc, &CheckDrc},
      {"glb", {".glb"}, &gltf::Probe, &ReadGlb, &WriteGlb, &CheckGlb},
      {"ogre-skeleton",
       {".skeleton"},
       &ogre_skeleton::Probe,
       nullptr,
       nullptr,
       &CheckOgreSkeleton,
       &ReadOgreSkeleton,
       &WriteOgreSkeleton},
      {"ogre-skeleton-xml",
       {".skeleton.xml"},
       &ogre_xml::ProbeSkeleton,
       nullptr,
       nullptr,
       &CheckOgreSkeletonXml,
       &ReadOgreSkeletonXml,
       &WriteOgreSkeletonXml},
  };
  return kFormats;
}

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

}  // namespace

std::span<const Format> AllFormats() { return Registry(); }

Result<std::vector<std::uint8_t>> WriteToMemory(const Format& format, const model::Asset& asset,
                                                const WriteOptions& options, Diagnostics& diag) {
  if (format.write == nullptr)
    return Status(ErrorCode::kUnsupported, std::string(format.id) + " cannot be written");
  VectorOutput out;
  RETURN_IF_ERROR(format.write(asset, options, diag, out));
  return std::move(out.bytes);
}

Result<std::vector<std::uint8_t>> WriteToMemory(const Format& format,
                                                const model::Skeleton& skeleton,
                                                const WriteOptions& options, Diagnostics& diag) {
  if (format.write_skeleton == nullptr)
    return Status(ErrorCode::kUnsupported, std::string(format.id) + " cannot write a skeleton");
  VectorOutput out;
  RETURN_IF_ERROR(format.write_skeleton(skeleton, options, diag, out));
  return std::move(out.bytes);
}

const Format* FindFormatById(std::string_view id) {
  for (const Format& f : Registry())
    if (f.id == id) return &f;
  return nullptr;
}

const Format* FindFormatByPath(const std::string& path) {
  std::string lower = Lower(path);
  const Format* best = nullptr;
  std::size_t best_len = 0;
  for (const Format& f : Registry())
    for (std::string_view ext : f.extensions)
      if (lower.ends_with(ext) && ext.size() > best_len) {
        best = &f;
        best_len = ext.size();
      }
  return best;
}

Result<model::Asset> ReadAsset(const std::string& path, std::span<const std::uint8_t> bytes,
                               Diagnostics& diag, const ReadOptions& options) {
  const Format* format = FindFormatByPath(path);
  if (format == nullptr) return InvalidInput("unknown file type (extension) of '" + path + "'");
  if (!bytes.empty() && format->probe(bytes) == 0) {
    std::string also;
    for (const Format& f : Registry())
      if (&f != format && f.probe(bytes) > 0)
        also = " (its content looks like " + std::string(f.id) + ")";
    return InvalidInput("'" + path + "' has the extension of " + std::string(format->id) +
                            " but its content is not" + also,
                        "offset 0x0");
  }
  if (format->read == nullptr)
    return InvalidInput("'" + path + "' is a " + std::string(format->id) + " file, not a mesh");
  return format->read(bytes, diag, options);
}

Result<model::Skeleton> ReadSkeleton(const std::string& path, std::span<const std::uint8_t> bytes,
                                     Diagnostics& diag, const ReadOptions& options) {
  const Format* format = FindFormatByPath(path);
  if (format == nullptr) return InvalidInput("unknown file type (extension) of '" + path + "'");
  if (!format->is_skeleton())
    return InvalidInput("'" + path + "' is a " + std::string(format->id) +
                        " file, not a skeleton (.skeleton or .skeleton.xml)");
  if (!bytes.empty() && format->probe(bytes) == 0)
    return InvalidInput("'" + path + "' has the extension of " + std::string(format->id) +
                            " but its content is not",
                        "offset 0x0");
  return format->read_skeleton(bytes, diag, options);
}

}  // namespace meshpress::formats
