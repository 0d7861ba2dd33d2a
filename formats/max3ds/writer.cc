// SPDX-License-Identifier: GPL-3.0-or-later
// .3ds writer following 3ds-format.md 10.2 (the layout 3ds Max writes): materials before the
// objects, world-space Z-up vertices with an identity MESH_MATRIX, one material group per
// material, one smoothing mask per face, and a keyframer whose nodes have identity tracks.
// Lengths are back-patched. Every kind of loss is one warning.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <set>
#include <string>
#include <unordered_map>

#include "formats/max3ds/chunk_ids.h"
#include "formats/max3ds/max3ds.h"
#include "formats/max3ds/smoothing.h"
#include "src/base/byte_io.h"
#include "src/model/faces.h"
#include "src/model/vertex_format.h"

namespace meshpress::formats::max3ds {
namespace {

using model::Asset;

constexpr std::size_t kMaxCount = 0xFFFF;           // vertices, faces per object (u16 counts)
constexpr std::size_t kObjectNameLimit = 10;        // 3D Studio convention (3ds-format.md 9)
constexpr std::size_t kMaterialNameLimit = 16;      // 3D Studio convention
constexpr std::size_t kTextureNameLimit = 63;       // lib3ds rejects files with 64+ byte names
constexpr std::size_t kTextureNameConvention = 12;  // 8.3
constexpr double kNormalWarnDegrees = 5.0;

Status Processing(std::string message) { return {ErrorCode::kProcessing, std::move(message)}; }

// A triangle ready to be placed in an object: positions in the file's axes, welded vertex
// indices, and what the face carries.
struct Tri {
  std::uint32_t v[3];    // welded vertices of the object
  Vec3f normal[3] = {};  // corner normals in the file's axes (valid if has_normals)
  bool has_normals = false;
  std::uint32_t material = 0;  // index into the written material list
  std::optional<std::uint32_t> mask;
  std::uint16_t flags = 0x0007;
};

struct ObjectBuild {
  std::string name;
  std::vector<Vec3f> positions;  // welded
  std::vector<std::array<float, 2>> uvs;
  bool has_uvs = false;
  std::vector<Tri> tris;
  // (position, uv) bits -> vertex
  struct KeyHash {
    std::size_t operator()(const std::array<std::uint32_t, 5>& k) const {
      std::size_t h = 0;
      for (std::uint32_t x : k) h = (h ^ x) * 0x100000001B3ull;
      return h;
    }
  };
  std::unordered_map<std::array<std::uint32_t, 5>, std::uint32_t, KeyHash> weld;
};

struct WrittenMaterial {
  std::string name;  // as written
  const model::EmbeddedMaterial* def = nullptr;
};

// Names cut to a limit and unique, compared as assimp does (case-insensitive).
class UniqueNames {
 public:
  // `wanted` cut at a zero byte and to `limit`, with "_k" replacing its end if taken.
  std::string Take(const std::string& wanted, std::size_t limit, const std::string& fallback) {
    std::string base = wanted.substr(0, wanted.find('\0'));
    if (base.empty()) base = fallback;
    std::string name = base.substr(0, limit);
    for (int k = 1; used_.count(Lower(name)); ++k) {
      const std::string suffix = "_" + std::to_string(k);
      name = base.substr(0, limit > suffix.size() ? limit - suffix.size() : 0) + suffix;
    }
    used_.insert(Lower(name));
    return name;
  }

 private:
  static std::string Lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
  }
  std::set<std::string> used_;
};

class Writer {
 public:
  Writer(const Asset& a, const WriteOptions& o, Diagnostics& d) : a_(a), options_(o), diag_(d) {}
  Result<std::vector<std::uint8_t>> Run();

 private:
  // --- chunks ---
  void Begin(std::uint16_t id) { out_.BeginChunk(id); }
  // A chunk over 4 GiB cannot be stored; Run fails at the end instead of writing a wrong
  // length.
  void End() {
    std::uint16_t id = 0;
    if (!out_.EndChunk(id)) too_large_ = true;
  }
  void CStr(const std::string& s) {
    out_.Text(s);
    out_.U8(0);
  }
  void Vec(const Vec3f& v) {
    for (float x : v) out_.F32(x);
  }

  void WarnUnsupported();
  void CollectMaterials();
  Status CollectObjects();
  void AddSubmesh(const model::SubMesh& sm, std::size_t index, ObjectBuild& obj);
  void WriteMaterial(const WrittenMaterial& m);
  void WriteColour(std::uint16_t id, const std::optional<std::array<Float32, 3>>& c,
                   std::uint8_t fallback);
  void WriteObject(ObjectBuild& obj);
  void WritePart(const ObjectBuild& obj, const std::string& name, std::size_t begin,
                 std::size_t end, const std::vector<std::uint32_t>& masks);
  void WriteKeyframer();

  const Asset& a_;
  WriteOptions options_;
  Diagnostics& diag_;
  ByteSink out_;
  bool too_large_ = false;
  std::vector<WrittenMaterial> materials_;
  std::map<std::string, std::uint32_t> material_index_;  // source name -> written
  UniqueNames object_names_;
  std::vector<ObjectBuild> objects_;
  std::vector<std::string> part_names_;  // every written object, for the keyframer
  // Counters for the warnings given at the end.
  std::size_t renamed_objects_ = 0, renamed_materials_ = 0, long_textures_ = 0, cut_textures_ = 0,
              bad_triangles_ = 0, strips_ = 0, skipped_submeshes_ = 0, split_objects_ = 0,
              normal_mismatches_ = 0, corners_checked_ = 0, bit_conflicts_ = 0,
              colours_rounded_ = 0, positions_rounded_ = 0, submeshes_without_normals_ = 0,
              stored_masks_dropped_ = 0;
  std::size_t normal_breaks_ = 0;
  double max_deviation_ = 0;
  std::string first_rename_;
};

void Writer::WarnUnsupported() {
  bool bones = !a_.shared_bone_assignments.empty();
  bool aliases = false;
  for (const model::SubMesh& sm : a_.submeshes) {
    bones = bones || !sm.bone_assignments.empty();
    aliases = aliases || !sm.texture_aliases.empty();
  }
  if (bones) diag_.Warn("bone_assignments", "bone assignments not stored: .3ds has no skinning");
  if (a_.skeleton) diag_.Warn("skeleton", "skeleton link '" + *a_.skeleton + "' not stored");
  if (a_.poses && !a_.poses->empty()) diag_.Warn("poses", "poses not stored");
  if (a_.animations && !a_.animations->empty())
    diag_.Warn("animations", "vertex animations not stored");
  if (a_.lod) diag_.Warn("lod", "LOD levels not stored");
  if (a_.edge_lists) diag_.Warn("edge_lists", "edge lists not stored");
  if (!a_.extremes.empty()) diag_.Warn("extremes", "extremes tables not stored");
  if (!a_.opaque_chunks.empty()) diag_.Warn("unknown_chunks", "unknown Ogre chunks not stored");
  if (aliases) diag_.Warn("texture_aliases", "texture aliases not stored");
  // Vertex attributes beyond position, normal and the first UV set.
  std::set<std::string> lost;
  auto scan = [&](const model::VertexData& vd) {
    for (const model::VertexElement& e : vd.elements) {
      if (e.semantic == model::kPosition && e.index == 0) continue;
      if (e.semantic == model::kNormal && e.index == 0) continue;
      if (e.semantic == model::kTexCoord && e.index == 0) continue;
      if (e.semantic == model::kTexCoord) {
        lost.insert("uv_sets");
      } else if (e.semantic == model::kDiffuse || e.semantic == model::kSpecular) {
        lost.insert("colours");
      } else if (e.semantic == model::kTangent || e.semantic == model::kBinormal) {
        lost.insert("tangents");
      } else if (e.semantic == model::kBlendWeights || e.semantic == model::kBlendIndices) {
        lost.insert("blend_weights");
      } else {
        lost.insert("vertex_elements");
      }
    }
  };
  if (a_.shared_geometry) scan(*a_.shared_geometry);
  for (const model::SubMesh& sm : a_.submeshes)
    if (sm.geometry) scan(*sm.geometry);
  static const std::map<std::string, std::string> kText = {
      {"uv_sets", "texture coordinate sets after the first not stored: .3ds has one"},
      {"colours", "vertex colours not stored"},
      {"tangents", "tangents and binormals not stored (readers recompute them)"},
      {"blend_weights", "blend weights and indices not stored"},
      {"vertex_elements", "vertex elements of unknown semantics not stored"},
  };
  for (const std::string& part : lost) diag_.Warn(part, kText.at(part));
}

void Writer::CollectMaterials() {
  UniqueNames names;
  auto add = [&](const std::string& source, const model::EmbeddedMaterial* def) {
    WrittenMaterial m;
    m.name = names.Take(source, kMaterialNameLimit, "Material");
    if (m.name != source) {
      ++renamed_materials_;
      if (first_rename_.empty()) first_rename_ = "'" + source + "' -> '" + m.name + "'";
    }
    m.def = def;
    material_index_.try_emplace(source, static_cast<std::uint32_t>(materials_.size()));
    materials_.push_back(m);
  };
  for (const model::EmbeddedMaterial& m : a_.materials) add(m.name, &m);
  for (const model::SubMesh& sm : a_.submeshes)
    if (!material_index_.count(sm.material)) add(sm.material, nullptr);
}

// The name of submesh `index` in the name table, if any.
const std::string* SubmeshName(const Asset& a, std::size_t index) {
  if (!a.submesh_names) return nullptr;
  for (const model::SubMeshName& n : *a.submesh_names)
    if (n.index == index) return &n.name;
  return nullptr;
}

void Writer::AddSubmesh(const model::SubMesh& sm, std::size_t index, ObjectBuild& obj) {
  const model::VertexData* vd = a_.GeometryOf(sm);
  const model::VertexElement* pos = vd ? vd->FindElement(model::kPosition) : nullptr;
  const std::uint16_t op = sm.operation_or_default();
  if (pos == nullptr || vd->FindBuffer(pos->source) == nullptr || !model::IsTriangleOperation(op)) {
    ++skipped_submeshes_;
    diag_.Warn("submeshes", "submesh " + std::to_string(index) + " skipped: " +
                                (pos == nullptr ? std::string("it has no positions")
                                                : model::OperationName(op) +
                                                      " cannot be stored (.3ds holds triangles)"));
    return;
  }
  if (op != model::kTriangleList) ++strips_;
  const model::VertexElement* nrm = vd->FindElement(model::kNormal);
  if (nrm != nullptr && vd->FindBuffer(nrm->source) == nullptr) nrm = nullptr;
  const model::VertexElement* tex = vd->FindElement(model::kTexCoord, 0);
  if (tex != nullptr && vd->FindBuffer(tex->source) == nullptr) tex = nullptr;
  if (nrm == nullptr) ++submeshes_without_normals_;
  if (tex != nullptr) obj.has_uvs = true;

  // Triangles of the submesh as vertex numbers of `vd`. A strip's stitching faces (two equal
  // indices) only join its runs for the GPU; .3ds stores faces, so they are not written. (A
  // list's or a fan's face with two equal indices is a face of the file, and is written.)
  std::vector<std::array<std::uint32_t, 3>> tris = model::Faces(sm, a_);
  if (op == model::kTriangleStrip)
    std::erase_if(tris, [](const std::array<std::uint32_t, 3>& t) {
      return t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
    });
  const bool stored_masks = op == model::kTriangleList && sm.smoothing_groups.size() == tris.size();
  const bool stored_flags = op == model::kTriangleList && sm.face_flags.size() == tris.size();
  const std::uint32_t material = material_index_.at(sm.material);
  const bool rotate = options_.axis_conversion;

  // Welded vertex of vd's vertex v.
  std::unordered_map<std::uint32_t, std::uint32_t> local;
  auto vertex = [&](std::uint32_t v) -> std::uint32_t {
    auto found = local.find(v);
    if (found != local.end()) return found->second;
    std::array<double, 4> p = model::DecodeElement(pos->type, vd->ElementBytes(*pos, v));
    Vec3f q{static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2])};
    for (int k = 0; k < 3; ++k)
      if (static_cast<double>(q[k]) != p[k] && !std::isnan(p[k])) ++positions_rounded_;
    if (rotate) q = {q[0], -q[2], q[1]};  // Ogre Y-up -> 3DS Z-up
    std::array<float, 2> uv{0, 0};
    if (tex != nullptr) {
      std::array<double, 4> t = model::DecodeElement(tex->type, vd->ElementBytes(*tex, v));
      uv = {static_cast<float>(t[0]), static_cast<float>(t[1])};
      if (rotate) uv[1] = static_cast<float>(1.0 - double{uv[1]});
    }
    const std::array<std::uint32_t, 5> key = {Float32(q[0]).bits(), Float32(q[1]).bits(),
                                              Float32(q[2]).bits(), Float32(uv[0]).bits(),
                                              Float32(uv[1]).bits()};
    auto [it, inserted] =
        obj.weld.try_emplace(key, static_cast<std::uint32_t>(obj.positions.size()));
    if (inserted) {
      obj.positions.push_back(q);
      obj.uvs.push_back(uv);
    }
    local.emplace(v, it->second);
    return it->second;
  };

  for (std::size_t t = 0; t < tris.size(); ++t) {
    const auto& tri = tris[t];
    if (tri[0] >= vd->vertex_count || tri[1] >= vd->vertex_count || tri[2] >= vd->vertex_count) {
      ++bad_triangles_;
      continue;
    }
    Tri out;
    out.material = material;
    if (stored_masks) out.mask = sm.smoothing_groups[t];
    if (stored_flags) out.flags = sm.face_flags[t];
    for (int c = 0; c < 3; ++c) {
      out.v[c] = vertex(tri[c]);
      if (nrm != nullptr) {
        std::array<double, 4> d = model::DecodeElement(nrm->type, vd->ElementBytes(*nrm, tri[c]));
        Vec3f nn{static_cast<float>(d[0]), static_cast<float>(d[1]), static_cast<float>(d[2])};
        out.normal[c] = rotate ? Vec3f{nn[0], -nn[2], nn[1]} : nn;
      }
    }
    out.has_normals = nrm != nullptr;
    obj.tris.push_back(out);
  }
}

Status Writer::CollectObjects() {
  // One object per run of consecutive submeshes with the same name (how the reader splits an
  // object by material), else one per submesh.
  const std::string* current = nullptr;
  for (std::size_t i = 0; i < a_.submeshes.size(); ++i) {
    const std::string* name = SubmeshName(a_, i);
    if (objects_.empty() || name == nullptr || current == nullptr || *name != *current) {
      objects_.emplace_back();
      objects_.back().name = name ? *name : "Object" + std::to_string(objects_.size() - 1);
    }
    current = name;
    AddSubmesh(a_.submeshes[i], i, objects_.back());
  }
  std::erase_if(objects_, [](const ObjectBuild& o) { return o.tris.empty(); });
  if (objects_.empty())
    return Processing("nothing to write: the asset has no triangles (a .3ds file needs one)");
  return Status::Ok();
}

void Writer::WriteColour(std::uint16_t id, const std::optional<std::array<Float32, 3>>& c,
                         std::uint8_t fallback) {
  std::uint8_t rgb[3] = {fallback, fallback, fallback};
  if (c) {
    for (int k = 0; k < 3; ++k) {
      const float x = (*c)[k];
      const float clamped = x >= 0.0f ? (x <= 1.0f ? x : 1.0f) : 0.0f;  // NaN -> 0
      rgb[k] = static_cast<std::uint8_t>(std::lround(clamped * 255.0f));
      if (!(Float32(static_cast<float>(rgb[k]) / 255.0f) == Float32(x))) ++colours_rounded_;
    }
  }
  Begin(id);
  for (std::uint16_t chunk : {COLOR_24, LIN_COLOR_24}) {
    Begin(chunk);
    for (std::uint8_t b : rgb) out_.U8(b);
    End();
  }
  End();
}

void Writer::WriteMaterial(const WrittenMaterial& m) {
  static const model::EmbeddedMaterial kNone;
  const model::EmbeddedMaterial& def = m.def ? *m.def : kNone;
  Begin(MAT_ENTRY);
  Begin(MAT_NAME);
  CStr(m.name);
  End();
  WriteColour(MAT_AMBIENT, def.ambient, 150);  // 3ds Max's defaults
  WriteColour(MAT_DIFFUSE, def.diffuse, 150);
  WriteColour(MAT_SPECULAR, def.specular, 229);
  for (std::uint16_t pct : {MAT_SHININESS, MAT_SHIN2PCT, MAT_TRANSPARENCY}) {
    Begin(pct);
    Begin(INT_PERCENTAGE);
    out_.U16(0);
    End();
    End();
  }
  Begin(MAT_SHADING);
  out_.U16(3);  // Phong
  End();
  if (def.texture && !def.texture->empty()) {
    std::string tex = def.texture->substr(0, def.texture->find('\0'));
    if (tex.size() > kTextureNameLimit) {
      tex.resize(kTextureNameLimit);
      ++cut_textures_;
    } else if (tex.size() > kTextureNameConvention) {
      ++long_textures_;
    }
    Begin(MAT_TEXMAP);
    Begin(INT_PERCENTAGE);
    out_.U16(100);
    End();
    Begin(MAT_MAPNAME);
    CStr(tex);
    End();
    Begin(MAT_MAP_TILING);
    out_.U16(0);
    End();
    End();
  }
  End();
}

void Writer::WriteObject(ObjectBuild& obj) {
  // Smoothing masks for the whole object: as stored when every face has one, else derived
  // from the normals (faces without normals count as flat).
  std::vector<std::uint32_t> masks(obj.tris.size(), 0);
  bool all_stored = true;
  std::size_t stored = 0;
  for (const Tri& t : obj.tris) {
    all_stored = all_stored && t.mask.has_value();
    stored += t.mask.has_value();
  }
  std::vector<Face> faces(obj.tris.size());
  for (std::size_t i = 0; i < obj.tris.size(); ++i)
    faces[i] = {obj.tris[i].v[0], obj.tris[i].v[1], obj.tris[i].v[2]};
  if (all_stored) {
    for (std::size_t i = 0; i < obj.tris.size(); ++i) masks[i] = *obj.tris[i].mask;
  } else {
    stored_masks_dropped_ += stored;
    std::vector<Vec3f> normals(obj.tris.size() * 3);
    const std::vector<Vec3f> flat =
        CornerNormals(obj.positions, faces, std::vector<std::uint32_t>(faces.size(), 0));
    for (std::size_t i = 0; i < obj.tris.size(); ++i)
      for (int c = 0; c < 3; ++c)
        normals[i * 3 + c] = obj.tris[i].has_normals ? obj.tris[i].normal[c] : flat[i * 3 + c];
    DerivedSmoothing d = DeriveSmoothingGroups(obj.positions, faces, normals);
    masks = std::move(d.masks);
    bit_conflicts_ += d.bit_conflicts;
  }

  // Parts of at most 65,535 vertices and faces, in face order.
  std::size_t begin = 0;
  std::size_t part = 0;
  std::vector<char> seen(obj.positions.size(), 0);
  std::vector<std::uint32_t> touched;
  std::size_t vertices = 0;
  auto flush = [&](std::size_t end) {
    std::string wanted = obj.name;
    if (part > 0 || end < obj.tris.size()) {  // a split object: "name_k"
      const std::string suffix = "_" + std::to_string(part);
      wanted = obj.name.substr(0, kObjectNameLimit - suffix.size()) + suffix;
    }
    std::string name = object_names_.Take(wanted, kObjectNameLimit, "Object");
    if (name != obj.name && part == 0 && end == obj.tris.size()) {
      ++renamed_objects_;
      if (first_rename_.empty()) first_rename_ = "'" + obj.name + "' -> '" + name + "'";
    }
    WritePart(obj, name, begin, end, masks);
    part_names_.push_back(name);
    for (std::uint32_t v : touched) seen[v] = 0;
    touched.clear();
    vertices = 0;
    begin = end;
    ++part;
  };
  for (std::size_t i = 0; i < obj.tris.size(); ++i) {
    std::size_t added = 0;
    for (int c = 0; c < 3; ++c) {
      const std::uint32_t v = obj.tris[i].v[c];
      bool repeat = false;
      for (int k = 0; k < c; ++k) repeat = repeat || obj.tris[i].v[k] == v;
      added += !seen[v] && !repeat;
    }
    if (vertices + added > kMaxCount || i - begin + 1 > kMaxCount) {
      if (part == 0) ++split_objects_;
      flush(i);
    }
    for (int c = 0; c < 3; ++c) {
      const std::uint32_t v = obj.tris[i].v[c];
      if (!seen[v]) {
        seen[v] = 1;
        touched.push_back(v);
        ++vertices;
      }
    }
  }
  flush(obj.tris.size());
}

void Writer::WritePart(const ObjectBuild& obj, const std::string& name, std::size_t begin,
                       std::size_t end, const std::vector<std::uint32_t>& masks) {
  // Local vertex numbers in order of first use.
  std::unordered_map<std::uint32_t, std::uint16_t> local;
  std::vector<std::uint32_t> order;
  std::vector<Face> faces;
  for (std::size_t i = begin; i < end; ++i) {
    Face f;
    for (int c = 0; c < 3; ++c) {
      auto [it, inserted] =
          local.try_emplace(obj.tris[i].v[c], static_cast<std::uint16_t>(order.size()));
      if (inserted) order.push_back(obj.tris[i].v[c]);
      f[c] = it->second;
    }
    faces.push_back(f);
  }
  std::vector<Vec3f> positions(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) positions[k] = obj.positions[order[k]];

  // What a reader will compute from the masks, against the normals we were given.
  const std::vector<std::uint32_t> part_masks(masks.begin() + static_cast<std::ptrdiff_t>(begin),
                                              masks.begin() + static_cast<std::ptrdiff_t>(end));
  const std::vector<Vec3f> computed = CornerNormals(positions, faces, part_masks);
  for (std::size_t i = begin; i < end; ++i) {
    if (!obj.tris[i].has_normals) continue;
    for (int c = 0; c < 3; ++c) {
      ++corners_checked_;
      const Vec3f& want = obj.tris[i].normal[c];
      const Vec3f& got = computed[(i - begin) * 3 + c];
      if (SameDirection(got, want)) continue;
      ++normal_mismatches_;
      const double lw = std::sqrt(double{want[0]} * want[0] + double{want[1]} * want[1] +
                                  double{want[2]} * want[2]);
      double cosine =
          lw > 0
              ? (double{got[0]} * want[0] + double{got[1]} * want[1] + double{got[2]} * want[2]) /
                    lw
              : -1.0;
      if (!(cosine >= -1.0)) cosine = -1.0;  // NaN normals count as opposite
      const double degrees = std::acos(std::min(1.0, cosine)) * 180.0 / 3.14159265358979323846;
      max_deviation_ = std::max(max_deviation_, degrees);
      if (degrees > kNormalWarnDegrees) ++normal_breaks_;
    }
  }

  Begin(NAMED_OBJECT);
  CStr(name);
  Begin(N_TRI_OBJECT);
  Begin(POINT_ARRAY);
  out_.U16(static_cast<std::uint16_t>(positions.size()));
  for (const Vec3f& p : positions) Vec(p);
  End();
  if (obj.has_uvs) {
    Begin(TEX_VERTS);
    out_.U16(static_cast<std::uint16_t>(order.size()));
    for (std::uint32_t v : order)
      for (float x : obj.uvs[v]) out_.F32(x);
    End();
  }
  Begin(MESH_MATRIX);
  for (float x : {1.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f})
    out_.F32(x);
  End();
  Begin(FACE_ARRAY);
  out_.U16(static_cast<std::uint16_t>(faces.size()));
  for (std::size_t i = begin; i < end; ++i) {
    for (std::uint32_t v : faces[i - begin]) out_.U16(static_cast<std::uint16_t>(v));
    out_.U16(obj.tris[i].flags);
  }
  // One group per material, in order of first use; every face in exactly one.
  std::vector<std::uint32_t> used;
  for (std::size_t i = begin; i < end; ++i)
    if (std::find(used.begin(), used.end(), obj.tris[i].material) == used.end())
      used.push_back(obj.tris[i].material);
  for (std::uint32_t m : used) {
    Begin(MSH_MAT_GROUP);
    CStr(materials_[m].name);
    std::size_t count = 0;
    for (std::size_t i = begin; i < end; ++i) count += obj.tris[i].material == m;
    out_.U16(static_cast<std::uint16_t>(count));
    for (std::size_t i = begin; i < end; ++i)
      if (obj.tris[i].material == m) out_.U16(static_cast<std::uint16_t>(i - begin));
    End();
  }
  Begin(SMOOTH_GROUP);
  for (std::uint32_t m : part_masks) out_.U32(m);
  End();
  End();  // FACE_ARRAY
  End();  // N_TRI_OBJECT
  End();  // NAMED_OBJECT
}

void Writer::WriteKeyframer() {
  Begin(KFDATA);
  Begin(KFHDR);
  out_.U16(5);
  CStr("MAXSCENE");
  out_.U32(100);
  End();
  Begin(KFSEG);
  out_.U32(0);
  out_.U32(100);
  End();
  Begin(KFCURTIME);
  out_.U32(0);
  End();
  // One node per object with identity tracks (3ds-format.md 7: with identity MESH_MATRIX
  // this places the world-space vertices where they are in every reader).
  auto track_header = [&] {
    out_.U16(0);  // flags
    out_.U32(0);
    out_.U32(0);
    out_.U32(1);  // one key
    out_.U32(0);  // frame 0
    out_.U16(0);  // no spline parameters
  };
  for (std::size_t i = 0; i < part_names_.size(); ++i) {
    Begin(OBJECT_NODE_TAG);
    Begin(NODE_ID);
    out_.U16(static_cast<std::uint16_t>(i));
    End();
    Begin(NODE_HDR);
    CStr(part_names_[i]);
    out_.U16(0x4000);
    out_.U16(0);
    out_.U16(0xFFFF);  // root
    End();
    Begin(PIVOT);
    Vec({0, 0, 0});
    End();
    Begin(POS_TRACK_TAG);
    track_header();
    Vec({0, 0, 0});
    End();
    Begin(ROT_TRACK_TAG);
    track_header();
    out_.F32(0.0f);
    Vec({0, 0, 0});
    End();
    Begin(SCL_TRACK_TAG);
    track_header();
    Vec({1, 1, 1});
    End();
    End();
  }
  End();
}

Result<std::vector<std::uint8_t>> Writer::Run() {
  WarnUnsupported();
  CollectMaterials();
  RETURN_IF_ERROR(CollectObjects());

  Begin(MAIN);
  Begin(M3D_VERSION);
  out_.U32(3);
  End();
  Begin(MDATA);
  Begin(MESH_VERSION);
  out_.U32(3);
  End();
  for (const WrittenMaterial& m : materials_) WriteMaterial(m);
  Begin(MASTER_SCALE);
  out_.F32(1.0f);
  End();
  for (ObjectBuild& obj : objects_) WriteObject(obj);
  End();  // MDATA
  if (part_names_.size() <= 0xFFFF) WriteKeyframer();
  End();  // MAIN
  if (out_.size() > UINT32_MAX) return Processing("the .3ds file would exceed 4 GiB");

  // One warning per kind of loss.
  if (renamed_objects_ || renamed_materials_)
    diag_.Warn("names", std::to_string(renamed_objects_) + " object and " +
                            std::to_string(renamed_materials_) +
                            " material names cut to 10 / 16 characters or made unique (" +
                            first_rename_ + ")");
  if (cut_textures_)
    diag_.Warn("texture_names", std::to_string(cut_textures_) +
                                    " texture file names cut to 63 bytes (lib3ds's limit)");
  if (long_textures_)
    diag_.Note("texture_names", std::to_string(long_textures_) +
                                    " texture file names are longer than 8.3; assimp and lib3ds "
                                    "read them, 3D Studio itself may not");
  if (split_objects_)
    diag_.Note("split_objects", std::to_string(split_objects_) +
                                    " objects split into parts of at most 65,535 vertices and "
                                    "faces (normals are not smoothed across the cuts)");
  if (bad_triangles_)
    diag_.Warn("bad_indices", std::to_string(bad_triangles_) +
                                  " triangles with an index beyond their geometry dropped");
  if (strips_)
    diag_.Note("operation",
               std::to_string(strips_) + " triangle strips or fans written as triangle lists");
  // .3ds stores no normals: readers sum face normals per smoothing group. Small deviations
  // (a smooth Ogre mesh whose normals are not such sums) are a note; normals that end up
  // more than 5 degrees away (a hard edge made smooth or the reverse) are a loss.
  if (normal_mismatches_) {
    char max[32];
    std::snprintf(max, sizeof max, "%.2f", max_deviation_);
    const std::string text = std::to_string(normal_mismatches_) + " of " +
                             std::to_string(corners_checked_) +
                             " corner normals are not what readers compute from the smoothing "
                             "groups (up to " +
                             max + " degrees away";
    if (normal_breaks_)
      diag_.Warn("normals", text + ", " + std::to_string(normal_breaks_) + " beyond 5 degrees)");
    else
      diag_.Note("normals", text + ")");
  }
  if (bit_conflicts_)
    diag_.Warn("smoothing_groups", std::to_string(bit_conflicts_) +
                                       " smoothing groups share a bit with a neighbour: more "
                                       "than 32 groups meet");
  if (stored_masks_dropped_)
    diag_.Note("smoothing_groups", std::to_string(stored_masks_dropped_) +
                                       " stored smoothing masks replaced by masks derived from "
                                       "the normals (their object mixes faces without masks)");
  if (submeshes_without_normals_)
    diag_.Note("normals", std::to_string(submeshes_without_normals_) +
                              " submeshes have no normals: their faces are written flat");
  if (colours_rounded_)
    diag_.Warn("material_colours",
               std::to_string(colours_rounded_) +
                   " material colour components rounded to 8 bits (COLOR_24, 3ds-format.md 4.2)");
  if (positions_rounded_)
    diag_.Warn("positions", std::to_string(positions_rounded_) +
                                " position components rounded to 32-bit floats");
  if (too_large_) return Processing("a .3ds chunk would be larger than 4 GiB");
  return out_.Take();
}

}  // namespace

Result<std::vector<std::uint8_t>> Write(const model::Asset& asset, const WriteOptions& options,
                                        Diagnostics& diag) {
  Writer writer(asset, options, diag);
  return writer.Run();
}

}  // namespace meshpress::formats::max3ds
