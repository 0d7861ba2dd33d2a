// SPDX-License-Identifier: GPL-3.0-or-later
// .3ds reader (3ds-format.md sections 2-8, 11, 12). Chunks are walked level by level inside
// their parent's extent, unknown ones skipped by length; every count is checked against the
// bytes left in its chunk before anything is allocated; the nesting is fixed by the handlers
// (at most six levels), so there is no open-ended recursion. Structural damage is an error
// (or, in salvage mode, cut off with a warning); inconsistent content (bad indices, short
// lists) is dropped with a warning; what the Asset has no place for is skipped with a note.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <string>
#include <unordered_map>

#include "formats/max3ds/chunk_ids.h"
#include "formats/max3ds/max3ds.h"
#include "formats/max3ds/smoothing.h"
#include "src/base/byte_io.h"
#include "src/model/bounds.h"
#include "src/model/vertex_format.h"

namespace meshpress::formats::max3ds {
namespace {

using model::Asset;

// A chunk found while walking a level: [start, end) with the body from start + 6. `end` is
// the declared end, cut to the parent's in salvage mode.
struct Chunk {
  std::uint16_t id = 0;
  std::size_t start = 0;
  std::size_t end = 0;
  std::size_t body() const { return start + kChunkHeaderSize; }
};

struct RawFace {
  std::uint16_t v[3];
  std::uint16_t flags;
};

struct MaterialGroup {
  std::string material;
  std::vector<std::uint16_t> faces;
};

// One N_TRI_OBJECT as read.
struct MeshData {
  std::string name;
  std::string path;  // location of its N_TRI_OBJECT, for messages
  bool have_points = false, have_uvs = false, have_faces = false, have_smoothing = false;
  std::vector<Vec3f> points;
  std::vector<std::array<float, 2>> uvs;
  std::vector<RawFace> faces;
  std::vector<std::uint32_t> smoothing;
  std::vector<MaterialGroup> groups;
  bool has_matrix = false;
  std::array<float, 12> matrix{};
};

// A cursor over a chunk's body that knows absolute offsets.
class Body {
 public:
  Body(std::span<const std::uint8_t> file, const Chunk& c)
      : cur_(file.subspan(c.body(), c.end - c.body())), base_(c.body()) {}
  std::size_t offset() const { return base_ + cur_.offset(); }
  std::size_t remaining() const { return cur_.remaining(); }
  ByteCursor& cur() { return cur_; }

 private:
  ByteCursor cur_;
  std::size_t base_;
};

class Reader {
 public:
  Reader(std::span<const std::uint8_t> bytes, Diagnostics& diag, const ReadOptions& options)
      : file_(bytes), diag_(diag), options_(options) {}

  Result<Asset> Run();

 private:
  // --- locations, damage, notes ---
  std::string Path() const {
    std::string p;
    for (const std::string& s : path_) p += (p.empty() ? "" : "/") + s;
    return p;
  }
  std::string Location(std::size_t offset) const {
    std::string loc = "offset " + HexOffset(offset);
    if (!path_.empty()) loc += ", " + Path();
    return loc;
  }
  // Structural damage: an error, or in salvage mode a warning and Ok (the caller then skips
  // the broken part).
  // `salvaged` says what salvage mode does about it.
  Status Damage(std::size_t at, const std::string& message,
                const std::string& salvaged = "the chunk is skipped") {
    if (!options_.salvage) return InvalidInput(message, Location(at));
    if (++damage_count_ <= 20)
      diag_.Warn("damaged", Location(at) + ": " + message + "; " + salvaged);
    return Status::Ok();
  }
  // A loss of content in a readable file: one warning per message.
  void Loss(const std::string& part, const std::string& message) { diag_.Warn(part, message); }
  // A chunk the Asset has no place for; reported as one note per part at the end.
  void Skipped(const std::string& part, std::uint16_t id) {
    auto& list = skipped_[part];
    for (auto& entry : list)
      if (entry.first == id) {
        ++entry.second;
        return;
      }
    if (list.empty()) skipped_order_.push_back(part);
    list.push_back({id, 1});
  }

  struct Scope {
    Scope(Reader& r, std::string name) : r_(r) { r_.path_.push_back(std::move(name)); }
    ~Scope() { r_.path_.pop_back(); }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;
    Reader& r_;
  };

  // Walks the chunks in [begin, end), calling `handle(chunk)` for each (3ds-format.md 2).
  template <typename Handler>
  Status Children(std::size_t begin, std::size_t end, const char* parent, Handler&& handle);

  // --- primitives on a body ---
  Status Need(Body& b, std::size_t n, const char* what, bool& ok) {
    ok = b.remaining() >= n;
    if (ok) return Status::Ok();
    return Damage(b.offset(), std::string("truncated: ") + what + " needs " + std::to_string(n) +
                                  " bytes, only " + std::to_string(b.remaining()) +
                                  " left in the chunk");
  }
  Status CString(Body& b, std::string& out, const char* what, bool& ok) {
    std::size_t at = b.offset();
    ok = b.cur().ReadTerminated(0, out);
    if (ok) return Status::Ok();
    return Damage(at, std::string(what) + " has no terminating zero byte inside its chunk");
  }
  // How many of `count` elements of `size` bytes to read: all when they fit, else an error
  // (or, in salvage mode, the complete ones).
  Status Count(Body& b, std::uint32_t count, std::size_t size, const char* what,
               std::uint32_t& usable) {
    usable = count;
    const std::uint64_t need = std::uint64_t{count} * size;
    if (need <= b.remaining()) return Status::Ok();
    usable = static_cast<std::uint32_t>(b.remaining() / size);
    return Damage(b.offset(),
                  std::string(what) + " count " + std::to_string(count) + " needs " +
                      std::to_string(need) + " bytes, only " + std::to_string(b.remaining()) +
                      " left in the chunk",
                  "only the " + std::to_string(usable) + " complete ones are read");
  }
  void ExtraBytes(Body& b, const std::string& what) {
    if (b.remaining() == 0) return;
    Skipped("extra_bytes", 0);  // reported as a list of `extra_bytes_`
    extra_bytes_.push_back(what);
  }

  // --- chunks ---
  Status ReadMain(const Chunk& c);
  Status ReadMdata(const Chunk& c);
  Status ReadMaterial(const Chunk& c, std::size_t index);
  Status ReadColour(const Chunk& c, std::optional<std::array<Float32, 3>>& out);
  Status ReadTexMap(const Chunk& c, model::EmbeddedMaterial& m);
  Status ReadNamedObject(const Chunk& c, std::size_t index);
  Status ReadTriObject(const Chunk& c, MeshData& mesh);
  Status ReadFaceArray(const Chunk& c, MeshData& mesh);

  // --- building the Asset ---
  void BuildObject(MeshData& mesh, Asset& asset);
  void ReportSkipped();

  std::span<const std::uint8_t> file_;
  Diagnostics& diag_;
  ReadOptions options_;
  std::vector<std::string> path_;
  std::size_t damage_count_ = 0;
  std::map<std::string, std::vector<std::pair<std::uint16_t, std::size_t>>> skipped_;
  std::vector<std::string> skipped_order_;
  std::vector<std::string> extra_bytes_;
  std::vector<MeshData> meshes_;
  std::vector<model::EmbeddedMaterial> materials_;
  std::string version_;
  std::size_t objects_ = 0, materials_seen_ = 0;
  std::optional<float> master_scale_;
  std::size_t matrices_moved_ = 0, matrices_mirrored_ = 0;
};

template <typename Handler>
Status Reader::Children(std::size_t begin, std::size_t end, const char* parent, Handler&& handle) {
  std::size_t pos = begin;
  while (pos < end) {
    if (end - pos < kChunkHeaderSize) {
      // Too short for a chunk: the level ends here (3ds-format.md 2, step 1).
      Loss("trailing_bytes", Location(pos) + ": " + std::to_string(end - pos) +
                                 " bytes at the end of " + parent +
                                 " are too short for a chunk and were ignored");
      return Status::Ok();
    }
    Chunk c;
    c.start = pos;
    std::uint32_t length = 0;
    c.id = LoadUnsigned<std::uint16_t>(file_.data() + pos, ByteOrder::kLittle);
    length = LoadUnsigned<std::uint32_t>(file_.data() + pos + 2, ByteOrder::kLittle);
    if (length < kChunkHeaderSize) {
      RETURN_IF_ERROR(Damage(pos,
                             ChunkName(c.id) + " stores length " + std::to_string(length) +
                                 ", shorter than its 6-byte header (corrupt file)",
                             std::string("the rest of ") + parent + " is skipped"));
      return Status::Ok();  // salvage: stop this level, it cannot be walked further
    }
    if (length > end - pos) {
      RETURN_IF_ERROR(Damage(pos,
                             ChunkName(c.id) + " stores length " + std::to_string(length) +
                                 " but only " + std::to_string(end - pos) + " bytes are left in " +
                                 parent + " (the file is truncated or corrupt)",
                             std::string("read up to the end of ") + parent));
      c.end = end;  // salvage: cut at the parent's end
    } else {
      c.end = pos + length;
    }
    RETURN_IF_ERROR(handle(c));
    pos = c.end;
  }
  return Status::Ok();
}

Result<Asset> Reader::Run() {
  if (file_.empty())
    return InvalidInput("empty file: a .3ds file starts with a MAIN chunk", "offset 0x0");
  if (file_.size() < kChunkHeaderSize)
    return InvalidInput("file of " + std::to_string(file_.size()) +
                            " bytes is shorter than a chunk header (6 bytes)",
                        "offset 0x0");
  Chunk main;
  main.id = LoadUnsigned<std::uint16_t>(file_.data(), ByteOrder::kLittle);
  std::uint32_t length = LoadUnsigned<std::uint32_t>(file_.data() + 2, ByteOrder::kLittle);
  if (main.id != MAIN) {
    std::string what = main.id == kMaterialLibraryMagic ? " (a 3D Studio material library)"
                       : main.id == kProjectMagic       ? " (a 3D Studio project file)"
                                                        : "";
    return InvalidInput("not a .3ds mesh file: the first chunk is " + ChunkName(main.id) + what +
                            ", not MAIN (0x4D4D)",
                        "offset 0x0");
  }
  if (length < kChunkHeaderSize)
    return InvalidInput("MAIN (0x4D4D) stores length " + std::to_string(length) +
                            ", shorter than its 6-byte header (corrupt file)",
                        "offset 0x0");
  main.end = length;
  if (length > file_.size()) {
    RETURN_IF_ERROR(Damage(0,
                           "truncated: MAIN (0x4D4D) stores length " + std::to_string(length) +
                               " but the file has " + std::to_string(file_.size()) + " bytes",
                           "read up to the end of the file"));
    main.end = file_.size();
  } else if (length < file_.size()) {
    diag_.Note("trailing_bytes", std::to_string(file_.size() - length) +
                                     " bytes after the MAIN chunk (offset " + HexOffset(length) +
                                     ") ignored");
  }
  {
    Scope scope(*this, "MAIN");
    RETURN_IF_ERROR(ReadMain(main));
  }

  Asset asset;
  asset.source.format = "3ds";
  asset.source.version = version_;
  asset.source.byte_order = ByteOrder::kLittle;
  asset.materials = std::move(materials_);
  asset.submesh_names.emplace();
  for (MeshData& mesh : meshes_) BuildObject(mesh, asset);

  // Bounds from the positions, so that an Ogre mesh written from this asset is valid.
  asset.bounds =
      model::ComputeBounds(asset, model::BoundsArithmetic::kDouble).value_or(model::Bounds{});

  if (master_scale_ && *master_scale_ != 1.0f && *master_scale_ != 0.0f)
    Loss("master_scale", "MASTER_SCALE " + std::to_string(*master_scale_) +
                             " not applied: positions are kept as stored");
  if (matrices_moved_ > 0)
    diag_.Note("mesh_matrix",
               std::to_string(matrices_moved_) +
                   " local axis matrices (MESH_MATRIX) not kept: the vertices are stored in world "
                   "space already (3ds-format.md 7), which is what the asset holds" +
                   (matrices_mirrored_ ? "; " + std::to_string(matrices_mirrored_) + " mirrored"
                                       : std::string()));
  if (damage_count_ > 20)
    diag_.Warn("damaged", std::to_string(damage_count_ - 20) + " more damaged places skipped");
  ReportSkipped();
  return asset;
}

void Reader::ReportSkipped() {
  for (const std::string& part : skipped_order_) {
    if (part == "extra_bytes") {
      std::string list;
      for (std::size_t i = 0; i < extra_bytes_.size() && i < 5; ++i)
        list += (i ? ", " : "") + extra_bytes_[i];
      if (extra_bytes_.size() > 5) list += ", ...";
      diag_.Note(part, std::to_string(extra_bytes_.size()) +
                           " chunks have bytes after their data, ignored: " + list);
      continue;
    }
    std::string list;
    for (const auto& [id, n] : skipped_[part])
      list += (list.empty() ? "" : ", ") + ChunkName(id) + (n > 1 ? " x" + std::to_string(n) : "");
    static const std::map<std::string, std::string> kWhy = {
        {"lights", "lights are not part of a mesh"},
        {"cameras", "cameras are not part of a mesh"},
        {"keyframer",
         "the keyframer (hierarchy, pivots, animation) is not read: vertices are in "
         "world space without it"},
        {"scene_settings", "scene settings (background, fog, shadows, viewports, ambient light)"},
        {"material_properties", "material properties the asset has no place for"},
        {"object_flags", "editor flags of objects"},
        {"mesh_extras", "editor data of meshes (point flags, colour, mapping gizmo, box map)"},
        {"unknown_chunks", "chunks this reader does not know, skipped by their length"},
    };
    auto why = kWhy.find(part);
    diag_.Note(part, "skipped " + list + (why != kWhy.end() ? ": " + why->second : ""));
  }
}

Status Reader::ReadMain(const Chunk& c) {
  return Children(c.body(), c.end, "MAIN", [&](const Chunk& ch) -> Status {
    switch (ch.id) {
      case M3D_VERSION: {
        Body b(file_, ch);
        std::uint32_t v = 0;
        if (b.cur().ReadU32(v)) {
          version_ = std::to_string(v);
        } else {
          Scope s(*this, "M3D_VERSION");
          bool ok;
          RETURN_IF_ERROR(Need(b, 4, "the version", ok));
        }
        return Status::Ok();
      }
      case MDATA: {
        Scope s(*this, "MDATA");
        return ReadMdata(ch);
      }
      case KFDATA:
        Skipped("keyframer", ch.id);
        return Status::Ok();
      default:
        Skipped("unknown_chunks", ch.id);
        return Status::Ok();
    }
  });
}

Status Reader::ReadMdata(const Chunk& c) {
  return Children(c.body(), c.end, "MDATA", [&](const Chunk& ch) -> Status {
    switch (ch.id) {
      case MESH_VERSION: {
        // 3 in every known file and what the writer writes; M3D_VERSION is the one kept.
        Body b(file_, ch);
        std::uint32_t v = 0;
        if (!b.cur().ReadU32(v) || v != 3) Skipped("scene_settings", ch.id);
        return Status::Ok();
      }
      case MASTER_SCALE: {
        Body b(file_, ch);
        Float32 v;
        if (b.cur().ReadF32(v)) {
          master_scale_ = v;
          return Status::Ok();
        }
        Scope s(*this, "MASTER_SCALE");
        bool ok;
        return Need(b, 4, "the scale", ok);
      }
      case MAT_ENTRY:
        return ReadMaterial(ch, materials_seen_++);
      case NAMED_OBJECT:
        return ReadNamedObject(ch, objects_++);
      default:
        if ((ch.id >= 0x1100 && ch.id < 0x1600) || (ch.id >= 0x2100 && ch.id < 0x2400) ||
            ch.id == 0x3000 || ch.id == 0x7001)
          Skipped("scene_settings", ch.id);
        else
          Skipped("unknown_chunks", ch.id);
        return Status::Ok();
    }
  });
}

Status Reader::ReadColour(const Chunk& c, std::optional<std::array<Float32, 3>>& out) {
  // Prefer the first gamma (plain) colour, as assimp and 3ds Max files do; the linear
  // variant only when it is the only one (3ds-format.md 4.2).
  std::optional<std::array<Float32, 3>> linear;
  Status walked = Children(c.body(), c.end, "a material colour", [&](const Chunk& ch) -> Status {
    const bool is_float = ch.id == COLOR_F || ch.id == LIN_COLOR_F;
    const bool is_byte = ch.id == COLOR_24 || ch.id == LIN_COLOR_24;
    if (!is_float && !is_byte) {
      Skipped("material_properties", ch.id);
      return Status::Ok();
    }
    Body b(file_, ch);
    Scope s(*this, ChunkName(ch.id).substr(0, ChunkName(ch.id).find(' ')));
    bool ok;
    RETURN_IF_ERROR(Need(b, is_float ? 12 : 3, "the colour", ok));
    if (!ok) return Status::Ok();
    std::array<Float32, 3> rgb;
    for (Float32& x : rgb) {
      if (is_float) {
        b.cur().ReadF32(x);
      } else {
        std::uint8_t u = 0;
        b.cur().ReadU8(u);
        x = static_cast<float>(u) / 255.0f;
      }
    }
    const bool is_linear = ch.id == LIN_COLOR_F || ch.id == LIN_COLOR_24;
    if (is_linear) {
      if (!linear) linear = rgb;
    } else if (!out) {
      out = rgb;
    }
    return Status::Ok();
  });
  if (!walked.ok()) return walked;
  if (!out && linear) out = linear;
  return Status::Ok();
}

Status Reader::ReadTexMap(const Chunk& c, model::EmbeddedMaterial& m) {
  return Children(c.body(), c.end, "MAT_TEXMAP", [&](const Chunk& ch) -> Status {
    if (ch.id != MAT_MAPNAME) {
      Skipped("material_properties", ch.id);
      return Status::Ok();
    }
    Scope s(*this, "MAT_MAPNAME");
    Body b(file_, ch);
    std::string name;
    bool ok;
    RETURN_IF_ERROR(CString(b, name, "the texture file name", ok));
    if (ok) m.texture = name;
    return Status::Ok();
  });
}

Status Reader::ReadMaterial(const Chunk& c, std::size_t index) {
  Scope scope(*this, "MAT_ENTRY[" + std::to_string(index) + "]");
  model::EmbeddedMaterial m;
  bool named = false;
  Status walked = Children(c.body(), c.end, "MAT_ENTRY", [&](const Chunk& ch) -> Status {
    switch (ch.id) {
      case MAT_NAME: {
        Scope s(*this, "MAT_NAME");
        Body b(file_, ch);
        bool ok;
        RETURN_IF_ERROR(CString(b, m.name, "the material name", ok));
        named = ok;
        return Status::Ok();
      }
      case MAT_AMBIENT: {
        Scope s(*this, "MAT_AMBIENT");
        return ReadColour(ch, m.ambient);
      }
      case MAT_DIFFUSE: {
        Scope s(*this, "MAT_DIFFUSE");
        return ReadColour(ch, m.diffuse);
      }
      case MAT_SPECULAR: {
        Scope s(*this, "MAT_SPECULAR");
        return ReadColour(ch, m.specular);
      }
      case MAT_TEXMAP: {
        Scope s(*this, "MAT_TEXMAP");
        return ReadTexMap(ch, m);
      }
      default:
        Skipped("material_properties", ch.id);
        return Status::Ok();
    }
  });
  if (!walked.ok()) return walked;
  if (!named) {
    Loss("materials", Location(c.start) + ": material without a name (MAT_NAME) skipped");
    return Status::Ok();
  }
  materials_.push_back(std::move(m));
  return Status::Ok();
}

Status Reader::ReadNamedObject(const Chunk& c, std::size_t index) {
  Scope scope(*this, "NAMED_OBJECT[" + std::to_string(index) + "]");
  Body b(file_, c);
  std::string name;
  bool ok;
  RETURN_IF_ERROR(CString(b, name, "the object name", ok));
  if (!ok) return Status::Ok();
  return Children(b.offset(), c.end, "NAMED_OBJECT", [&](const Chunk& ch) -> Status {
    switch (ch.id) {
      case N_TRI_OBJECT: {
        Scope s(*this, "N_TRI_OBJECT");
        MeshData mesh;
        mesh.name = name;
        mesh.path = Location(ch.start);
        RETURN_IF_ERROR(ReadTriObject(ch, mesh));
        meshes_.push_back(std::move(mesh));
        return Status::Ok();
      }
      case N_DIRECT_LIGHT:
        Skipped("lights", ch.id);
        return Status::Ok();
      case N_CAMERA:
        Skipped("cameras", ch.id);
        return Status::Ok();
      default:
        Skipped(ch.id >= 0x4010 && ch.id <= 0x4017 ? "object_flags" : "unknown_chunks", ch.id);
        return Status::Ok();
    }
  });
}

Status Reader::ReadTriObject(const Chunk& c, MeshData& mesh) {
  auto duplicate = [&](const Chunk& ch) {
    Loss("duplicate_chunks", Location(ch.start) + ": second " + ChunkName(ch.id) + " of object '" +
                                 mesh.name + "' ignored");
    return Status::Ok();
  };
  return Children(c.body(), c.end, "N_TRI_OBJECT", [&](const Chunk& ch) -> Status {
    switch (ch.id) {
      case POINT_ARRAY: {
        if (mesh.have_points) return duplicate(ch);
        Scope s(*this, "POINT_ARRAY");
        Body b(file_, ch);
        std::uint16_t n = 0;
        bool ok;
        RETURN_IF_ERROR(Need(b, 2, "the vertex count", ok));
        if (!ok) return Status::Ok();
        b.cur().ReadU16(n);
        std::uint32_t usable = 0;
        RETURN_IF_ERROR(Count(b, n, 12, "vertex", usable));
        mesh.have_points = true;
        mesh.points.resize(usable);
        for (Vec3f& p : mesh.points)
          for (float& x : p) {
            Float32 f;
            b.cur().ReadF32(f);
            x = f;
          }
        ExtraBytes(b, "POINT_ARRAY of '" + mesh.name + "'");
        return Status::Ok();
      }
      case TEX_VERTS: {
        if (mesh.have_uvs) return duplicate(ch);
        Scope s(*this, "TEX_VERTS");
        Body b(file_, ch);
        std::uint16_t n = 0;
        bool ok;
        RETURN_IF_ERROR(Need(b, 2, "the texture vertex count", ok));
        if (!ok) return Status::Ok();
        b.cur().ReadU16(n);
        std::uint32_t usable = 0;
        RETURN_IF_ERROR(Count(b, n, 8, "texture vertex", usable));
        mesh.have_uvs = true;
        mesh.uvs.resize(usable);
        for (auto& uv : mesh.uvs)
          for (float& x : uv) {
            Float32 f;
            b.cur().ReadF32(f);
            x = f;
          }
        ExtraBytes(b, "TEX_VERTS of '" + mesh.name + "'");
        return Status::Ok();
      }
      case MESH_MATRIX: {
        if (mesh.has_matrix) return duplicate(ch);
        Scope s(*this, "MESH_MATRIX");
        Body b(file_, ch);
        bool ok;
        RETURN_IF_ERROR(Need(b, 48, "the matrix", ok));
        if (!ok) return Status::Ok();
        mesh.has_matrix = true;
        for (float& x : mesh.matrix) {
          Float32 f;
          b.cur().ReadF32(f);
          x = f;
        }
        ExtraBytes(b, "MESH_MATRIX of '" + mesh.name + "'");
        return Status::Ok();
      }
      case FACE_ARRAY: {
        if (mesh.have_faces) return duplicate(ch);
        Scope s(*this, "FACE_ARRAY");
        return ReadFaceArray(ch, mesh);
      }
      case POINT_FLAG_ARRAY:
      case MESH_COLOR:
      case MESH_TEXTURE_INFO:
        Skipped("mesh_extras", ch.id);
        return Status::Ok();
      default:
        Skipped("unknown_chunks", ch.id);
        return Status::Ok();
    }
  });
}

Status Reader::ReadFaceArray(const Chunk& c, MeshData& mesh) {
  Body b(file_, c);
  std::uint16_t n = 0;
  bool ok;
  RETURN_IF_ERROR(Need(b, 2, "the face count", ok));
  if (!ok) return Status::Ok();
  b.cur().ReadU16(n);
  std::uint32_t usable = 0;
  RETURN_IF_ERROR(Count(b, n, 8, "face", usable));
  mesh.have_faces = true;
  mesh.faces.resize(usable);
  for (RawFace& f : mesh.faces) {
    b.cur().ReadU16(f.v[0]);
    b.cur().ReadU16(f.v[1]);
    b.cur().ReadU16(f.v[2]);
    b.cur().ReadU16(f.flags);
  }
  if (usable < n) return Status::Ok();  // salvage: the children are cut off
  return Children(b.offset(), c.end, "FACE_ARRAY", [&](const Chunk& ch) -> Status {
    switch (ch.id) {
      case MSH_MAT_GROUP: {
        Scope s(*this, "MSH_MAT_GROUP[" + std::to_string(mesh.groups.size()) + "]");
        Body g(file_, ch);
        MaterialGroup group;
        bool ok2;
        RETURN_IF_ERROR(CString(g, group.material, "the material name", ok2));
        if (!ok2) return Status::Ok();
        RETURN_IF_ERROR(Need(g, 2, "the face count", ok2));
        if (!ok2) return Status::Ok();
        std::uint16_t k = 0;
        g.cur().ReadU16(k);
        std::uint32_t k_usable = 0;
        RETURN_IF_ERROR(Count(g, k, 2, "material group face", k_usable));
        group.faces.resize(k_usable);
        for (std::uint16_t& f : group.faces) g.cur().ReadU16(f);
        ExtraBytes(g, "MSH_MAT_GROUP of '" + mesh.name + "'");
        mesh.groups.push_back(std::move(group));
        return Status::Ok();
      }
      case SMOOTH_GROUP: {
        if (mesh.have_smoothing)
          return (Loss("duplicate_chunks",
                       Location(ch.start) + ": second SMOOTH_GROUP of '" + mesh.name + "' ignored"),
                  Status::Ok());
        Body g(file_, ch);
        mesh.have_smoothing = true;
        mesh.smoothing.resize(g.remaining() / 4);
        for (std::uint32_t& m : mesh.smoothing) g.cur().ReadU32(m);
        ExtraBytes(g, "SMOOTH_GROUP of '" + mesh.name + "'");
        return Status::Ok();
      }
      case MSH_BOXMAP:
        Skipped("mesh_extras", ch.id);
        return Status::Ok();
      default:
        Skipped("unknown_chunks", ch.id);
        return Status::Ok();
    }
  });
}

// --- building submeshes -----------------------------------------------------------------------

void PutFloats(std::uint8_t* p, const float* v, int n) {
  for (int i = 0; i < n; ++i) StoreUnsigned(p + 4 * i, Float32(v[i]).bits(), ByteOrder::kLittle);
}

void Reader::BuildObject(MeshData& mesh, Asset& asset) {
  if (options_.objects != nullptr) {
    ObjectInfo info;
    info.name = mesh.name;
    info.points = static_cast<std::uint32_t>(mesh.points.size());
    info.tex_verts = static_cast<std::uint32_t>(mesh.uvs.size());
    info.faces = static_cast<std::uint32_t>(mesh.faces.size());
    info.has_matrix = mesh.has_matrix;
    info.matrix = mesh.matrix;
    options_.objects->push_back(info);
  }
  const std::string who = "object '" + mesh.name + "' (" + mesh.path + ")";
  if (mesh.has_matrix) {
    static constexpr std::array<float, 12> kIdentity = {1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
    if (mesh.matrix != kIdentity) ++matrices_moved_;
    const auto& m = mesh.matrix;
    const double det = double{m[0]} * (double{m[4]} * m[8] - double{m[5]} * m[7]) -
                       double{m[3]} * (double{m[1]} * m[8] - double{m[2]} * m[7]) +
                       double{m[6]} * (double{m[1]} * m[5] - double{m[2]} * m[4]);
    if (det < 0) ++matrices_mirrored_;
  }
  if (mesh.faces.empty()) {
    if (!mesh.points.empty())
      Loss("objects_without_faces",
           who + ": " + std::to_string(mesh.points.size()) + " vertices without faces skipped");
    return;
  }
  if (mesh.points.empty()) {
    Loss("bad_faces",
         who + ": " + std::to_string(mesh.faces.size()) + " faces without vertices dropped");
    return;
  }
  const std::size_t nv = mesh.points.size();
  // Faces with an index out of range are dropped; `kept[i]` is face i's new number.
  std::vector<std::uint32_t> kept(mesh.faces.size(), UINT32_MAX);
  std::vector<Face> faces;
  std::vector<std::uint16_t> flags;
  faces.reserve(mesh.faces.size());
  for (std::size_t i = 0; i < mesh.faces.size(); ++i) {
    const RawFace& f = mesh.faces[i];
    if (f.v[0] >= nv || f.v[1] >= nv || f.v[2] >= nv) continue;
    kept[i] = static_cast<std::uint32_t>(faces.size());
    faces.push_back({f.v[0], f.v[1], f.v[2]});
    flags.push_back(f.flags);
  }
  if (faces.size() < mesh.faces.size())
    Loss("bad_faces", who + ": " + std::to_string(mesh.faces.size() - faces.size()) +
                          " faces with a vertex index beyond its " + std::to_string(nv) +
                          " vertices dropped");
  if (options_.objects != nullptr)
    options_.objects->back().faces_kept = static_cast<std::uint32_t>(faces.size());
  if (faces.empty()) return;

  // Smoothing masks: one per face of the file (3ds-format.md 10.2).
  if (mesh.have_smoothing && mesh.smoothing.size() != mesh.faces.size())
    Loss("smoothing_groups",
         who + ": SMOOTH_GROUP has " + std::to_string(mesh.smoothing.size()) + " entries for " +
             std::to_string(mesh.faces.size()) + " faces; " +
             (mesh.smoothing.size() > mesh.faces.size() ? "the extra ones are ignored"
                                                        : "the faces without one are flat"));
  std::vector<std::uint32_t> masks(faces.size(), 0);
  for (std::size_t i = 0; i < mesh.faces.size() && i < mesh.smoothing.size(); ++i)
    if (kept[i] != UINT32_MAX) masks[kept[i]] = mesh.smoothing[i];

  // UVs: one per vertex.
  const bool has_uv = mesh.have_uvs && !mesh.uvs.empty();
  if (has_uv && mesh.uvs.size() != nv) {
    Loss("uvs", who + ": " + std::to_string(mesh.uvs.size()) + " texture vertices for " +
                    std::to_string(nv) + " vertices; " +
                    (mesh.uvs.size() > nv ? "the extra ones are ignored"
                                          : "the vertices without one get (0, 0)"));
    mesh.uvs.resize(nv, {0.0f, 0.0f});
  }

  // Material of each face: the last group naming it; faces in no group get the default.
  std::vector<std::string> names;  // submesh order: groups in file order, default last
  std::vector<std::uint32_t> material_of(faces.size(), UINT32_MAX);
  std::size_t bad_entries = 0, reassigned = 0;
  for (const MaterialGroup& g : mesh.groups) {
    std::uint32_t slot = 0;
    while (slot < names.size() && names[slot] != g.material) ++slot;
    if (slot == names.size()) names.push_back(g.material);
    for (std::uint16_t f : g.faces) {
      if (f >= mesh.faces.size()) {
        ++bad_entries;
        continue;
      }
      if (kept[f] == UINT32_MAX) continue;
      if (material_of[kept[f]] != UINT32_MAX && material_of[kept[f]] != slot) ++reassigned;
      material_of[kept[f]] = slot;
    }
  }
  if (bad_entries)
    Loss("material_groups", who + ": " + std::to_string(bad_entries) +
                                " material group entries name a face beyond its " +
                                std::to_string(mesh.faces.size()) + " faces and were ignored");
  if (reassigned)
    Loss("material_groups", who + ": " + std::to_string(reassigned) +
                                " faces are in two material groups; the last one is used");
  bool any_default = false;
  for (std::uint32_t& m : material_of)
    if (m == UINT32_MAX) {
      m = static_cast<std::uint32_t>(names.size());
      any_default = true;
    }
  if (any_default) names.push_back(kDefaultMaterial);

  const std::vector<Vec3f> normals = CornerNormals(mesh.points, faces, masks);

  const bool rotate = options_.axis_conversion;
  const std::uint16_t stride = has_uv ? 32 : 24;
  std::vector<std::size_t> faces_of(names.size(), 0);
  for (std::uint32_t m : material_of) ++faces_of[m];
  for (std::uint32_t slot = 0; slot < names.size(); ++slot) {
    if (faces_of[slot] == 0) continue;  // a group whose faces were all dropped
    model::SubMesh sm;
    sm.material = names[slot];
    sm.operation = model::kTriangleList;
    model::VertexData& vd = sm.geometry.emplace();
    vd.elements.push_back({0, model::kFloat3, model::kPosition, 0, 0});
    vd.elements.push_back({0, model::kFloat3, model::kNormal, 12, 0});
    if (has_uv) vd.elements.push_back({0, model::kFloat2, model::kTexCoord, 24, 0});
    model::VertexBuffer& buf = vd.buffers.emplace_back();
    buf.bind_index = 0;
    buf.vertex_size = stride;
    // A vertex per (file vertex, normal): vertices split where smoothing gives different
    // normals, in order of first use.
    struct KeyHash {
      std::size_t operator()(const std::array<std::uint32_t, 4>& k) const {
        std::size_t h = 0;
        for (std::uint32_t x : k) h = h * 0x9E3779B97F4A7C15ull + x;
        return h;
      }
    };
    std::unordered_map<std::array<std::uint32_t, 4>, std::uint32_t, KeyHash> vertex_of;
    for (std::size_t f = 0; f < faces.size(); ++f) {
      if (material_of[f] != slot) continue;
      for (int c = 0; c < 3; ++c) {
        const std::uint32_t v = faces[f][c];
        const Vec3f& n = normals[f * 3 + c];
        std::array<std::uint32_t, 4> key{v, Float32(n[0]).bits(), Float32(n[1]).bits(),
                                         Float32(n[2]).bits()};
        auto [it, inserted] = vertex_of.try_emplace(key, vd.vertex_count);
        if (inserted) {
          const Vec3f& p = mesh.points[v];
          float pos[3] = {p[0], p[1], p[2]};
          float nrm[3] = {n[0], n[1], n[2]};
          if (rotate) {
            pos[1] = p[2], pos[2] = -p[1];
            nrm[1] = n[2], nrm[2] = -n[1];
          }
          const std::size_t at = buf.data.size();
          buf.data.resize(at + stride);
          std::uint8_t* out = buf.data.data() + at;
          PutFloats(out, pos, 3);
          PutFloats(out + 12, nrm, 3);
          if (has_uv) {
            float uv[2] = {mesh.uvs[v][0], mesh.uvs[v][1]};
            if (rotate) uv[1] = static_cast<float>(1.0 - double{uv[1]});
            PutFloats(out + 24, uv, 2);
          }
          ++vd.vertex_count;
        }
        sm.index.indices.push_back(it->second);
      }
      sm.smoothing_groups.push_back(masks[f]);
      sm.face_flags.push_back(flags[f]);
    }
    sm.index.is_32bit = vd.vertex_count > 0xFFFF;
    asset.submesh_names->push_back({static_cast<std::uint16_t>(asset.submeshes.size()), mesh.name});
    asset.submeshes.push_back(std::move(sm));
  }
}

}  // namespace

Result<model::Asset> Read(std::span<const std::uint8_t> bytes, Diagnostics& diag,
                          const ReadOptions& options) {
  Reader reader(bytes, diag, options);
  return reader.Run();
}

int Probe(std::span<const std::uint8_t> head) {
  if (head.size() < 2 || head[0] != 0x4D || head[1] != 0x4D) return 0;
  if (head.size() < kChunkHeaderSize) return 50;
  const std::uint32_t length = LoadUnsigned<std::uint32_t>(head.data() + 2, ByteOrder::kLittle);
  if (length < kChunkHeaderSize) return 50;  // let the reader say what is wrong
  if (head.size() < 2 * kChunkHeaderSize || length < 2 * kChunkHeaderSize) return 50;
  const std::uint16_t first = LoadUnsigned<std::uint16_t>(head.data() + 6, ByteOrder::kLittle);
  return first == M3D_VERSION || first == MDATA || first == KFDATA ? 100 : 50;
}

}  // namespace meshpress::formats::max3ds
