// SPDX-License-Identifier: GPL-3.0-or-later
// Ogre binary .mesh reader: content driven like Ogre's, every chunk kept, every count checked
// against the bytes left before anything is allocated (ogre-mesh-format.md sections 1-4).
#include <algorithm>
#include <cstring>
#include <string>

#include "formats/ogre_binary/chunk_ids.h"
#include "formats/ogre_binary/internal.h"
#include "formats/ogre_binary/ogre_binary.h"
#include "formats/ogre_binary/versions.h"
#include "src/base/byte_io.h"
#include "src/model/vertex_format.h"

namespace meshpress::formats::ogre_binary {
namespace {

using model::Asset;
using model::VertexData;

struct ChunkHeader {
  std::uint16_t id = 0;
  std::uint32_t length = 0;
  std::size_t start = 0;
};

// An open chunk: where it started, what it declared, and by how much Ogre's own writers are
// known to under-count it (ogre-mesh-format.md 1.6), which the length check tolerates.
struct Frame {
  std::string name;
  std::size_t start;
  std::uint32_t declared;
  std::uint64_t slack;
};

class Reader {
 public:
  Reader(std::span<const std::uint8_t> bytes, Diagnostics& diag, const ReadOptions& options)
      : in_(bytes), diag_(diag), options_(options) {}

  Result<Asset> Run();

 private:
  // --- errors and frames ---
  std::string Location(std::size_t offset) const {
    std::string loc = "offset " + HexOffset(offset);
    if (!frames_.empty()) {
      loc += ", ";
      for (std::size_t i = 0; i < frames_.size(); ++i) {
        if (i) loc += '/';
        loc += frames_[i].name;
      }
    }
    return loc;
  }
  Status Error(std::string message) const { return ErrorAt(in_.offset(), std::move(message)); }
  Status ErrorAt(std::size_t offset, std::string message) const {
    return InvalidInput(std::move(message), Location(offset));
  }
  Status Truncated(const char* what, std::uint64_t need) const {
    return Error(std::string("truncated: ") + what + " needs " + std::to_string(need) + " bytes, " +
                 std::to_string(in_.remaining()) + " left");
  }
  // Fails unless `count` records of `record_size` bytes fit in what is left of the file.
  Status NeedRecords(const char* what, std::uint64_t count, std::uint64_t record_size) const {
    std::uint64_t need = count * record_size;
    if ((record_size != 0 && need / record_size != count) || need > in_.remaining())
      return Error(std::string(what) + " count " + std::to_string(count) + " needs " +
                   std::to_string(need) + " bytes, only " + std::to_string(in_.remaining()) +
                   " left");
    return Status::Ok();
  }

  bool PeekHeader(ChunkHeader& h) {
    if (in_.remaining() < kChunkHeaderSize) return false;
    std::size_t at = in_.offset();
    h.start = at;
    bool ok = in_.ReadU16(h.id) && in_.ReadU32(h.length);
    in_.Seek(at);
    return ok;
  }
  // Enters a chunk. In files with exact lengths, a chunk that claims to run past the end of
  // the file means truncation: say so at once, before parsing what is left.
  Status Open(const ChunkHeader& h, std::string name) {
    if (exact() && std::uint64_t{h.start} + h.length > in_.size()) {
      frames_.push_back({std::move(name), h.start, h.length, 0});
      Status s = ErrorAt(h.start, "truncated: " + frames_.back().name + " stores length " +
                                      std::to_string(h.length) + " but only " +
                                      std::to_string(in_.size() - h.start) +
                                      " bytes are left in the file");
      frames_.pop_back();
      return s;
    }
    in_.Skip(kChunkHeaderSize);
    if (options_.chunk_map != nullptr) {
      chunk_index_.push_back(options_.chunk_map->size());
      options_.chunk_map->push_back({h.start, h.id, h.length, 0, static_cast<int>(frames_.size())});
    }
    frames_.push_back({std::move(name), h.start, h.length, 0});
    return Status::Ok();
  }
  bool exact() const { return version_->exact_lengths && !options_.ignore_lengths; }
  // Closes the innermost chunk and checks its stored length against what was parsed.
  Status Close();
  void AddSlack(std::uint64_t n) { frames_.back().slack += n; }

  // --- primitives ---
  Status U16(std::uint16_t& v, const char* what) {
    return in_.ReadU16(v) ? Status::Ok() : Truncated(what, 2);
  }
  Status U32(std::uint32_t& v, const char* what) {
    return in_.ReadU32(v) ? Status::Ok() : Truncated(what, 4);
  }
  Status Bool(bool& v, const char* what) {
    return in_.ReadBool(v) ? Status::Ok() : Truncated(what, 1);
  }
  Status F32(Float32& v, const char* what) {
    return in_.ReadF32(v) ? Status::Ok() : Truncated(what, 4);
  }
  Status F32s(Float32* v, int n, const char* what) {
    for (int i = 0; i < n; ++i) RETURN_IF_ERROR(F32(v[i], what));
    return Status::Ok();
  }
  Status String(std::string& s, const char* what) {
    if (!in_.ReadTerminated('\n', s))
      return Error(std::string("truncated: ") + what + " string has no line feed before the end");
    if (!s.empty() && s.back() == '\r') s.pop_back();
    return Status::Ok();
  }
  Status Indices(std::uint32_t count, bool is_32bit, model::IndexBuffer& out, const char* what);
  Status FloatArray(std::uint64_t count, std::vector<Float32>& out, const char* what);

  // --- chunks ---
  Status ReadMesh(const ChunkHeader& h);
  Status ReadGeometry(const ChunkHeader& h, VertexData& vd, const std::string& name);
  Status ReadLegacyGeometryChildren(VertexData& vd);
  Status ReadDeclaration(const ChunkHeader& h, VertexData& vd);
  Status ReadVertexBuffer(const ChunkHeader& h, VertexData& vd);
  Status ValidateGeometry(VertexData& vd, std::size_t at);
  Status ReadSubmesh(const ChunkHeader& h, std::size_t index);
  Status ReadBoneAssignment(const ChunkHeader& h, model::BoneAssignment& ba);
  Status ReadLod(const ChunkHeader& h);
  Status ReadLodGenerated100(model::LodLevel& level, std::size_t level_number);
  Status ReadEdgeLists(const ChunkHeader& h);
  Status ReadPoses(const ChunkHeader& h);
  Status ReadAnimations(const ChunkHeader& h);
  Status ReadAnimation(const ChunkHeader& h, model::Animation& anim, std::size_t index);
  Status ReadTrack(const ChunkHeader& h, model::AnimationTrack& track, std::size_t index);
  Status ReadExtremes(const ChunkHeader& h);
  Status ReadOpaque(const ChunkHeader& h, model::OpaqueChunk& out);

  ByteCursor in_;
  Diagnostics& diag_;
  ReadOptions options_;
  const VersionTraits* version_ = nullptr;
  std::vector<Frame> frames_;
  Asset asset_;
  std::size_t length_mismatches_ = 0;
  std::string first_mismatch_;
  std::vector<std::size_t> chunk_index_;  // chunk_map entries of the open frames
};

Status Reader::Close() {
  Frame f = std::move(frames_.back());
  frames_.pop_back();
  std::uint64_t parsed = in_.offset() - f.start;
  if (options_.chunk_map != nullptr) {
    (*options_.chunk_map)[chunk_index_.back()].parsed_length = parsed;
    chunk_index_.pop_back();
  }
  bool matches = f.declared <= parsed && f.declared + f.slack >= parsed;
  if (!matches) {
    std::string what = f.name + " stores length " + std::to_string(f.declared) +
                       " but its content is " + std::to_string(parsed) + " bytes";
    if (exact()) {
      frames_.push_back(f);  // report the chunk itself in the path
      const bool truncated = f.start + std::uint64_t{f.declared} > in_.size();
      Status s = ErrorAt(f.start, what + (truncated ? " (the file is truncated or corrupt)"
                                                    : " (corrupt file, or written by a tool that "
                                                      "stores wrong lengths)"));
      frames_.pop_back();
      if (truncated) return s;
      return std::move(s).About(Setting::kIgnoreLengths);
    }
    if (length_mismatches_++ == 0) first_mismatch_ = Location(f.start) + ": " + what;
  }
  if (!frames_.empty()) frames_.back().slack += f.slack;
  return Status::Ok();
}

Status Reader::Indices(std::uint32_t count, bool is_32bit, model::IndexBuffer& out,
                       const char* what) {
  out.is_32bit = is_32bit;
  RETURN_IF_ERROR(NeedRecords(what, count, is_32bit ? 4 : 2));
  out.indices.resize(count);
  for (std::uint32_t i = 0; i < count; ++i) {
    if (is_32bit) {
      in_.ReadU32(out.indices[i]);
    } else {
      std::uint16_t v = 0;
      in_.ReadU16(v);
      out.indices[i] = v;
    }
  }
  return Status::Ok();
}

Status Reader::FloatArray(std::uint64_t count, std::vector<Float32>& out, const char* what) {
  RETURN_IF_ERROR(NeedRecords(what, count, 4));
  out.resize(count);
  for (Float32& f : out) in_.ReadF32(f);
  return Status::Ok();
}

Result<Asset> Reader::Run() {
  if (in_.size() == 0) return InvalidInput("empty file: not an Ogre mesh", "offset 0x0");
  if (in_.size() < 2) return InvalidInput("file too short for an Ogre mesh header", "offset 0x0");
  const std::uint8_t* b = in_.data().data();
  if (b[0] == 0x00 && b[1] == 0x10) {
    in_.set_order(ByteOrder::kLittle);
  } else if (b[0] == 0x10 && b[1] == 0x00) {
    in_.set_order(ByteOrder::kBig);
  } else {
    return InvalidInput("not an Ogre mesh: header id is neither 0x1000 little- nor big-endian",
                        "offset 0x0");
  }
  in_.Skip(2);
  asset_.source.format = "ogre-mesh";
  asset_.source.byte_order = in_.order();
  std::string header;
  if (!in_.ReadTerminated('\n', header) || header.size() > 64)
    return InvalidInput("not an Ogre mesh: no version string after the header id", "offset 0x2");
  if (!header.empty() && header.back() == '\r') header.pop_back();
  version_ = FindVersionByHeader(header);
  if (version_ == nullptr)
    return InvalidInput("unknown mesh version '" + header + "'", "offset 0x2");
  asset_.source.version = header;

  ChunkHeader h;
  if (!PeekHeader(h) || h.id != M_MESH) {
    return Error(in_.at_end() ? "truncated: no M_MESH chunk after the header"
                              : "expected M_MESH (0x3000) after the header");
  }
  RETURN_IF_ERROR(ReadMesh(h));

  // Whatever follows M_MESH is kept byte for byte (Ogre would not read it), but a piece of a
  // chunk header is the cut end of a file.
  if (!in_.at_end() && in_.remaining() < kChunkHeaderSize)
    return Error("truncated: " + std::to_string(in_.remaining()) +
                 " bytes left, fewer than a chunk header");
  if (!in_.at_end()) {
    std::size_t at = in_.offset();
    std::span<const std::uint8_t> rest;
    in_.ReadBytes(in_.remaining(), rest);
    if (exact())
      return ErrorAt(at, std::to_string(rest.size()) +
                             " bytes after the end of M_MESH: unknown chunk or corrupt file");
    asset_.trailing_bytes.assign(rest.begin(), rest.end());
    diag_.Note("trailing_bytes",
               Location(at) + ": " + std::to_string(rest.size()) +
                   " bytes after M_MESH that Ogre does not read; kept as they are");
  }
  if (length_mismatches_ > 0)
    diag_.Note("chunk_lengths", std::to_string(length_mismatches_) +
                                    " stored chunk lengths disagree with the content (usual in "
                                    "files written by Ogre <= 1.9); parsed by content. First: " +
                                    first_mismatch_);
  return std::move(asset_);
}

Status Reader::ReadMesh(const ChunkHeader& h) {
  RETURN_IF_ERROR(Open(h, "M_MESH"));
  RETURN_IF_ERROR(Bool(asset_.skeletally_animated, "skeletallyAnimated"));
  std::vector<std::uint16_t> order;
  ChunkHeader c;
  while (PeekHeader(c)) {
    switch (c.id) {
      case M_GEOMETRY:
        if (asset_.shared_geometry) return Error("second shared M_GEOMETRY in M_MESH");
        asset_.shared_geometry.emplace();
        RETURN_IF_ERROR(ReadGeometry(c, *asset_.shared_geometry, "M_GEOMETRY(shared)"));
        break;
      case M_SUBMESH:
        RETURN_IF_ERROR(ReadSubmesh(c, asset_.submeshes.size()));
        break;
      case M_MESH_SKELETON_LINK: {
        if (asset_.skeleton) return Error("second M_MESH_SKELETON_LINK");
        RETURN_IF_ERROR(Open(c, "M_MESH_SKELETON_LINK"));
        std::string name;
        RETURN_IF_ERROR(String(name, "skeleton name"));
        asset_.skeleton = std::move(name);
        RETURN_IF_ERROR(Close());
        break;
      }
      case M_MESH_BONE_ASSIGNMENT:
        RETURN_IF_ERROR(ReadBoneAssignment(c, asset_.shared_bone_assignments.emplace_back()));
        break;
      case M_MESH_LOD_LEVEL:
        if (asset_.lod) return Error("second M_MESH_LOD_LEVEL: LOD levels already exist");
        RETURN_IF_ERROR(ReadLod(c));
        break;
      case M_MESH_BOUNDS: {
        if (asset_.bounds) return Error("second M_MESH_BOUNDS");
        RETURN_IF_ERROR(Open(c, "M_MESH_BOUNDS"));
        model::Bounds& bd = asset_.bounds.emplace();
        RETURN_IF_ERROR(F32s(bd.min, 3, "bounds min"));
        RETURN_IF_ERROR(F32s(bd.max, 3, "bounds max"));
        RETURN_IF_ERROR(F32(bd.radius, "bounds radius"));
        RETURN_IF_ERROR(Close());
        break;
      }
      case M_SUBMESH_NAME_TABLE: {
        if (asset_.submesh_names) return Error("second M_SUBMESH_NAME_TABLE");
        RETURN_IF_ERROR(Open(c, "M_SUBMESH_NAME_TABLE"));
        auto& names = asset_.submesh_names.emplace();
        ChunkHeader e;
        while (PeekHeader(e) && e.id == M_SUBMESH_NAME_TABLE_ELEMENT) {
          RETURN_IF_ERROR(
              Open(e, "M_SUBMESH_NAME_TABLE_ELEMENT[" + std::to_string(names.size()) + "]"));
          model::SubMeshName& n = names.emplace_back();
          RETURN_IF_ERROR(U16(n.index, "submesh index"));
          RETURN_IF_ERROR(String(n.name, "submesh name"));
          RETURN_IF_ERROR(Close());
        }
        RETURN_IF_ERROR(Close());
        break;
      }
      case M_EDGE_LISTS:
        if (asset_.edge_lists) return Error("second M_EDGE_LISTS");
        RETURN_IF_ERROR(ReadEdgeLists(c));
        break;
      case M_POSES:
        if (asset_.poses) return Error("second M_POSES");
        RETURN_IF_ERROR(ReadPoses(c));
        break;
      case M_ANIMATIONS:
        if (asset_.animations) return Error("second M_ANIMATIONS");
        RETURN_IF_ERROR(ReadAnimations(c));
        break;
      case M_TABLE_EXTREMES:
        RETURN_IF_ERROR(ReadExtremes(c));
        break;
      default: {
        // Ogre ends the mesh at any id it does not know. An id of the format that does not
        // belong here means the same for us; a chunk of an unknown id whose length fits is
        // kept byte for byte.
        if (!ChunkName(c.id).empty() || c.id == kOpaqueMarker || c.length < kChunkHeaderSize ||
            c.length > in_.remaining())
          goto done;
        RETURN_IF_ERROR(ReadOpaque(c, asset_.opaque_chunks.emplace_back()));
        diag_.Note("unknown_chunks", Location(c.start) + ": unknown chunk id " + HexOffset(c.id) +
                                         " (" + std::to_string(c.length) +
                                         " bytes) kept as it is; Ogre stops reading there");
        order.push_back(kOpaqueMarker);
        continue;
      }
    }
    order.push_back(c.id);
  }
done:
  if (order != CanonicalMeshOrder(asset_)) asset_.child_order = std::move(order);
  // Only the newest layout can be checked against the mesh's own length: old writers get it
  // wrong (its end points past the end of the file in every v1.40 corpus file).
  return Close();
}

Status Reader::ReadOpaque(const ChunkHeader& h, model::OpaqueChunk& out) {
  out.id = h.id;
  if (options_.chunk_map != nullptr)
    options_.chunk_map->push_back(
        {h.start, h.id, h.length, h.length, static_cast<int>(frames_.size())});
  std::span<const std::uint8_t> bytes;
  if (!in_.ReadBytes(h.length, bytes)) return Truncated("unknown chunk", h.length);
  out.bytes.assign(bytes.begin(), bytes.end());
  return Status::Ok();
}

Status Reader::ReadBoneAssignment(const ChunkHeader& h, model::BoneAssignment& ba) {
  RETURN_IF_ERROR(Open(h, ChunkName(h.id).data()));
  RETURN_IF_ERROR(U32(ba.vertex, "vertex index"));
  RETURN_IF_ERROR(U16(ba.bone, "bone index"));
  RETURN_IF_ERROR(F32(ba.weight, "weight"));
  return Close();
}

Status Reader::ReadSubmesh(const ChunkHeader& h, std::size_t index) {
  RETURN_IF_ERROR(Open(h, "M_SUBMESH[" + std::to_string(index) + "]"));
  model::SubMesh& sm = asset_.submeshes.emplace_back();
  RETURN_IF_ERROR(String(sm.material, "material name"));
  RETURN_IF_ERROR(Bool(sm.use_shared_vertices, "useSharedVertices"));
  std::uint32_t count = 0;
  RETURN_IF_ERROR(U32(count, "index count"));
  bool is_32bit = false;
  RETURN_IF_ERROR(Bool(is_32bit, "indexes32Bit"));
  RETURN_IF_ERROR(Indices(count, is_32bit, sm.index, "index"));
  if (!sm.use_shared_vertices) {
    ChunkHeader g;
    if (!PeekHeader(g) || g.id != M_GEOMETRY)
      return Error("missing M_GEOMETRY: a submesh without shared vertices needs its own");
    sm.geometry.emplace();
    RETURN_IF_ERROR(ReadGeometry(g, *sm.geometry, "M_GEOMETRY"));
  }
  std::vector<std::uint16_t> order;
  ChunkHeader c;
  while (PeekHeader(c)) {
    if (c.id == M_SUBMESH_OPERATION) {
      if (sm.operation) return Error("second M_SUBMESH_OPERATION");
      RETURN_IF_ERROR(Open(c, "M_SUBMESH_OPERATION"));
      std::uint16_t op = 0;
      RETURN_IF_ERROR(U16(op, "operation type"));
      sm.operation = op;
      RETURN_IF_ERROR(Close());
    } else if (c.id == M_SUBMESH_BONE_ASSIGNMENT) {
      RETURN_IF_ERROR(ReadBoneAssignment(c, sm.bone_assignments.emplace_back()));
    } else if (c.id == M_SUBMESH_TEXTURE_ALIAS) {
      RETURN_IF_ERROR(Open(c, "M_SUBMESH_TEXTURE_ALIAS"));
      model::TextureAlias& ta = sm.texture_aliases.emplace_back();
      RETURN_IF_ERROR(String(ta.alias, "alias name"));
      RETURN_IF_ERROR(String(ta.texture, "texture name"));
      RETURN_IF_ERROR(Close());
    } else {
      break;
    }
    order.push_back(c.id);
  }
  if (order != CanonicalSubmeshOrder(sm)) sm.child_order = std::move(order);
  return Close();
}

Status Reader::ReadGeometry(const ChunkHeader& h, VertexData& vd, const std::string& name) {
  RETURN_IF_ERROR(Open(h, name));
  std::size_t at = h.start;
  RETURN_IF_ERROR(U32(vd.vertex_count, "vertex count"));
  if (version_->legacy_geometry) {
    RETURN_IF_ERROR(ReadLegacyGeometryChildren(vd));
  } else {
    std::vector<std::uint16_t> order;
    ChunkHeader c;
    while (PeekHeader(c)) {
      if (c.id == M_GEOMETRY_VERTEX_DECLARATION) {
        if (std::count(order.begin(), order.end(), M_GEOMETRY_VERTEX_DECLARATION) > 0)
          return Error("second M_GEOMETRY_VERTEX_DECLARATION in one M_GEOMETRY");
        RETURN_IF_ERROR(ReadDeclaration(c, vd));
      } else if (c.id == M_GEOMETRY_VERTEX_BUFFER) {
        RETURN_IF_ERROR(ReadVertexBuffer(c, vd));
      } else {
        break;
      }
      order.push_back(c.id);
    }
    if (order != CanonicalGeometryOrder(vd)) vd.child_order = std::move(order);
  }
  RETURN_IF_ERROR(ValidateGeometry(vd, at));
  if (in_.order() == ByteOrder::kBig)
    for (model::VertexBuffer& b : vd.buffers)
      SwapVertexBytes(vd.elements, b.bind_index, b.vertex_size, b.data);
  return Close();
}

Status Reader::ReadDeclaration(const ChunkHeader& h, VertexData& vd) {
  RETURN_IF_ERROR(Open(h, "M_GEOMETRY_VERTEX_DECLARATION"));
  ChunkHeader e;
  while (PeekHeader(e) && e.id == M_GEOMETRY_VERTEX_ELEMENT) {
    RETURN_IF_ERROR(
        Open(e, "M_GEOMETRY_VERTEX_ELEMENT[" + std::to_string(vd.elements.size()) + "]"));
    model::VertexElement& el = vd.elements.emplace_back();
    RETURN_IF_ERROR(U16(el.source, "source"));
    RETURN_IF_ERROR(U16(el.type, "type"));
    RETURN_IF_ERROR(U16(el.semantic, "semantic"));
    RETURN_IF_ERROR(U16(el.offset, "offset"));
    RETURN_IF_ERROR(U16(el.index, "index"));
    if (!model::TypeInfo(el.type).known())
      return Error("invalid vertex element type " + std::to_string(el.type) +
                   " (known types are 0 to 39)");
    for (const model::VertexBuffer& b : vd.buffers)
      if (b.bind_index == el.source)
        return Error("vertex element for source " + std::to_string(el.source) +
                     " after that source's buffer was read");
    RETURN_IF_ERROR(Close());
  }
  return Close();
}

Status Reader::ReadVertexBuffer(const ChunkHeader& h, VertexData& vd) {
  RETURN_IF_ERROR(Open(h, "M_GEOMETRY_VERTEX_BUFFER[" + std::to_string(vd.buffers.size()) + "]"));
  model::VertexBuffer& b = vd.buffers.emplace_back();
  RETURN_IF_ERROR(U16(b.bind_index, "bind index"));
  RETURN_IF_ERROR(U16(b.vertex_size, "vertex size"));
  for (std::size_t i = 0; i + 1 < vd.buffers.size(); ++i)
    if (vd.buffers[i].bind_index == b.bind_index)
      return Error("duplicate vertex buffer binding " + std::to_string(b.bind_index));
  ChunkHeader d;
  if (!PeekHeader(d) || d.id != M_GEOMETRY_VERTEX_BUFFER_DATA)
    return Error("missing M_GEOMETRY_VERTEX_BUFFER_DATA after M_GEOMETRY_VERTEX_BUFFER");
  RETURN_IF_ERROR(Open(d, "M_GEOMETRY_VERTEX_BUFFER_DATA"));
  RETURN_IF_ERROR(NeedRecords("vertex", vd.vertex_count, b.vertex_size));
  std::span<const std::uint8_t> data;
  in_.ReadBytes(std::size_t{vd.vertex_count} * b.vertex_size, data);
  b.data.assign(data.begin(), data.end());
  RETURN_IF_ERROR(Close());
  return Close();
}

Status Reader::ValidateGeometry(VertexData& vd, std::size_t at) {
  for (const model::VertexElement& e : vd.elements)
    if (vd.FindBuffer(e.source) == nullptr)
      return ErrorAt(at, "vertex element " + std::string(model::SemanticName(e.semantic)) +
                             " refers to source " + std::to_string(e.source) +
                             ", which has no vertex buffer");
  if (vd.vertex_count > 0 && vd.buffers.empty())
    return ErrorAt(at, std::to_string(vd.vertex_count) + " vertices but no vertex buffer");
  for (const model::VertexBuffer& b : vd.buffers) {
    std::uint32_t sum = 0;
    for (const model::VertexElement& e : vd.elements) {
      if (e.source != b.bind_index) continue;
      const model::VertexTypeInfo& info = model::TypeInfo(e.type);
      sum += info.size;
      if (std::uint32_t{e.offset} + info.size > b.vertex_size)
        return ErrorAt(at, "vertex element " + std::string(info.name) + " at offset " +
                               std::to_string(e.offset) + " exceeds the stride " +
                               std::to_string(b.vertex_size) + " of buffer " +
                               std::to_string(b.bind_index));
    }
    if (sum != b.vertex_size)
      return ErrorAt(at, "buffer " + std::to_string(b.bind_index) + " vertex size " +
                             std::to_string(b.vertex_size) +
                             " does not agree with the declaration (elements sum to " +
                             std::to_string(sum) + ")");
  }
  return Status::Ok();
}

// v1.20 and older: positions inline, then normals / colours / texture coordinates chunks,
// each turned into a source of its own (ogre-mesh-format.md 3.6).
Status Reader::ReadLegacyGeometryChildren(VertexData& vd) {
  auto add = [&](std::uint16_t type, std::uint16_t semantic, std::uint16_t index,
                 std::uint16_t size) -> model::VertexBuffer& {
    std::uint16_t source = static_cast<std::uint16_t>(vd.buffers.size());
    vd.elements.push_back({source, type, semantic, 0, index});
    model::VertexBuffer& b = vd.buffers.emplace_back();
    b.bind_index = source;
    b.vertex_size = size;
    return b;
  };
  auto read_words = [&](model::VertexBuffer& b, std::uint32_t words_per_vertex) -> Status {
    RETURN_IF_ERROR(NeedRecords("vertex", vd.vertex_count, 4ull * words_per_vertex));
    b.data.resize(std::size_t{vd.vertex_count} * words_per_vertex * 4);
    for (std::size_t i = 0; i < b.data.size(); i += 4) {
      std::uint32_t w = 0;
      in_.ReadU32(w);
      StoreUnsigned(b.data.data() + i, w, ByteOrder::kLittle);
    }
    return Status::Ok();
  };
  RETURN_IF_ERROR(read_words(add(model::kFloat3, model::kPosition, 0, 12), 3));
  std::uint16_t texcoord_sets = 0;
  ChunkHeader c;
  while (PeekHeader(c)) {
    if (c.id == 0x5100) {
      RETURN_IF_ERROR(Open(c, "M_GEOMETRY_NORMALS"));
      RETURN_IF_ERROR(read_words(add(model::kFloat3, model::kNormal, 0, 12), 3));
    } else if (c.id == 0x5200) {
      RETURN_IF_ERROR(Open(c, "M_GEOMETRY_COLOURS"));
      RETURN_IF_ERROR(read_words(add(model::kColour, model::kDiffuse, 0, 4), 1));
    } else if (c.id == M_GEOMETRY_TEXCOORDS) {
      RETURN_IF_ERROR(Open(c, "M_GEOMETRY_TEXCOORDS"));
      std::uint16_t dims = 0;
      RETURN_IF_ERROR(U16(dims, "texture coordinate dimensions"));
      if (dims < 1 || dims > 3) return Error("texture coordinate dimensions must be 1 to 3");
      model::VertexBuffer& b =
          add(static_cast<std::uint16_t>(model::kFloat1 + dims - 1), model::kTexCoord,
              texcoord_sets++, static_cast<std::uint16_t>(4 * dims));
      RETURN_IF_ERROR(read_words(b, dims));
      if (version_->flip_v && dims == 2) {
        for (std::size_t i = 4; i < b.data.size(); i += 8) {
          float v;
          std::memcpy(&v, b.data.data() + i, 4);
          v = 1.0f - v;
          std::memcpy(b.data.data() + i, &v, 4);
        }
      }
    } else {
      break;
    }
    RETURN_IF_ERROR(Close());
  }
  return Status::Ok();
}

Status Reader::ReadLod(const ChunkHeader& h) {
  RETURN_IF_ERROR(Open(h, "M_MESH_LOD_LEVEL"));
  model::Lod& lod = asset_.lod.emplace();
  lod.layout = version_->lod_layout;
  if (lod.layout != model::LodLayout::kV1_4) {
    std::string strategy;
    RETURN_IF_ERROR(String(strategy, "LOD strategy"));
    lod.strategy = std::move(strategy);
  }
  RETURN_IF_ERROR(U16(lod.num_levels, "LOD level count"));
  if (lod.layout != model::LodLayout::kV1_100)
    RETURN_IF_ERROR(Bool(lod.manual_flag, "LOD manual flag"));
  std::size_t levels = lod.num_levels > 0 ? lod.num_levels - 1u : 0;
  RETURN_IF_ERROR(NeedRecords("LOD level", levels, kChunkHeaderSize + 4));
  lod.levels.reserve(levels);
  const std::size_t submeshes = asset_.submeshes.size();
  for (std::size_t i = 0; i < levels; ++i) {
    model::LodLevel& level = lod.levels.emplace_back();
    ChunkHeader c;
    bool have = PeekHeader(c);
    std::string tag = "[" + std::to_string(i + 1) + "]";
    if (lod.layout == model::LodLayout::kV1_100) {
      if (!have || (c.id != M_MESH_LOD_MANUAL && c.id != M_MESH_LOD_GENERATED))
        return Error(
            "invalid LOD usage: expected M_MESH_LOD_MANUAL or M_MESH_LOD_GENERATED "
            "for level " +
            std::to_string(i + 1));
      level.manual = c.id == M_MESH_LOD_MANUAL;
      RETURN_IF_ERROR(Open(c, std::string(ChunkName(c.id)) + tag));
      RETURN_IF_ERROR(F32(level.value, "LOD value"));
      if (level.manual) {
        RETURN_IF_ERROR(String(level.manual_mesh_name, "manual LOD mesh name"));
      } else {
        RETURN_IF_ERROR(ReadLodGenerated100(level, i + 1));
      }
      RETURN_IF_ERROR(Close());
      continue;
    }
    if (!have || c.id != M_MESH_LOD_USAGE)
      return Error("missing M_MESH_LOD_USAGE for level " + std::to_string(i + 1));
    RETURN_IF_ERROR(Open(c, "M_MESH_LOD_USAGE" + tag));
    RETURN_IF_ERROR(F32(level.value, "LOD value"));
    level.manual = lod.manual_flag;
    if (lod.manual_flag) {
      ChunkHeader m;
      if (!PeekHeader(m) || m.id != M_MESH_LOD_MANUAL) return Error("missing M_MESH_LOD_MANUAL");
      RETURN_IF_ERROR(Open(m, "M_MESH_LOD_MANUAL"));
      RETURN_IF_ERROR(String(level.manual_mesh_name, "manual LOD mesh name"));
      RETURN_IF_ERROR(Close());
    } else {
      RETURN_IF_ERROR(NeedRecords("LOD submesh", submeshes, kChunkHeaderSize + 5));
      level.submeshes.resize(submeshes);
      for (std::size_t s = 0; s < submeshes; ++s) {
        ChunkHeader g;
        if (!PeekHeader(g) || g.id != M_MESH_LOD_GENERATED)
          return Error("missing M_MESH_LOD_GENERATED for submesh " + std::to_string(s));
        RETURN_IF_ERROR(Open(g, "M_MESH_LOD_GENERATED[" + std::to_string(s) + "]"));
        model::LodSubmeshIndices& li = level.submeshes[s];
        bool is_32bit = false;
        RETURN_IF_ERROR(U32(li.index_count, "LOD index count"));
        RETURN_IF_ERROR(Bool(is_32bit, "LOD indexes32Bit"));
        RETURN_IF_ERROR(Indices(li.index_count, is_32bit, li.buffer, "LOD index"));
        RETURN_IF_ERROR(Close());
      }
    }
    RETURN_IF_ERROR(Close());
  }
  return Close();
}

Status Reader::ReadLodGenerated100(model::LodLevel& level, std::size_t level_number) {
  const std::size_t submeshes = asset_.submeshes.size();
  RETURN_IF_ERROR(NeedRecords("LOD submesh", submeshes, 12));
  level.submeshes.resize(submeshes);
  for (model::LodSubmeshIndices& li : level.submeshes) {
    RETURN_IF_ERROR(U32(li.index_count, "LOD index count"));
    RETURN_IF_ERROR(U32(li.index_start, "LOD index start"));
    RETURN_IF_ERROR(U32(li.buffer_ref, "LOD buffer index"));
    if (li.buffer_ref == model::LodSubmeshIndices::kOwnBuffer) {
      bool is_32bit = false;
      std::uint32_t buffer_count = 0;
      RETURN_IF_ERROR(Bool(is_32bit, "LOD indexes32Bit"));
      RETURN_IF_ERROR(U32(buffer_count, "LOD buffer index count"));
      RETURN_IF_ERROR(Indices(buffer_count, is_32bit, li.buffer, "LOD index"));
    } else if (li.buffer_ref < 1 || li.buffer_ref >= level_number) {
      return Error("invalid LOD buffer index " + std::to_string(li.buffer_ref) + " in level " +
                   std::to_string(level_number) + ": must name an earlier level");
    }
  }
  return Status::Ok();
}

Status Reader::ReadEdgeLists(const ChunkHeader& h) {
  RETURN_IF_ERROR(Open(h, "M_EDGE_LISTS"));
  auto& lists = asset_.edge_lists.emplace();
  ChunkHeader c;
  while (PeekHeader(c) && c.id == M_EDGE_LIST_LOD) {
    RETURN_IF_ERROR(Open(c, "M_EDGE_LIST_LOD[" + std::to_string(lists.size()) + "]"));
    model::EdgeListLod& lod = lists.emplace_back();
    RETURN_IF_ERROR(U16(lod.lod_index, "LOD index"));
    RETURN_IF_ERROR(Bool(lod.is_manual, "isManual"));
    if (!lod.is_manual) {
      if (version_->edge_closed_and_ranges) {
        bool closed = false;
        RETURN_IF_ERROR(Bool(closed, "isClosed"));
        lod.is_closed = closed;
      }
      std::uint32_t triangles = 0, groups = 0;
      RETURN_IF_ERROR(U32(triangles, "edge triangle count"));
      RETURN_IF_ERROR(U32(groups, "edge group count"));
      RETURN_IF_ERROR(NeedRecords("edge triangle", triangles, 48));
      lod.triangles.resize(triangles);
      for (model::EdgeTriangle& t : lod.triangles) {
        in_.ReadU32(t.index_set);
        in_.ReadU32(t.vertex_set);
        for (auto& v : t.vert_index) in_.ReadU32(v);
        for (auto& v : t.shared_vert_index) in_.ReadU32(v);
        for (auto& f : t.normal) in_.ReadF32(f);
      }
      RETURN_IF_ERROR(NeedRecords("edge group", groups, kChunkHeaderSize + 8));
      lod.groups.resize(groups);
      for (std::uint32_t g = 0; g < groups; ++g) {
        ChunkHeader gh;
        if (!PeekHeader(gh) || gh.id != M_EDGE_GROUP)
          return Error("missing M_EDGE_GROUP " + std::to_string(g) + " of " +
                       std::to_string(groups));
        RETURN_IF_ERROR(Open(gh, "M_EDGE_GROUP[" + std::to_string(g) + "]"));
        model::EdgeGroup& group = lod.groups[g];
        RETURN_IF_ERROR(U32(group.vertex_set, "vertex set"));
        if (version_->edge_closed_and_ranges) {
          std::uint32_t start = 0, count = 0;
          RETURN_IF_ERROR(U32(start, "triStart"));
          RETURN_IF_ERROR(U32(count, "triCount"));
          group.tri_start = start;
          group.tri_count = count;
        }
        std::uint32_t edges = 0;
        RETURN_IF_ERROR(U32(edges, "edge count"));
        RETURN_IF_ERROR(NeedRecords("edge", edges, 25));
        group.edges.resize(edges);
        for (model::Edge& e : group.edges) {
          for (auto& v : e.tri_index) in_.ReadU32(v);
          for (auto& v : e.vert_index) in_.ReadU32(v);
          for (auto& v : e.shared_vert_index) in_.ReadU32(v);
          in_.ReadBool(e.degenerate);
        }
        RETURN_IF_ERROR(Close());
      }
    }
    RETURN_IF_ERROR(Close());
  }
  return Close();
}

Status Reader::ReadPoses(const ChunkHeader& h) {
  RETURN_IF_ERROR(Open(h, "M_POSES"));
  auto& poses = asset_.poses.emplace();
  ChunkHeader c;
  while (PeekHeader(c) && c.id == M_POSE) {
    RETURN_IF_ERROR(Open(c, "M_POSE[" + std::to_string(poses.size()) + "]"));
    model::Pose& pose = poses.emplace_back();
    RETURN_IF_ERROR(String(pose.name, "pose name"));
    RETURN_IF_ERROR(U16(pose.target, "pose target"));
    bool normals = false;
    if (version_->pose_morph_normals) {
      RETURN_IF_ERROR(Bool(normals, "includesNormals"));
      pose.includes_normals = normals;
    }
    ChunkHeader v;
    while (PeekHeader(v) && v.id == M_POSE_VERTEX) {
      RETURN_IF_ERROR(Open(v, "M_POSE_VERTEX[" + std::to_string(pose.vertices.size()) + "]"));
      model::PoseVertex& pv = pose.vertices.emplace_back();
      RETURN_IF_ERROR(U32(pv.index, "pose vertex index"));
      RETURN_IF_ERROR(F32s(pv.offset, 3, "pose offset"));
      if (normals) RETURN_IF_ERROR(F32s(pv.normal, 3, "pose normal"));
      RETURN_IF_ERROR(Close());
    }
    RETURN_IF_ERROR(Close());
  }
  return Close();
}

Status Reader::ReadAnimations(const ChunkHeader& h) {
  RETURN_IF_ERROR(Open(h, "M_ANIMATIONS"));
  auto& anims = asset_.animations.emplace();
  ChunkHeader c;
  while (PeekHeader(c) && c.id == M_ANIMATION)
    RETURN_IF_ERROR(ReadAnimation(c, anims.emplace_back(), anims.size() - 1));
  return Close();
}

Status Reader::ReadAnimation(const ChunkHeader& h, model::Animation& anim, std::size_t index) {
  RETURN_IF_ERROR(Open(h, "M_ANIMATION[" + std::to_string(index) + "]"));
  RETURN_IF_ERROR(String(anim.name, "animation name"));
  RETURN_IF_ERROR(F32(anim.length, "animation length"));
  ChunkHeader c;
  if (PeekHeader(c) && c.id == M_ANIMATION_BASEINFO) {
    std::size_t start = in_.offset();
    RETURN_IF_ERROR(Open(c, "M_ANIMATION_BASEINFO"));
    model::AnimationBaseInfo& bi = anim.base_info.emplace();
    RETURN_IF_ERROR(String(bi.base_animation, "base animation name"));
    RETURN_IF_ERROR(F32(bi.base_time, "base keyframe time"));
    RETURN_IF_ERROR(Close());
    AddSlack(in_.offset() - start);  // Ogre does not count it in M_ANIMATION's length
  }
  while (PeekHeader(c) && c.id == M_ANIMATION_TRACK)
    RETURN_IF_ERROR(ReadTrack(c, anim.tracks.emplace_back(), anim.tracks.size() - 1));
  return Close();
}

Status Reader::ReadTrack(const ChunkHeader& h, model::AnimationTrack& track, std::size_t index) {
  RETURN_IF_ERROR(Open(h, "M_ANIMATION_TRACK[" + std::to_string(index) + "]"));
  RETURN_IF_ERROR(U16(track.type, "track type"));
  RETURN_IF_ERROR(U16(track.target, "track target"));
  ChunkHeader c;
  while (PeekHeader(c) &&
         (c.id == M_ANIMATION_MORPH_KEYFRAME || c.id == M_ANIMATION_POSE_KEYFRAME)) {
    RETURN_IF_ERROR(
        Open(c, std::string(ChunkName(c.id)) + "[" + std::to_string(track.keyframes.size()) + "]"));
    model::Keyframe& kf = track.keyframes.emplace_back();
    kf.kind = c.id;
    RETURN_IF_ERROR(F32(kf.time, "keyframe time"));
    if (c.id == M_ANIMATION_MORPH_KEYFRAME) {
      bool normals = false;
      if (version_->pose_morph_normals) {
        RETURN_IF_ERROR(Bool(normals, "includesNormals"));
        kf.includes_normals = normals;
        AddSlack(1);  // Ogre 1.8 to 14.2 did not count this byte
      }
      const VertexData* target = asset_.TargetGeometry(track.target);
      if (target == nullptr)
        return Error("morph keyframe: track target " + std::to_string(track.target) +
                     " has no vertex data");
      RETURN_IF_ERROR(FloatArray(std::uint64_t{target->vertex_count} * (normals ? 6 : 3), kf.morph,
                                 "morph keyframe float"));
    } else {
      ChunkHeader r;
      while (PeekHeader(r) && r.id == M_ANIMATION_POSE_REF) {
        RETURN_IF_ERROR(
            Open(r, "M_ANIMATION_POSE_REF[" + std::to_string(kf.pose_refs.size()) + "]"));
        model::PoseRef& ref = kf.pose_refs.emplace_back();
        RETURN_IF_ERROR(U16(ref.pose_index, "pose index"));
        RETURN_IF_ERROR(F32(ref.influence, "influence"));
        RETURN_IF_ERROR(Close());
      }
    }
    RETURN_IF_ERROR(Close());
  }
  return Close();
}

Status Reader::ReadExtremes(const ChunkHeader& h) {
  RETURN_IF_ERROR(Open(h, "M_TABLE_EXTREMES[" + std::to_string(asset_.extremes.size()) + "]"));
  model::Extremes& ex = asset_.extremes.emplace_back();
  RETURN_IF_ERROR(U16(ex.submesh, "submesh index"));
  // The one place where Ogre takes a count from the length.
  if (h.length < 8 || (h.length - 8) % 12 != 0)
    return ErrorAt(
        h.start, "M_TABLE_EXTREMES length " + std::to_string(h.length) + " is not 8 + 12 * points");
  RETURN_IF_ERROR(FloatArray((h.length - 8) / 4, ex.points, "extremes float"));
  return Close();
}

}  // namespace

Result<model::Asset> Read(std::span<const std::uint8_t> bytes, Diagnostics& diag,
                          const ReadOptions& options) {
  Reader reader(bytes, diag, options);
  return reader.Run();
}

int Probe(std::span<const std::uint8_t> head) {
  if (head.size() < 2) return 0;
  if (!((head[0] == 0x00 && head[1] == 0x10) || (head[0] == 0x10 && head[1] == 0x00))) return 0;
  std::string_view rest(reinterpret_cast<const char*>(head.data() + 2), head.size() - 2);
  std::size_t nl = rest.find('\n');
  if (nl == std::string_view::npos) return rest.starts_with("[MeshSerializer_v") ? 50 : 0;
  std::string_view header = rest.substr(0, nl);
  if (!header.empty() && header.back() == '\r') header.remove_suffix(1);
  if (FindVersionByHeader(header)) return 100;
  return header.starts_with("[MeshSerializer_v") ? 50 : 0;
}

}  // namespace meshpress::formats::ogre_binary
