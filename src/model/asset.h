// SPDX-License-Identifier: GPL-3.0-or-later
// The lossless Asset: everything an Ogre mesh file (and the other formats) says, kept so that
// writing it back changes nothing. See ../shared/docs/architecture.md, "The model".
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "src/base/byte_io.h"
#include "src/base/float32.h"

namespace meshpress::model {

// --- vertex data ----------------------------------------------------------------------------

// One M_GEOMETRY_VERTEX_ELEMENT, raw codes kept.
struct VertexElement {
  std::uint16_t source = 0;
  std::uint16_t type = 0;      // VertexType code
  std::uint16_t semantic = 0;  // VertexSemantic code
  std::uint16_t offset = 0;
  std::uint16_t index = 0;  // semantic index (texture coordinate set...)
  bool operator==(const VertexElement&) const = default;
};

// One vertex buffer: `vertex_count * vertex_size` bytes, always stored little-endian in
// memory (big-endian files are swapped per element component on read and back on write).
struct VertexBuffer {
  std::uint16_t bind_index = 0;
  std::uint16_t vertex_size = 0;
  std::vector<std::uint8_t> data;
  bool operator==(const VertexBuffer&) const = default;
};

// An M_GEOMETRY: the shared geometry of a mesh or the dedicated geometry of a submesh.
struct VertexData {
  std::uint32_t vertex_count = 0;
  std::vector<VertexElement> elements;  // declaration order
  std::vector<VertexBuffer> buffers;    // file order
  // Order of the M_GEOMETRY children as read (0x5100 declaration, 0x5200 buffers); empty
  // means Ogre's order: declaration, then buffers.
  std::vector<std::uint16_t> child_order;
  bool operator==(const VertexData&) const = default;

  const VertexBuffer* FindBuffer(std::uint16_t bind_index) const;
  VertexBuffer* FindBuffer(std::uint16_t bind_index);
  // First element with this semantic and index, or nullptr.
  const VertexElement* FindElement(std::uint16_t semantic, std::uint16_t index = 0) const;
  // Bytes of element `e` of vertex `v` (little-endian); nullptr if out of range.
  const std::uint8_t* ElementBytes(const VertexElement& e, std::uint32_t v) const;
  std::uint8_t* ElementBytes(const VertexElement& e, std::uint32_t v);
};

// --- submeshes ------------------------------------------------------------------------------

// Indices with their stored width; values are kept as 32-bit either way.
struct IndexBuffer {
  bool is_32bit = false;
  std::vector<std::uint32_t> indices;
  bool operator==(const IndexBuffer&) const = default;
};

struct BoneAssignment {
  std::uint32_t vertex = 0;
  std::uint16_t bone = 0;
  Float32 weight;
  bool operator==(const BoneAssignment&) const = default;
};

struct TextureAlias {
  std::string alias;
  std::string texture;
  bool operator==(const TextureAlias&) const = default;
};

// RenderOperation::OperationType codes (ogre-mesh-format.md section 5).
enum Operation : std::uint16_t {
  kPointList = 1,
  kLineList = 2,
  kLineStrip = 3,
  kTriangleList = 4,
  kTriangleStrip = 5,
  kTriangleFan = 6,
};

struct SubMesh {
  std::string material;
  bool use_shared_vertices = false;
  IndexBuffer index;
  std::optional<VertexData> geometry;  // present iff !use_shared_vertices in valid files
  // Raw operation code; absent when the file has no M_SUBMESH_OPERATION (= triangle list).
  std::optional<std::uint16_t> operation;
  std::vector<BoneAssignment> bone_assignments;  // file order
  std::vector<TextureAlias> texture_aliases;
  // Ids of the chunks after the geometry in file order (0x4010, 0x4100, 0x4200), so that
  // interleaving is kept; empty means Ogre's order (aliases, operation, assignments).
  std::vector<std::uint16_t> child_order;
  // Per-triangle data of .3ds files (empty for other sources): smoothing group masks and
  // face flags (edge visibility bits), kept for the 3DS writer and the merger.
  std::vector<std::uint32_t> smoothing_groups;
  std::vector<std::uint16_t> face_flags;
  bool operator==(const SubMesh&) const = default;

  std::uint16_t operation_or_default() const { return operation.value_or(kTriangleList); }
};

// A geometry of the asset, numbered as the files number pose and track targets: 0 is the
// shared geometry, k the own geometry of submesh k-1.
class GeometryId {
 public:
  constexpr GeometryId() = default;  // the shared geometry
  constexpr explicit GeometryId(std::uint16_t value) : value_(value) {}
  static constexpr GeometryId Shared() { return GeometryId(); }
  static constexpr GeometryId OfSubmesh(std::size_t s) {
    return GeometryId(static_cast<std::uint16_t>(s + 1));
  }
  // The geometry whose vertices the indices of `sm`, submesh `s`, address.
  static constexpr GeometryId AddressedBy(const SubMesh& sm, std::size_t s) {
    return sm.use_shared_vertices ? Shared() : OfSubmesh(s);
  }
  constexpr std::uint16_t value() const { return value_; }
  constexpr bool shared() const { return value_ == 0; }
  constexpr std::size_t submesh() const { return value_ - 1u; }  // when !shared()
  friend constexpr bool operator==(GeometryId, GeometryId) = default;

 private:
  std::uint16_t value_ = 0;
};

// --- level of detail ------------------------------------------------------------------------

// Which of the three on-disk LOD layouts (ogre-mesh-format.md 3.9) the data came from.
enum class LodLayout : std::uint8_t {
  kV1_100,  // per level one 0x8110/0x8120 chunk; buffers may be shared, indexStart
  kV1_8,    // strategy name, manual flag, M_MESH_LOD_USAGE per level (v1.8, v1.41)
  kV1_4,    // as kV1_8 without the strategy; values are strategy-transformed (v1.40, v1.30)
};

// Generated LOD indices of one submesh in one level.
struct LodSubmeshIndices {
  std::uint32_t index_count = 0;
  std::uint32_t index_start = 0;
  // 0xFFFFFFFF: `buffer` holds this level's own indices. Otherwise the 1-based level whose
  // buffer is reused (v1.100 only) and `buffer` is empty.
  std::uint32_t buffer_ref = kOwnBuffer;
  IndexBuffer buffer;
  static constexpr std::uint32_t kOwnBuffer = 0xFFFFFFFFu;
  bool operator==(const LodSubmeshIndices&) const = default;
};

struct LodLevel {
  Float32 value;  // as stored: user value (v1.41+), transformed value (v1.40/v1.30)
  bool manual = false;
  std::string manual_mesh_name;              // manual levels
  std::vector<LodSubmeshIndices> submeshes;  // generated levels, one per submesh
  bool operator==(const LodLevel&) const = default;
};

struct Lod {
  LodLayout layout = LodLayout::kV1_100;
  std::optional<std::string> strategy;  // absent in the v1.40/v1.30 layout
  std::uint16_t num_levels = 1;         // as stored, counts level 0
  bool manual_flag = false;             // the v1.8/v1.4 layout's "all levels manual" flag
  std::vector<LodLevel> levels;         // num_levels - 1 reduced levels
  bool operator==(const Lod&) const = default;
};

// --- bounds, names, edges -------------------------------------------------------------------

struct Bounds {
  Float32 min[3];
  Float32 max[3];
  Float32 radius;
  bool operator==(const Bounds&) const = default;
};

struct SubMeshName {
  std::uint16_t index = 0;
  std::string name;
  bool operator==(const SubMeshName&) const = default;
};

struct EdgeTriangle {
  std::uint32_t index_set = 0;
  std::uint32_t vertex_set = 0;
  std::uint32_t vert_index[3] = {};
  std::uint32_t shared_vert_index[3] = {};
  Float32 normal[4];
  bool operator==(const EdgeTriangle&) const = default;
};

struct Edge {
  std::uint32_t tri_index[2] = {};
  std::uint32_t vert_index[2] = {};
  std::uint32_t shared_vert_index[2] = {};
  bool degenerate = false;
  bool operator==(const Edge&) const = default;
};

struct EdgeGroup {
  std::uint32_t vertex_set = 0;
  std::optional<std::uint32_t> tri_start;  // absent in v1.30 files
  std::optional<std::uint32_t> tri_count;
  std::vector<Edge> edges;
  bool operator==(const EdgeGroup&) const = default;
};

struct EdgeListLod {
  std::uint16_t lod_index = 0;
  bool is_manual = false;
  std::optional<bool> is_closed;  // absent in v1.30 files and for manual levels
  std::vector<EdgeTriangle> triangles;
  std::vector<EdgeGroup> groups;
  bool operator==(const EdgeListLod&) const = default;
};

// --- poses and animations -------------------------------------------------------------------

struct PoseVertex {
  std::uint32_t index = 0;
  Float32 offset[3];
  Float32 normal[3];  // meaningful only when the pose includes normals
  bool operator==(const PoseVertex&) const = default;
};

struct Pose {
  std::string name;
  std::uint16_t target = 0;              // as stored; see geometry()
  std::optional<bool> includes_normals;  // absent before v1.8
  std::vector<PoseVertex> vertices;
  bool operator==(const Pose&) const = default;

  GeometryId geometry() const { return GeometryId(target); }
};

struct PoseRef {
  std::uint16_t pose_index = 0;
  Float32 influence;
  bool operator==(const PoseRef&) const = default;
};

// AnimationTrack::type codes (Ogre's VertexAnimationType).
enum TrackType : std::uint16_t {
  kMorphTrack = 1,  // keyframes hold absolute positions of every vertex
  kPoseTrack = 2,   // keyframes blend poses
};

inline constexpr std::uint16_t kMorphKeyframeChunk = 0xD111;
inline constexpr std::uint16_t kPoseKeyframeChunk = 0xD112;

struct Keyframe {
  std::uint16_t kind = kMorphKeyframeChunk;  // 0xD111 morph or 0xD112 pose
  Float32 time;
  std::optional<bool> includes_normals;  // morph keyframes of v1.8+
  // Morph: absolute x y z (nx ny nz) per target vertex.
  std::vector<Float32> morph;
  std::vector<PoseRef> pose_refs;
  bool operator==(const Keyframe&) const = default;
};

struct AnimationTrack {
  std::uint16_t type = 0;    // TrackType code, as stored (other values are kept)
  std::uint16_t target = 0;  // as stored; see geometry()
  std::vector<Keyframe> keyframes;
  bool operator==(const AnimationTrack&) const = default;

  GeometryId geometry() const { return GeometryId(target); }
};

struct AnimationBaseInfo {
  std::string base_animation;
  Float32 base_time;
  bool operator==(const AnimationBaseInfo&) const = default;
};

struct Animation {
  std::string name;
  Float32 length;
  std::optional<AnimationBaseInfo> base_info;
  std::vector<AnimationTrack> tracks;
  bool operator==(const Animation&) const = default;
};

struct Extremes {
  std::uint16_t submesh = 0;
  std::vector<Float32> points;  // x y z per point
  bool operator==(const Extremes&) const = default;
};

// A chunk we did not understand (or a duplicate of a singleton), kept byte for byte in the
// file's byte order, header included.
struct OpaqueChunk {
  std::uint16_t id = 0;
  std::vector<std::uint8_t> bytes;
  bool operator==(const OpaqueChunk&) const = default;
};

// A material definition carried inside the file (.3ds, glTF). Ogre meshes only name their
// materials (they live in .material scripts, model::Material in material.h), so for them
// this list is empty.
struct EmbeddedMaterial {
  std::string name;
  std::optional<std::array<Float32, 3>> ambient;  // linear 0..1 RGB
  std::optional<std::array<Float32, 3>> diffuse;
  std::optional<std::array<Float32, 3>> specular;
  std::optional<std::string> texture;  // diffuse texture file name
  bool operator==(const EmbeddedMaterial&) const = default;
};

// --- the asset ------------------------------------------------------------------------------

// Where the asset came from; writers use it to keep the source's details when the target is
// the same format and version.
struct SourceInfo {
  std::string format;   // plug-in id: "ogre-mesh", "ogre-xml", "3ds", ...
  std::string version;  // exact header string, e.g. "[MeshSerializer_v1.100]"
  ByteOrder byte_order = ByteOrder::kLittle;
  bool operator==(const SourceInfo&) const = default;
};

struct Asset {
  SourceInfo source;
  bool skeletally_animated = false;  // M_MESH's flag, as stored
  std::optional<VertexData> shared_geometry;
  std::vector<SubMesh> submeshes;
  std::optional<std::string> skeleton;  // M_MESH_SKELETON_LINK
  std::vector<BoneAssignment> shared_bone_assignments;
  std::optional<Lod> lod;
  std::optional<Bounds> bounds;
  std::optional<std::vector<SubMeshName>> submesh_names;
  std::optional<std::vector<EdgeListLod>> edge_lists;
  std::optional<std::vector<Pose>> poses;
  std::optional<std::vector<Animation>> animations;
  std::vector<Extremes> extremes;
  std::vector<OpaqueChunk> opaque_chunks;    // unknown chunks inside M_MESH, in order
  std::vector<std::uint8_t> trailing_bytes;  // bytes after M_MESH at top level, as stored
  std::vector<EmbeddedMaterial> materials;   // definitions carried by the file (not Ogre)
  // Chunk ids of M_MESH's children in file order, with repeats (0x4000 per submesh...), and
  // the id of each opaque chunk where it stood. Empty means Ogre's writing order.
  std::vector<std::uint16_t> child_order;
  bool operator==(const Asset&) const = default;

  // The geometry a pose/track target or vertex set refers to: 0 = shared, k = submesh k-1
  // (a submesh's own geometry even when its indices address the shared one); nullptr if absent.
  const VertexData* TargetGeometry(std::uint16_t target) const;
  const VertexData* Geometry(GeometryId id) const { return TargetGeometry(id.value()); }
  VertexData* Geometry(GeometryId id) {
    return const_cast<VertexData*>(std::as_const(*this).Geometry(id));
  }
  // The geometry a submesh's indices address.
  const VertexData* GeometryOf(const SubMesh& sm) const {
    return sm.use_shared_vertices ? (shared_geometry ? &*shared_geometry : nullptr)
                                  : (sm.geometry ? &*sm.geometry : nullptr);
  }
};

// Counts for `info` and reports.
struct AssetStats {
  std::uint64_t triangles = 0;  // faces of triangle lists/strips/fans (indexed or not)
  std::uint64_t vertices = 0;   // sum of vertex counts of all geometries
};
std::uint64_t TriangleCount(const SubMesh& sm, const Asset& asset);
AssetStats ComputeStats(const Asset& asset);
// "triangle_list", "point_list", ...; "unknown(N)" for other codes.
std::string OperationName(std::uint16_t op);

}  // namespace meshpress::model
