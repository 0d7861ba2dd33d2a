// SPDX-License-Identifier: GPL-3.0-or-later
// Ogre binary .mesh writer for v1.100, v1.8, v1.41, v1.40 and v1.30 in either byte order.
// Lengths are back-patched, so they are always exact. Converting between versions changes
// only what the target cannot hold, and says so (one warning per kind of change).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <string>

#include "formats/ogre_binary/chunk_ids.h"
#include "formats/ogre_binary/internal.h"
#include "formats/ogre_binary/ogre_binary.h"
#include "formats/ogre_binary/versions.h"
#include "src/base/byte_io.h"

namespace meshpress::formats::ogre_binary {
namespace {

using model::Asset;
using model::LodLayout;

Status Inconsistent(std::string message) { return {ErrorCode::kProcessing, std::move(message)}; }

// --- LOD conversion between the three layouts -----------------------------------------------

std::string StrategyForLayout(const std::string& name, LodLayout target) {
  if (target == LodLayout::kV1_8) {
    if (name == "distance_box" || name == "distance_sphere") return "Distance";
    if (name == "pixel_count" || name == "screen_ratio_pixel_count") return "PixelCount";
  } else if (target == LodLayout::kV1_100) {
    if (name == "Distance") return "distance_box";
    if (name == "PixelCount") return "pixel_count";
  }
  return name;
}

// The strategy a reader of `lod`'s layout ends up with (v1.40 readers force distance_sphere).
std::string EffectiveStrategy(const model::Lod& lod) {
  if (lod.layout == LodLayout::kV1_4) return "distance_sphere";
  return StrategyForLayout(lod.strategy.value_or(""), LodLayout::kV1_100);
}

// Indices of level `level` (0-based in lod.levels) and submesh `s`, resolved through buffer
// references; nullptr if a reference is broken.
const model::IndexBuffer* ResolveLodBuffer(const model::Lod& lod, std::size_t level,
                                           std::size_t s) {
  for (int guard = 0; guard < 65536; ++guard) {
    const model::LodSubmeshIndices& li = lod.levels[level].submeshes[s];
    if (li.buffer_ref == model::LodSubmeshIndices::kOwnBuffer) return &li.buffer;
    if (li.buffer_ref < 1 || li.buffer_ref > level) return nullptr;
    level = li.buffer_ref - 1;
    if (s >= lod.levels[level].submeshes.size()) return nullptr;
  }
  return nullptr;
}

Result<std::optional<model::Lod>> ConvertLod(const model::Lod& in, LodLayout target,
                                             Diagnostics& diag) {
  if (in.layout == target) return std::optional<model::Lod>(in);
  model::Lod out;
  out.layout = target;
  out.num_levels = in.num_levels;
  out.levels = in.levels;
  const std::string strategy = EffectiveStrategy(in);
  bool all_manual = true, any_manual = false;
  for (const model::LodLevel& l : in.levels) {
    all_manual = all_manual && l.manual;
    any_manual = any_manual || l.manual;
  }
  if (target != LodLayout::kV1_100 && any_manual && !all_manual) {
    diag.Warn("lod", "LOD dropped: the target version cannot mix manual and generated levels");
    return std::optional<model::Lod>();
  }
  out.manual_flag = target != LodLayout::kV1_100 && !in.levels.empty() && all_manual;

  // Values: v1.40/v1.30 store the squared distance, the others the distance.
  if (target == LodLayout::kV1_4) {
    if (strategy != "distance_box" && strategy != "distance_sphere") {
      diag.Warn("lod", "LOD dropped: the target version can store only distance LOD, not '" +
                           strategy + "'");
      return std::optional<model::Lod>();
    }
    if (strategy != "distance_sphere")
      diag.Warn("lod_strategy", "LOD strategy '" + strategy +
                                    "' becomes distance_sphere: the target version stores none");
  }
  bool values_changed = false;
  for (std::size_t i = 0; i < in.levels.size(); ++i) {
    const float v = in.levels[i].value;
    float converted = v;
    if (target == LodLayout::kV1_4 && in.layout != LodLayout::kV1_4) {
      converted = static_cast<float>(static_cast<double>(v) * v);
      values_changed |= static_cast<float>(std::sqrt(static_cast<double>(converted))) != v;
    } else if (in.layout == LodLayout::kV1_4) {
      converted = static_cast<float>(std::sqrt(static_cast<double>(v)));
      values_changed |= static_cast<float>(static_cast<double>(converted) * converted) != v;
    }
    out.levels[i].value = converted;
  }
  if (values_changed)
    diag.Warn("lod_values",
              "LOD values rounded converting between distance and squared "
              "distance");

  if (target == LodLayout::kV1_4) {
    out.strategy.reset();
  } else {
    out.strategy = StrategyForLayout(strategy, target);
    if (StrategyForLayout(*out.strategy, LodLayout::kV1_100) != strategy)
      diag.Warn("lod_strategy", "LOD strategy '" + strategy + "' is stored as '" + *out.strategy +
                                    "', which reads back as '" +
                                    StrategyForLayout(*out.strategy, LodLayout::kV1_100) + "'");
  }

  // Generated levels: only v1.100 shares buffers and starts inside them.
  if (target != LodLayout::kV1_100) {
    bool expanded = false;
    for (std::size_t i = 0; i < out.levels.size(); ++i) {
      for (std::size_t s = 0; s < out.levels[i].submeshes.size(); ++s) {
        model::LodSubmeshIndices& li = out.levels[i].submeshes[s];
        const model::IndexBuffer* src = ResolveLodBuffer(in, i, s);
        if (src == nullptr) return Inconsistent("broken LOD buffer reference");
        if (li.index_start == 0 && li.buffer_ref == model::LodSubmeshIndices::kOwnBuffer &&
            src->indices.size() == li.index_count)
          continue;
        std::uint64_t end = std::uint64_t{li.index_start} + li.index_count;
        if (end > src->indices.size()) return Inconsistent("LOD index range beyond its buffer");
        model::IndexBuffer plain;
        plain.is_32bit = src->is_32bit;
        plain.indices.assign(src->indices.begin() + li.index_start,
                             src->indices.begin() + static_cast<std::ptrdiff_t>(end));
        li.buffer = std::move(plain);
        li.buffer_ref = model::LodSubmeshIndices::kOwnBuffer;
        li.index_start = 0;
        expanded = true;
      }
    }
    if (expanded)
      diag.Warn("lod_buffers", "shared or offset LOD index buffers written as plain lists");
  }
  return std::optional<model::Lod>(std::move(out));
}

// --- the writer ------------------------------------------------------------------------------

class Writer {
 public:
  Writer(const Asset& asset, const VersionTraits& version, ByteOrder order, Diagnostics& diag)
      : a_(asset), v_(version), out_(order), diag_(diag) {}

  Result<std::vector<std::uint8_t>> Run();

 private:
  void Begin(std::uint16_t id) { out_.BeginChunk(id); }
  Status End() {
    std::uint16_t id = 0;
    if (!out_.EndChunk(id))
      return Inconsistent(std::string(ChunkName(id)) + " is larger than 4 GiB");
    return Status::Ok();
  }
  Status String(const std::string& s, const char* what) {
    if (s.find('\n') != std::string::npos)
      return Inconsistent(std::string(what) + " '" + s + "' contains a line feed");
    if (!s.empty() && s.back() == '\r')
      return Inconsistent(std::string(what) + " ends in a carriage return, which Ogre strips");
    out_.Text(s);
    out_.U8('\n');
    return Status::Ok();
  }
  void Floats(const Float32* f, int n) {
    for (int i = 0; i < n; ++i) out_.F32(f[i]);
  }
  Status Indices(const model::IndexBuffer& ib, const char* what) {
    if (ib.is_32bit) {
      for (std::uint32_t i : ib.indices) out_.U32(i);
      return Status::Ok();
    }
    for (std::uint32_t i : ib.indices) {
      if (i > 0xFFFF)
        return Inconsistent(std::string(what) + " index " + std::to_string(i) +
                            " does not fit the 16-bit index buffer");
      out_.U16(static_cast<std::uint16_t>(i));
    }
    return Status::Ok();
  }

  Status WriteGeometry(const model::VertexData& vd);
  Status WriteSubmesh(const model::SubMesh& sm);
  Status WriteBoneAssignment(std::uint16_t id, const model::BoneAssignment& ba);
  Status WriteLod(const model::Lod& lod);
  Status WriteEdgeLists(const std::vector<model::EdgeListLod>& lists);
  Status WritePoses(const std::vector<model::Pose>& poses);
  Status WriteAnimations(const std::vector<model::Animation>& anims);
  void WriteOpaque(const model::OpaqueChunk& c);

  const Asset& a_;
  const VersionTraits& v_;
  ByteSink out_;
  Diagnostics& diag_;
  bool warned_pose_normals_ = false;
  bool warned_morph_normals_ = false;
};

Result<std::vector<std::uint8_t>> Writer::Run() {
  if (v_.legacy_geometry)
    return Status(ErrorCode::kUnsupported,
                  std::string("writing ") + std::string(v_.header) + " is not supported");
  std::size_t estimate = 1024;
  auto add_geometry = [&](const model::VertexData& vd) {
    for (const model::VertexBuffer& b : vd.buffers) estimate += b.data.size() + 32;
  };
  if (a_.shared_geometry) add_geometry(*a_.shared_geometry);
  for (const model::SubMesh& sm : a_.submeshes) {
    if (sm.geometry) add_geometry(*sm.geometry);
    estimate += sm.index.indices.size() * 4 + sm.bone_assignments.size() * 16;
  }
  out_.Reserve(estimate);

  out_.U16(M_HEADER);
  out_.Text(v_.header);
  out_.U8('\n');
  Begin(M_MESH);
  out_.Bool(a_.skeletally_animated);
  std::map<std::uint16_t, std::size_t> next;
  for (std::uint16_t id : ResolveOrder(a_.child_order, CanonicalMeshOrder(a_))) {
    std::size_t k = next[id]++;
    switch (id) {
      case M_GEOMETRY:
        RETURN_IF_ERROR(WriteGeometry(*a_.shared_geometry));
        break;
      case M_SUBMESH:
        RETURN_IF_ERROR(WriteSubmesh(a_.submeshes[k]));
        break;
      case M_MESH_SKELETON_LINK:
        Begin(M_MESH_SKELETON_LINK);
        RETURN_IF_ERROR(String(*a_.skeleton, "skeleton name"));
        RETURN_IF_ERROR(End());
        break;
      case M_MESH_BONE_ASSIGNMENT:
        RETURN_IF_ERROR(WriteBoneAssignment(id, a_.shared_bone_assignments[k]));
        break;
      case M_MESH_LOD_LEVEL:
        RETURN_IF_ERROR(WriteLod(*a_.lod));
        break;
      case M_MESH_BOUNDS:
        Begin(M_MESH_BOUNDS);
        Floats(a_.bounds->min, 3);
        Floats(a_.bounds->max, 3);
        out_.F32(a_.bounds->radius);
        RETURN_IF_ERROR(End());
        break;
      case M_SUBMESH_NAME_TABLE:
        Begin(M_SUBMESH_NAME_TABLE);
        for (const model::SubMeshName& n : *a_.submesh_names) {
          Begin(M_SUBMESH_NAME_TABLE_ELEMENT);
          out_.U16(n.index);
          RETURN_IF_ERROR(String(n.name, "submesh name"));
          RETURN_IF_ERROR(End());
        }
        RETURN_IF_ERROR(End());
        break;
      case M_EDGE_LISTS:
        RETURN_IF_ERROR(WriteEdgeLists(*a_.edge_lists));
        break;
      case M_POSES:
        RETURN_IF_ERROR(WritePoses(*a_.poses));
        break;
      case M_ANIMATIONS:
        RETURN_IF_ERROR(WriteAnimations(*a_.animations));
        break;
      case M_TABLE_EXTREMES: {
        const model::Extremes& ex = a_.extremes[k];
        if (ex.points.size() % 3 != 0) return Inconsistent("extremes need x y z per point");
        Begin(M_TABLE_EXTREMES);
        out_.U16(ex.submesh);
        Floats(ex.points.data(), static_cast<int>(ex.points.size()));
        RETURN_IF_ERROR(End());
        break;
      }
      case kOpaqueMarker:
        WriteOpaque(a_.opaque_chunks[k]);
        break;
      default:
        break;
    }
  }
  RETURN_IF_ERROR(End());
  if (!a_.trailing_bytes.empty()) {
    out_.Bytes(a_.trailing_bytes);
    if (out_.order() != a_.source.byte_order)
      diag_.Warn("trailing_bytes",
                 "bytes after M_MESH copied unchanged into a file of the "
                 "other byte order");
  }
  return out_.Take();
}

void Writer::WriteOpaque(const model::OpaqueChunk& c) {
  if (out_.order() == a_.source.byte_order || c.bytes.size() < kChunkHeaderSize) {
    out_.Bytes(c.bytes);
    return;
  }
  // The header can be turned round; the unknown body cannot.
  out_.U16(c.id);
  out_.U32(static_cast<std::uint32_t>(c.bytes.size()));
  out_.Bytes(std::span(c.bytes).subspan(kChunkHeaderSize));
  diag_.Warn("unknown_chunks", "unknown chunk " + HexOffset(c.id) +
                                   " copied with its body in the original byte order");
}

Status Writer::WriteBoneAssignment(std::uint16_t id, const model::BoneAssignment& ba) {
  Begin(id);
  out_.U32(ba.vertex);
  out_.U16(ba.bone);
  out_.F32(ba.weight);
  return End();
}

Status Writer::WriteGeometry(const model::VertexData& vd) {
  Begin(M_GEOMETRY);
  out_.U32(vd.vertex_count);
  std::size_t next_buffer = 0;
  // An empty declaration is written only where the file had one (its place is in the order).
  std::vector<std::uint16_t> available = CanonicalGeometryOrder(vd);
  if (vd.elements.empty() && std::find(vd.child_order.begin(), vd.child_order.end(),
                                       M_GEOMETRY_VERTEX_DECLARATION) != vd.child_order.end())
    available.insert(available.begin(), M_GEOMETRY_VERTEX_DECLARATION);
  for (std::uint16_t id : ResolveOrder(vd.child_order, available)) {
    if (id == M_GEOMETRY_VERTEX_DECLARATION) {
      Begin(M_GEOMETRY_VERTEX_DECLARATION);
      for (const model::VertexElement& e : vd.elements) {
        Begin(M_GEOMETRY_VERTEX_ELEMENT);
        out_.U16(e.source);
        out_.U16(e.type);
        out_.U16(e.semantic);
        out_.U16(e.offset);
        out_.U16(e.index);
        RETURN_IF_ERROR(End());
      }
      RETURN_IF_ERROR(End());
      continue;
    }
    const model::VertexBuffer& b = vd.buffers[next_buffer++];
    if (b.data.size() != std::size_t{vd.vertex_count} * b.vertex_size)
      return Inconsistent("vertex buffer " + std::to_string(b.bind_index) + " holds " +
                          std::to_string(b.data.size()) + " bytes, not " +
                          std::to_string(vd.vertex_count) + " x " + std::to_string(b.vertex_size));
    Begin(M_GEOMETRY_VERTEX_BUFFER);
    out_.U16(b.bind_index);
    out_.U16(b.vertex_size);
    Begin(M_GEOMETRY_VERTEX_BUFFER_DATA);
    if (out_.order() == ByteOrder::kLittle) {
      out_.Bytes(b.data);
    } else {
      std::uint8_t* dst = out_.Grow(b.data.size());
      std::memcpy(dst, b.data.data(), b.data.size());
      SwapVertexBytes(vd.elements, b.bind_index, b.vertex_size, {dst, b.data.size()});
    }
    RETURN_IF_ERROR(End());
    RETURN_IF_ERROR(End());
  }
  return End();
}

Status Writer::WriteSubmesh(const model::SubMesh& sm) {
  Begin(M_SUBMESH);
  RETURN_IF_ERROR(String(sm.material, "material name"));
  out_.Bool(sm.use_shared_vertices);
  if (sm.index.indices.size() > std::numeric_limits<std::uint32_t>::max())
    return Inconsistent("more than 2^32 indices in one submesh");
  out_.U32(static_cast<std::uint32_t>(sm.index.indices.size()));
  out_.Bool(sm.index.is_32bit);
  RETURN_IF_ERROR(Indices(sm.index, "submesh"));
  if (sm.use_shared_vertices) {
    if (sm.geometry) return Inconsistent("a submesh using shared vertices has its own geometry");
    if (!a_.shared_geometry)
      return Inconsistent("a submesh uses shared vertices, but there are none");
  } else {
    if (!sm.geometry) return Inconsistent("a submesh has neither own nor shared vertices");
    RETURN_IF_ERROR(WriteGeometry(*sm.geometry));
  }
  std::map<std::uint16_t, std::size_t> next;
  for (std::uint16_t id : ResolveOrder(sm.child_order, CanonicalSubmeshOrder(sm))) {
    std::size_t k = next[id]++;
    if (id == M_SUBMESH_OPERATION) {
      Begin(M_SUBMESH_OPERATION);
      out_.U16(*sm.operation);
      RETURN_IF_ERROR(End());
    } else if (id == M_SUBMESH_BONE_ASSIGNMENT) {
      RETURN_IF_ERROR(WriteBoneAssignment(id, sm.bone_assignments[k]));
    } else if (id == M_SUBMESH_TEXTURE_ALIAS) {
      Begin(M_SUBMESH_TEXTURE_ALIAS);
      RETURN_IF_ERROR(String(sm.texture_aliases[k].alias, "texture alias"));
      RETURN_IF_ERROR(String(sm.texture_aliases[k].texture, "texture name"));
      RETURN_IF_ERROR(End());
    }
  }
  return End();
}

Status Writer::WriteLod(const model::Lod& stored) {
  ASSIGN_OR_RETURN(std::optional<model::Lod> converted, ConvertLod(stored, v_.lod_layout, diag_));
  if (!converted) return Status::Ok();
  const model::Lod& lod = *converted;
  if (lod.levels.size() + 1 != std::max<std::size_t>(lod.num_levels, 1))
    return Inconsistent("LOD level count " + std::to_string(lod.num_levels) + " but " +
                        std::to_string(lod.levels.size()) + " reduced levels");
  Begin(M_MESH_LOD_LEVEL);
  if (lod.layout != LodLayout::kV1_4) RETURN_IF_ERROR(String(*lod.strategy, "LOD strategy"));
  out_.U16(lod.num_levels);
  if (lod.layout != LodLayout::kV1_100) out_.Bool(lod.manual_flag);
  for (const model::LodLevel& level : lod.levels) {
    if (level.manual || lod.layout != LodLayout::kV1_100) {
      if (lod.layout != LodLayout::kV1_100) {
        Begin(M_MESH_LOD_USAGE);
        out_.F32(level.value);
        if (level.manual) Begin(M_MESH_LOD_MANUAL);
      } else {
        Begin(M_MESH_LOD_MANUAL);
        out_.F32(level.value);
      }
      if (level.manual) {
        RETURN_IF_ERROR(String(level.manual_mesh_name, "manual LOD mesh name"));
        RETURN_IF_ERROR(End());
      }
      if (lod.layout != LodLayout::kV1_100) {
        if (!level.manual) {
          if (level.submeshes.size() != a_.submeshes.size())
            return Inconsistent("generated LOD level does not cover every submesh");
          for (const model::LodSubmeshIndices& li : level.submeshes) {
            Begin(M_MESH_LOD_GENERATED);
            out_.U32(static_cast<std::uint32_t>(li.buffer.indices.size()));
            out_.Bool(li.buffer.is_32bit);
            RETURN_IF_ERROR(Indices(li.buffer, "LOD"));
            RETURN_IF_ERROR(End());
          }
        }
        RETURN_IF_ERROR(End());
      }
      continue;
    }
    Begin(M_MESH_LOD_GENERATED);
    out_.F32(level.value);
    if (level.submeshes.size() != a_.submeshes.size())
      return Inconsistent("generated LOD level does not cover every submesh");
    for (const model::LodSubmeshIndices& li : level.submeshes) {
      out_.U32(li.index_count);
      out_.U32(li.index_start);
      out_.U32(li.buffer_ref);
      if (li.buffer_ref == model::LodSubmeshIndices::kOwnBuffer) {
        out_.Bool(li.buffer.is_32bit);
        out_.U32(static_cast<std::uint32_t>(li.buffer.indices.size()));
        RETURN_IF_ERROR(Indices(li.buffer, "LOD"));
      }
    }
    RETURN_IF_ERROR(End());
  }
  return End();
}

Status Writer::WriteEdgeLists(const std::vector<model::EdgeListLod>& lists) {
  bool lost = false;
  Begin(M_EDGE_LISTS);
  for (const model::EdgeListLod& lod : lists) {
    Begin(M_EDGE_LIST_LOD);
    out_.U16(lod.lod_index);
    out_.Bool(lod.is_manual);
    if (!lod.is_manual) {
      const bool derived_closed = DeriveEdgeListClosed(lod);
      if (v_.edge_closed_and_ranges) {
        out_.Bool(lod.is_closed.value_or(derived_closed));
      } else if (lod.is_closed && *lod.is_closed != derived_closed) {
        lost = true;
      }
      out_.U32(static_cast<std::uint32_t>(lod.triangles.size()));
      out_.U32(static_cast<std::uint32_t>(lod.groups.size()));
      for (const model::EdgeTriangle& t : lod.triangles) {
        out_.U32(t.index_set);
        out_.U32(t.vertex_set);
        for (std::uint32_t i : t.vert_index) out_.U32(i);
        for (std::uint32_t i : t.shared_vert_index) out_.U32(i);
        Floats(t.normal, 4);
      }
      for (const model::EdgeGroup& g : lod.groups) {
        Begin(M_EDGE_GROUP);
        out_.U32(g.vertex_set);
        auto [start, count] = DeriveEdgeGroupRange(lod, g.vertex_set);
        if (v_.edge_closed_and_ranges) {
          out_.U32(g.tri_start.value_or(start));
          out_.U32(g.tri_count.value_or(count));
        } else if ((g.tri_start && *g.tri_start != start) ||
                   (g.tri_count && *g.tri_count != count)) {
          lost = true;
        }
        out_.U32(static_cast<std::uint32_t>(g.edges.size()));
        for (const model::Edge& e : g.edges) {
          for (std::uint32_t i : e.tri_index) out_.U32(i);
          for (std::uint32_t i : e.vert_index) out_.U32(i);
          for (std::uint32_t i : e.shared_vert_index) out_.U32(i);
          out_.Bool(e.degenerate);
        }
        RETURN_IF_ERROR(End());
      }
    }
    RETURN_IF_ERROR(End());
  }
  if (lost)
    diag_.Warn("edge_lists", "edge list isClosed/triStart/triCount cannot be stored in " +
                                 std::string(v_.header) +
                                 " and differ from what its readers derive");
  return End();
}

Status Writer::WritePoses(const std::vector<model::Pose>& poses) {
  Begin(M_POSES);
  for (const model::Pose& pose : poses) {
    Begin(M_POSE);
    RETURN_IF_ERROR(String(pose.name, "pose name"));
    out_.U16(pose.target);
    bool normals = pose.includes_normals.value_or(false);
    if (v_.pose_morph_normals) {
      out_.Bool(normals);
    } else if (normals) {
      normals = false;
      if (!warned_pose_normals_)
        diag_.Warn("pose_normals",
                   "pose normals dropped: " + std::string(v_.header) + " cannot store them");
      warned_pose_normals_ = true;
    }
    for (const model::PoseVertex& pv : pose.vertices) {
      Begin(M_POSE_VERTEX);
      out_.U32(pv.index);
      Floats(pv.offset, 3);
      if (normals) Floats(pv.normal, 3);
      RETURN_IF_ERROR(End());
    }
    RETURN_IF_ERROR(End());
  }
  return End();
}

Status Writer::WriteAnimations(const std::vector<model::Animation>& anims) {
  Begin(M_ANIMATIONS);
  for (const model::Animation& anim : anims) {
    Begin(M_ANIMATION);
    RETURN_IF_ERROR(String(anim.name, "animation name"));
    out_.F32(anim.length);
    if (anim.base_info) {
      Begin(M_ANIMATION_BASEINFO);
      RETURN_IF_ERROR(String(anim.base_info->base_animation, "base animation name"));
      out_.F32(anim.base_info->base_time);
      RETURN_IF_ERROR(End());
    }
    for (const model::AnimationTrack& track : anim.tracks) {
      Begin(M_ANIMATION_TRACK);
      out_.U16(track.type);
      out_.U16(track.target);
      const model::VertexData* target = a_.TargetGeometry(track.target);
      for (const model::Keyframe& kf : track.keyframes) {
        Begin(kf.kind);
        out_.F32(kf.time);
        if (kf.kind == model::kMorphKeyframeChunk) {
          bool normals = kf.includes_normals.value_or(false);
          std::size_t per_vertex = normals ? 6 : 3;
          if (target == nullptr || kf.morph.size() != target->vertex_count * per_vertex)
            return Inconsistent("morph keyframe size does not match its target geometry");
          if (v_.pose_morph_normals) {
            out_.Bool(normals);
            Floats(kf.morph.data(), static_cast<int>(kf.morph.size()));
          } else if (normals) {
            if (!warned_morph_normals_)
              diag_.Warn("morph_normals", "morph keyframe normals dropped: " +
                                              std::string(v_.header) + " cannot store them");
            warned_morph_normals_ = true;
            for (std::size_t i = 0; i < kf.morph.size(); i += 6) Floats(&kf.morph[i], 3);
          } else {
            Floats(kf.morph.data(), static_cast<int>(kf.morph.size()));
          }
        } else {
          for (const model::PoseRef& ref : kf.pose_refs) {
            Begin(M_ANIMATION_POSE_REF);
            out_.U16(ref.pose_index);
            out_.F32(ref.influence);
            RETURN_IF_ERROR(End());
          }
        }
        RETURN_IF_ERROR(End());
      }
      RETURN_IF_ERROR(End());
    }
    RETURN_IF_ERROR(End());
  }
  return End();
}

}  // namespace

Result<std::vector<std::uint8_t>> Write(const model::Asset& asset, const WriteOptions& options,
                                        Diagnostics& diag) {
  const VersionTraits* version = nullptr;
  if (!options.version.empty()) {
    version = FindVersionByHeader(options.version);
    if (version == nullptr)
      return Status(ErrorCode::kUnsupported, "unknown mesh version '" + options.version + "'");
  } else {
    // The version a .mesh (or our XML of one) came from, whatever format it went through.
    version = FindVersionByHeader(asset.source.version);
    if (version != nullptr && !version->writable) {
      diag.Warn("version", "the input's " + std::string(version->header) +
                               " cannot be written; writing " +
                               std::string(LatestVersion().header));
      version = nullptr;
    }
    if (version == nullptr) version = &LatestVersion();
  }
  // What other formats carry and an Ogre mesh has no place for.
  if (!asset.materials.empty())
    diag.Warn("materials", std::to_string(asset.materials.size()) +
                               " material definitions not stored: Ogre meshes only name their "
                               "materials (write a .material script)");
  bool smoothing = false, flags = false;
  for (const model::SubMesh& sm : asset.submeshes) {
    smoothing = smoothing || !sm.smoothing_groups.empty();
    flags = flags || !sm.face_flags.empty();
  }
  if (smoothing)
    diag.Warn("smoothing_groups", "smoothing groups not stored (the normals they made are)");
  if (flags) diag.Warn("face_flags", "3DS face flags (edge visibility) not stored");
  Writer writer(asset, *version, options.byte_order.value_or(asset.source.byte_order), diag);
  return writer.Run();
}

}  // namespace meshpress::formats::ogre_binary
