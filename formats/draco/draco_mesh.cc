// SPDX-License-Identifier: GPL-3.0-or-later
// Asset <-> draco::Mesh: the attributes a web mesh has, and an honest list of what it lacks.
#include "formats/draco/draco_mesh.h"

#include <draco/attributes/attribute_octahedron_transform.h>
#include <draco/attributes/attribute_quantization_transform.h>
#include <draco/attributes/geometry_attribute.h>
#include <draco/attributes/point_attribute.h>
#include <draco/compression/attributes/normal_compression_utils.h>
#include <draco/compression/expert_encode.h>
#include <draco/core/quantization_utils.h>
#include <draco/mesh/mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <optional>
#include <tuple>
#include <unordered_map>

#include "src/base/parallel.h"
#include "src/model/bounds.h"
#include "src/model/faces.h"
#include "src/model/vertex_format.h"

namespace meshpress::formats::draco_io {
namespace {

using draco::GeometryAttribute;

int AddAttribute(draco::Mesh& mesh, GeometryAttribute::Type type, int components,
                 draco::DataType data_type, bool normalized, std::uint32_t count) {
  GeometryAttribute ga;
  const int size = static_cast<int>(draco::DataTypeLength(data_type)) * components;
  ga.Init(type, nullptr, static_cast<std::uint8_t>(components), data_type, normalized, size, 0);
  return mesh.AddAttribute(ga, /*identity_mapping=*/true, count);
}

std::array<double, 3> Normalized(std::array<double, 3> n, bool& changed) {
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (len == 0 || !std::isfinite(len)) {
    changed = true;
    return {0, 0, 1};
  }
  if (std::fabs(len - 1) > 1e-6) changed = true;
  return {n[0] / len, n[1] / len, n[2] / len};
}

bool IsPackedColour(std::uint16_t type) {
  return type == model::kColour || type == model::kColourArgb || type == model::kColourAbgr ||
         type == model::kUByte4Norm;
}

// Asset-level content that no Draco mesh / glTF primitive of ours carries.
void WarnAssetLosses(const model::Asset& asset, std::string_view format, Diagnostics& diag) {
  const std::string f(format);
  bool skinned = asset.skeleton.has_value() || !asset.shared_bone_assignments.empty();
  for (const model::SubMesh& sm : asset.submeshes) skinned |= !sm.bone_assignments.empty();
  if (skinned)
    diag.Warn("skinning", "skeleton link and bone assignments are not written to " + f +
                              " (the mesh is written in its bind pose)");
  if (asset.poses && !asset.poses->empty())
    diag.Warn("poses", std::to_string(asset.poses->size()) + " pose(s) are not written to " + f);
  if (asset.animations && !asset.animations->empty()) {
    bool morph = false, pose = false;
    for (const model::Animation& a : *asset.animations)
      for (const model::AnimationTrack& t : a.tracks)
        (t.type == model::kMorphTrack ? morph : pose) = true;
    std::string kinds = morph && pose ? "morph and pose" : morph ? "morph" : "pose";
    diag.Warn("animations", std::to_string(asset.animations->size()) + " " + kinds +
                                " animation(s) are not written to " + f);
  }
  if (asset.lod && !asset.lod->levels.empty())
    diag.Warn("lod", std::to_string(asset.lod->levels.size()) +
                         " LOD level(s) are not written to " + f + " (only the full detail)");
  if (asset.edge_lists && !asset.edge_lists->empty())
    diag.Warn("edge_lists", "edge lists are not written to " + f);
  if (!asset.extremes.empty())
    diag.Warn("extremes", "submesh extremes (sorting points) are not written to " + f);
  if (!asset.opaque_chunks.empty())
    diag.Warn("unknown_chunks", std::to_string(asset.opaque_chunks.size()) +
                                    " unknown chunk(s) kept from the input are not written to " +
                                    f);
  std::size_t aliases = 0;
  for (const model::SubMesh& sm : asset.submeshes) aliases += sm.texture_aliases.size();
  if (aliases)
    diag.Warn("texture_aliases",
              std::to_string(aliases) + " texture alias(es) are not written to " + f);
}

}  // namespace

Result<std::vector<SubmeshMesh>> ToDracoMeshes(const model::Asset& asset, VOrigin v_origin,
                                               std::string_view format, Diagnostics& diag) {
  WarnAssetLosses(asset, format, diag);
  const std::string f(format);
  std::unordered_map<std::uint16_t, std::string> names;
  if (asset.submesh_names)
    for (const model::SubMeshName& n : *asset.submesh_names) names[n.index] = n.name;

  std::vector<SubmeshMesh> out;
  std::size_t renormalized = 0;
  std::string not_triangles;  // "submesh 2 (point_list), ..."
  for (std::size_t si = 0; si < asset.submeshes.size(); ++si) {
    const model::SubMesh& sm = asset.submeshes[si];
    const std::string label = "submesh " + std::to_string(si);
    const model::VertexData* g = asset.GeometryOf(sm);
    const std::uint16_t op = sm.operation_or_default();
    if (!model::IsTriangleOperation(op)) {
      not_triangles +=
          (not_triangles.empty() ? "" : ", ") + label + " (" + model::OperationName(op) + ")";
      continue;
    }
    const model::VertexElement* pos = g ? g->FindElement(model::kPosition) : nullptr;
    if (pos == nullptr) {
      diag.Warn("geometry", label + " has no positions and is not written to " + f);
      continue;
    }
    // The vertices the triangles use, in order of first use; references beyond the vertex
    // count (invalid) drop their triangle.
    std::vector<std::array<std::uint32_t, 3>> tris = model::Faces(sm, asset);
    std::vector<std::uint32_t> remap(g->vertex_count, UINT32_MAX), used;
    std::size_t dropped = 0;
    std::vector<std::array<std::uint32_t, 3>> faces;
    faces.reserve(tris.size());
    for (const auto& t : tris) {
      if (t[0] >= g->vertex_count || t[1] >= g->vertex_count || t[2] >= g->vertex_count) {
        ++dropped;
        continue;
      }
      std::array<std::uint32_t, 3> face{};
      for (int k = 0; k < 3; ++k) {
        if (remap[t[k]] == UINT32_MAX) {
          remap[t[k]] = static_cast<std::uint32_t>(used.size());
          used.push_back(t[k]);
        }
        face[k] = remap[t[k]];
      }
      faces.push_back(face);
    }
    if (dropped)
      diag.Warn("indices", label + ": " + std::to_string(dropped) +
                               " triangle(s) referring beyond the vertex count are not written");
    const std::uint32_t n = static_cast<std::uint32_t>(used.size());

    auto mesh = std::make_unique<draco::Mesh>();
    mesh->set_num_points(n);
    for (const auto& face : faces)
      mesh->AddFace(
          {draco::PointIndex(face[0]), draco::PointIndex(face[1]), draco::PointIndex(face[2])});

    // Sort the elements into what we carry and what we warn about.
    const model::VertexElement* normal = nullptr;
    const model::VertexElement* diffuse = nullptr;
    const model::VertexElement* tangent = nullptr;
    const model::VertexElement* binormal = nullptr;
    std::vector<const model::VertexElement*> uvs;
    for (const model::VertexElement& e : g->elements) {
      switch (e.semantic) {
        case model::kPosition:
          if (&e != pos)
            diag.Warn("vertex_elements",
                      label + ": a second position element is not written to " + f);
          break;
        case model::kNormal:
          if (normal == nullptr) normal = &e;
          break;
        case model::kDiffuse:
          if (diffuse == nullptr) diffuse = &e;
          break;
        case model::kTangent:
          if (tangent == nullptr) tangent = &e;
          break;
        case model::kBinormal:
          binormal = &e;
          break;
        case model::kTexCoord:
          if (model::TypeInfo(e.type).components == 2)
            uvs.push_back(&e);
          else
            diag.Warn("vertex_elements",
                      label + ": texture coordinate set " + std::to_string(e.index) + " has " +
                          std::to_string(model::TypeInfo(e.type).components) + " components; " + f +
                          " carries 2-component sets only");
          break;
        case model::kBlendWeights:
        case model::kBlendIndices:
          break;  // part of the skinning warning
        default:
          diag.Warn("vertex_elements", label + ": vertex element " +
                                           std::string(model::SemanticName(e.semantic)) +
                                           " is not written to " + f);
      }
    }
    std::stable_sort(uvs.begin(), uvs.end(), [](auto* a, auto* b) { return a->index < b->index; });
    if (binormal && !tangent)
      diag.Warn("vertex_elements", label + ": binormals without tangents are not written to " + f);
    else if (binormal)
      diag.Note("vertex_elements",
                label + ": binormals become the tangent's handedness (w) in " + f);

    auto decode = [&](const model::VertexElement& e, std::uint32_t v) {
      return model::DecodeElement(e.type, g->ElementBytes(e, v));
    };
    {
      const int id =
          AddAttribute(*mesh, GeometryAttribute::POSITION, 3, draco::DT_FLOAT32, false, n);
      draco::PointAttribute* pa = mesh->attribute(id);
      for (std::uint32_t i = 0; i < n; ++i) {
        auto p = decode(*pos, used[i]);
        const float x[3] = {static_cast<float>(p[0]), static_cast<float>(p[1]),
                            static_cast<float>(p[2])};
        pa->SetAttributeValue(draco::AttributeValueIndex(i), x);
      }
    }
    if (normal) {
      const int id = AddAttribute(*mesh, GeometryAttribute::NORMAL, 3, draco::DT_FLOAT32, false, n);
      draco::PointAttribute* pa = mesh->attribute(id);
      for (std::uint32_t i = 0; i < n; ++i) {
        auto d = decode(*normal, used[i]);
        bool c = false;
        auto u = Normalized({d[0], d[1], d[2]}, c);
        if (c) ++renormalized;
        const float x[3] = {static_cast<float>(u[0]), static_cast<float>(u[1]),
                            static_cast<float>(u[2])};
        pa->SetAttributeValue(draco::AttributeValueIndex(i), x);
      }
    }
    std::vector<std::vector<float>> exact_v;
    for (const model::VertexElement* e : uvs) {
      if (v_origin == VOrigin::kFlipped) exact_v.emplace_back().reserve(n);
      const int id =
          AddAttribute(*mesh, GeometryAttribute::TEX_COORD, 2, draco::DT_FLOAT32, false, n);
      draco::PointAttribute* pa = mesh->attribute(id);
      for (std::uint32_t i = 0; i < n; ++i) {
        auto t = decode(*e, used[i]);
        if (v_origin == VOrigin::kFlipped) exact_v.back().push_back(static_cast<float>(t[1]));
        const float x[2] = {static_cast<float>(t[0]),
                            static_cast<float>(v_origin == VOrigin::kFlipped ? 1.0 - t[1] : t[1])};
        pa->SetAttributeValue(draco::AttributeValueIndex(i), x);
      }
    }
    if (diffuse) {
      const bool bytes = IsPackedColour(diffuse->type);
      const int id = AddAttribute(*mesh, GeometryAttribute::COLOR, 4,
                                  bytes ? draco::DT_UINT8 : draco::DT_FLOAT32, bytes, n);
      draco::PointAttribute* pa = mesh->attribute(id);
      for (std::uint32_t i = 0; i < n; ++i) {
        auto c = decode(*diffuse, used[i]);
        if (bytes) {
          std::uint8_t x[4];
          for (int k = 0; k < 4; ++k)
            x[k] = static_cast<std::uint8_t>(std::lround(std::clamp(c[k], 0.0, 1.0) * 255));
          pa->SetAttributeValue(draco::AttributeValueIndex(i), x);
        } else {
          const float x[4] = {static_cast<float>(c[0]), static_cast<float>(c[1]),
                              static_cast<float>(c[2]), static_cast<float>(c[3])};
          pa->SetAttributeValue(draco::AttributeValueIndex(i), x);
        }
      }
    }
    if (tangent) {
      const int id =
          AddAttribute(*mesh, GeometryAttribute::TANGENT, 4, draco::DT_FLOAT32, false, n);
      draco::PointAttribute* pa = mesh->attribute(id);
      const int comps = model::TypeInfo(tangent->type).components;
      for (std::uint32_t i = 0; i < n; ++i) {
        auto t = decode(*tangent, used[i]);
        bool c = false;
        auto u = Normalized({t[0], t[1], t[2]}, c);
        double w = comps >= 4 ? (t[3] < 0 ? -1.0 : 1.0) : 1.0;
        if (comps < 4 && binormal && normal) {
          auto nn = decode(*normal, used[i]);
          auto b = decode(*binormal, used[i]);
          const double cx = nn[1] * t[2] - nn[2] * t[1], cy = nn[2] * t[0] - nn[0] * t[2],
                       cz = nn[0] * t[1] - nn[1] * t[0];
          w = cx * b[0] + cy * b[1] + cz * b[2] < 0 ? -1.0 : 1.0;
        }
        const float x[4] = {static_cast<float>(u[0]), static_cast<float>(u[1]),
                            static_cast<float>(u[2]), static_cast<float>(w)};
        pa->SetAttributeValue(draco::AttributeValueIndex(i), x);
      }
    }

    SubmeshMesh& s = out.emplace_back();
    s.submesh = si;
    auto it = names.find(static_cast<std::uint16_t>(si));
    s.name = it != names.end() ? it->second : "submesh" + std::to_string(si);
    s.material = sm.material;
    s.exact_v = std::move(exact_v);
    mesh->SetName(s.name);
    s.mesh = std::move(mesh);
  }
  if (!not_triangles.empty())
    diag.Warn("operation", not_triangles + ": " + f + " output carries triangles only");
  if (renormalized)
    diag.Warn("normals", std::to_string(renormalized) +
                             " normal(s) were not unit length and are written normalized (" + f +
                             " requires unit normals)");
  return out;
}

Result<model::SubMesh> FromDracoMesh(const draco::Mesh& mesh, VOrigin v_origin, const double* m,
                                     std::string material) {
  const draco::PointAttribute* pos = mesh.GetNamedAttribute(GeometryAttribute::POSITION);
  if (pos == nullptr || pos->num_components() < 3)
    return InvalidInput("a Draco mesh has no 3-component positions");
  const draco::PointAttribute* normal = mesh.GetNamedAttribute(GeometryAttribute::NORMAL);
  const draco::PointAttribute* colour = mesh.GetNamedAttribute(GeometryAttribute::COLOR);
  const draco::PointAttribute* tangent = mesh.GetNamedAttribute(GeometryAttribute::TANGENT);
  std::vector<const draco::PointAttribute*> uvs;
  for (int i = 0; i < mesh.NumNamedAttributes(GeometryAttribute::TEX_COORD); ++i)
    uvs.push_back(mesh.GetNamedAttribute(GeometryAttribute::TEX_COORD, i));
  if (normal && normal->num_components() < 3) normal = nullptr;
  if (tangent && tangent->num_components() < 3) tangent = nullptr;

  model::SubMesh sm;
  sm.material = std::move(material);
  model::VertexData& g = sm.geometry.emplace();
  const std::uint32_t n = mesh.num_points();
  g.vertex_count = n;
  std::uint16_t offset = 0;
  auto add = [&](std::uint16_t semantic, std::uint16_t type, std::uint16_t index) {
    g.elements.push_back({0, type, semantic, offset, index});
    offset = static_cast<std::uint16_t>(offset + model::TypeInfo(type).size);
    return g.elements.back();
  };
  const model::VertexElement pe = add(model::kPosition, model::kFloat3, 0);
  const model::VertexElement ne = normal ? add(model::kNormal, model::kFloat3, 0) : pe;
  const bool byte_colour = colour && colour->data_type() == draco::DT_UINT8;
  const model::VertexElement ce =
      colour ? add(model::kDiffuse, byte_colour ? model::kColourAbgr : model::kFloat4, 0) : pe;
  std::vector<model::VertexElement> ue;
  for (std::size_t i = 0; i < uvs.size(); ++i)
    ue.push_back(add(model::kTexCoord, model::kFloat2, static_cast<std::uint16_t>(i)));
  const model::VertexElement te = tangent ? add(model::kTangent, model::kFloat4, 0) : pe;
  model::VertexBuffer& buf = g.buffers.emplace_back();
  buf.vertex_size = offset;
  buf.data.resize(static_cast<std::size_t>(n) * offset);

  // Transform: column-major m; normals by the inverse transpose of the upper 3x3.
  double nm[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  if (m) {
    const double a = m[0], b = m[4], c = m[8], d = m[1], e = m[5], f = m[9], gg = m[2], h = m[6],
                 i = m[10];
    const double det = a * (e * i - f * h) - b * (d * i - f * gg) + c * (d * h - e * gg);
    if (det != 0) {
      // Inverse transpose = cofactor matrix / det (row-major r,c below).
      const double cof[9] = {e * i - f * h,    -(d * i - f * gg), d * h - e * gg,
                             -(b * i - c * h), a * i - c * gg,    -(a * h - b * gg),
                             b * f - c * e,    -(a * f - c * d),  a * e - b * d};
      for (int k = 0; k < 9; ++k) nm[k] = cof[k] / det;
    }
  }
  auto xform = [&](const float* p) -> std::array<double, 4> {
    if (!m) return {p[0], p[1], p[2], 1};
    return {m[0] * p[0] + m[4] * p[1] + m[8] * p[2] + m[12],
            m[1] * p[0] + m[5] * p[1] + m[9] * p[2] + m[13],
            m[2] * p[0] + m[6] * p[1] + m[10] * p[2] + m[14], 1};
  };
  auto xdir = [&](const float* p) -> std::array<double, 3> {
    if (!m) return {p[0], p[1], p[2]};
    std::array<double, 3> r = {nm[0] * p[0] + nm[1] * p[1] + nm[2] * p[2],
                               nm[3] * p[0] + nm[4] * p[1] + nm[5] * p[2],
                               nm[6] * p[0] + nm[7] * p[1] + nm[8] * p[2]};
    const double len = std::hypot(r[0], r[1], r[2]);
    if (len > 0)
      for (double& x : r) x /= len;
    return r;
  };
  for (std::uint32_t v = 0; v < n; ++v) {
    const draco::PointIndex pi(v);
    std::uint8_t* row = buf.data.data() + static_cast<std::size_t>(v) * offset;
    float p[4] = {0, 0, 0, 0};
    pos->ConvertValue<float>(pos->mapped_index(pi), 3, p);
    model::EncodeElement(model::kFloat3, xform(p), row + pe.offset);
    if (normal) {
      normal->ConvertValue<float>(normal->mapped_index(pi), 3, p);
      auto d = xdir(p);
      model::EncodeElement(model::kFloat3, {d[0], d[1], d[2], 0}, row + ne.offset);
    }
    if (colour) {
      float c[4] = {0, 0, 0, 1};
      const int comps = std::min<int>(4, colour->num_components());
      if (byte_colour && colour->normalized()) {
        std::uint8_t b[4] = {0, 0, 0, 255};
        colour->ConvertValue<std::uint8_t>(colour->mapped_index(pi),
                                           static_cast<std::int8_t>(comps), b);
        for (int k = 0; k < 4; ++k) c[k] = static_cast<float>(b[k]) / 255.0f;
      } else {
        colour->ConvertValue<float>(colour->mapped_index(pi), static_cast<std::int8_t>(comps), c);
      }
      model::EncodeElement(ce.type, {c[0], c[1], c[2], c[3]}, row + ce.offset);
    }
    for (std::size_t i = 0; i < uvs.size(); ++i) {
      float t[2] = {0, 0};
      uvs[i]->ConvertValue<float>(uvs[i]->mapped_index(pi), 2, t);
      const double vv = v_origin == VOrigin::kFlipped ? 1.0 - static_cast<double>(t[1]) : t[1];
      model::EncodeElement(model::kFloat2, {t[0], vv, 0, 0}, row + ue[i].offset);
    }
    if (tangent) {
      float t[4] = {0, 0, 0, 1};
      tangent->ConvertValue<float>(
          tangent->mapped_index(pi),
          static_cast<std::int8_t>(std::min<int>(4, tangent->num_components())), t);
      auto d = xdir(t);
      model::EncodeElement(model::kFloat4, {d[0], d[1], d[2], t[3]}, row + te.offset);
    }
  }
  sm.index.is_32bit = n > 65535;
  sm.index.indices.reserve(static_cast<std::size_t>(mesh.num_faces()) * 3);
  for (draco::FaceIndex fi(0); fi < mesh.num_faces(); ++fi) {
    const draco::Mesh::Face& face = mesh.face(fi);
    for (int k = 0; k < 3; ++k) sm.index.indices.push_back(face[k].value());
  }
  return sm;
}

namespace {

// How the encoder quantizes one attribute: Draco's transform and its parameters.
struct Grid {
  enum Kind { kNone, kBox, kOctahedron } kind = kNone;
  int bits = 0;
  std::vector<float> min;  // kBox: the box's minimum per component
  float range = 1;         // kBox: its extent

  std::unique_ptr<draco::AttributeTransform> Transform() const {
    if (kind == kOctahedron) {
      auto t = std::make_unique<draco::AttributeOctahedronTransform>();
      t->SetParameters(bits);
      return t;
    }
    auto t = std::make_unique<draco::AttributeQuantizationTransform>();
    t->SetParameters(bits, min.data(), static_cast<int>(min.size()), range);
    return t;
  }
};

bool FloatNonPosition(const draco::PointAttribute& a) {
  return a.data_type() == draco::DT_FLOAT32 && a.attribute_type() != GeometryAttribute::POSITION;
}

// The box of a float attribute other than position and normal, as Draco computes it.
std::pair<std::vector<float>, float> BoxOf(const draco::PointAttribute& a, int bits) {
  draco::AttributeQuantizationTransform t;
  if (!t.ComputeParameters(a, bits))  // non-finite values: a unit box, as Draco would fail
    return {std::vector<float>(static_cast<std::size_t>(a.num_components()), 0.f), 1.f};
  return {t.min_values(), t.range()};
}

// The grid of attribute `id` of a mesh under `q`: positions on the scene grid, float normals
// octahedral, other float attributes on their box in `q.boxes` (computed from the values
// when absent); kNone for attributes Draco stores as they are.
Grid GridOf(const draco::PointAttribute& a, int id, const Quantization& q) {
  Grid g;
  if (a.attribute_type() == GeometryAttribute::POSITION) {
    g.kind = Grid::kBox;
    g.bits = q.position_bits;
    g.min.assign(q.position_origin, q.position_origin + 3);
    g.range = q.position_range;
  } else if (!FloatNonPosition(a)) {
    // stored as it is (kNone)
  } else if (a.attribute_type() == GeometryAttribute::NORMAL) {
    g.kind = Grid::kOctahedron;
    g.bits = q.normal_bits;
  } else {
    g.kind = Grid::kBox;
    g.bits = a.attribute_type() == GeometryAttribute::TEX_COORD ? q.texcoord_bits : q.other_bits;
    auto box = q.boxes.find(id);
    std::tie(g.min, g.range) = box != q.boxes.end() ? box->second : BoxOf(a, g.bits);
  }
  return g;
}

// The used values of an attribute and the integers each quantizes to.
struct Cells {
  std::size_t comps = 0;                     // integers per value
  std::vector<draco::PointIndex> sample;     // one point per used value
  std::vector<std::uint32_t> sampled_value;  // its value
  std::vector<std::int32_t> key;             // per value (unused values: zeros)
  std::vector<std::uint32_t> order;          // used values, sorted by key, then index
  const std::int32_t* KeyOf(std::uint32_t v) const { return key.data() + v * comps; }
};

std::optional<Cells> CellsOf(const draco::PointAttribute& a, std::uint32_t points,
                             draco::AttributeTransform& t) {
  Cells c;
  const std::size_t values = a.size();
  std::vector<std::uint8_t> used(values, 0);
  for (std::uint32_t p = 0; p < points; ++p) {
    const std::uint32_t v = a.mapped_index(draco::PointIndex(p)).value();
    if (used[v]) continue;
    used[v] = 1;
    c.sample.push_back(draco::PointIndex(p));
    c.sampled_value.push_back(v);
  }
  // Point ids given explicitly: without them the transform's loop runs over points or values
  // depending on Draco's version.
  std::unique_ptr<draco::PointAttribute> portable =
      t.InitTransformedAttribute(a, static_cast<int>(c.sample.size()));
  if (!t.TransformAttribute(a, c.sample, portable.get())) return std::nullopt;
  c.comps = static_cast<std::size_t>(portable->num_components());
  const auto* ints =
      reinterpret_cast<const std::int32_t*>(portable->GetAddress(draco::AttributeValueIndex(0)));
  c.key.assign(values * c.comps, 0);
  for (std::size_t k = 0; k < c.sample.size(); ++k)
    std::copy(ints + k * c.comps, ints + (k + 1) * c.comps,
              c.key.begin() + static_cast<std::ptrdiff_t>(c.sampled_value[k] * c.comps));
  for (std::uint32_t v = 0; v < values; ++v)
    if (used[v]) c.order.push_back(v);
  std::sort(c.order.begin(), c.order.end(), [&](std::uint32_t x, std::uint32_t y) {
    const int d = std::memcmp(c.KeyOf(x), c.KeyOf(y), c.comps * sizeof(std::int32_t));
    return d != 0 ? d < 0 : x < y;
  });
  return c;
}

// Per used value, the value it becomes: the first of its cell's class, except where a face
// would get two corners in one class (`faces_apart`, for positions: Draco would drop the
// face), whose values stay themselves.
std::vector<std::uint32_t> CanonicalValues(const draco::Mesh& mesh, const draco::PointAttribute& a,
                                           const Cells& c, bool faces_apart) {
  const std::size_t values = a.size();
  auto same_cell = [&](std::uint32_t x, std::uint32_t y) {
    return std::equal(c.KeyOf(x), c.KeyOf(x) + c.comps, c.KeyOf(y));
  };
  std::vector<std::uint32_t> cls(values, 0);  // first value of the class, in sorted order
  for (std::size_t k = 0; k < c.order.size(); ++k)
    cls[c.order[k]] =
        k > 0 && same_cell(c.order[k], c.order[k - 1]) ? cls[c.order[k - 1]] : c.order[k];
  std::vector<std::uint8_t> keep(values, 0);
  if (faces_apart)
    for (draco::FaceIndex f(0); f < mesh.num_faces(); ++f) {
      const draco::Mesh::Face& face = mesh.face(f);
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t x = a.mapped_index(face[k]).value(),
                            y = a.mapped_index(face[(k + 1) % 3]).value();
        if (x != y && cls[x] == cls[y]) keep[x] = keep[y] = 1;
      }
    }
  std::vector<std::uint32_t> canonical(values);
  for (std::size_t k = 0; k < c.order.size();) {
    std::size_t j = k;
    std::int64_t first = -1;
    for (; j < c.order.size() && cls[c.order[j]] == cls[c.order[k]]; ++j)
      if (first < 0 && !keep[c.order[j]]) first = c.order[j];
    for (std::size_t m = k; m < j; ++m)
      canonical[c.order[m]] = keep[c.order[m]] ? c.order[m] : static_cast<std::uint32_t>(first);
    k = j;
  }
  return canonical;
}

// Moves the value of each merged class (two or more values) to the centre of its cell: the
// encoder's own arithmetic may then differ from the transform's by an ulp without taking it
// into another cell (near a cell's edge it could, and every merged value would follow). A
// class whose centre does not quantize back into it is left unmerged (its values their own
// canonical again).
void MoveToCentres(draco::PointAttribute& a, const Grid& grid, draco::AttributeTransform& t,
                   const Cells& c, std::vector<std::uint32_t>& canonical) {
  const std::size_t comps_in = static_cast<std::size_t>(a.num_components());
  std::vector<std::uint32_t> moved;  // canonical values given their cell's centre
  std::vector<float> saved;          // their values before
  draco::Dequantizer deq;
  draco::OctahedronToolBox octahedron;
  if (grid.kind == Grid::kOctahedron)
    octahedron.SetQuantizationBits(grid.bits);
  else
    deq.Init(grid.range, (1 << grid.bits) - 1);
  std::vector<std::uint32_t> members(a.size(), 0);
  for (std::uint32_t v : c.order) ++members[canonical[v]];
  std::vector<float> value(comps_in), centre(comps_in);
  for (std::uint32_t v : c.order) {
    if (canonical[v] != v || members[v] < 2) continue;
    a.GetValue(draco::AttributeValueIndex(v), value.data());
    saved.insert(saved.end(), value.begin(), value.end());
    moved.push_back(v);
    const std::int32_t* cell = c.KeyOf(v);
    if (grid.kind == Grid::kOctahedron)
      octahedron.QuantizedOctahedralCoordsToUnitVector(cell[0], cell[1], centre.data());
    else
      for (std::size_t i = 0; i < comps_in; ++i)
        centre[i] = deq.DequantizeFloat(cell[i]) + grid.min[i];
    a.SetAttributeValue(draco::AttributeValueIndex(v), centre.data());
  }
  if (moved.empty()) return;
  std::vector<std::uint32_t> sample_of(a.size(), 0);
  for (std::size_t k = 0; k < c.sampled_value.size(); ++k)
    sample_of[c.sampled_value[k]] = static_cast<std::uint32_t>(k);
  std::vector<draco::PointIndex> check;
  for (std::uint32_t v : moved) check.push_back(c.sample[sample_of[v]]);
  std::unique_ptr<draco::PointAttribute> again =
      t.InitTransformedAttribute(a, static_cast<int>(check.size()));
  t.TransformAttribute(a, check, again.get());
  const auto* back =
      reinterpret_cast<const std::int32_t*>(again->GetAddress(draco::AttributeValueIndex(0)));
  std::vector<std::uint8_t> undo(a.size(), 0);
  for (std::size_t k = 0; k < moved.size(); ++k) {
    const std::uint32_t v = moved[k];
    if (std::equal(back + k * c.comps, back + (k + 1) * c.comps, c.KeyOf(v))) continue;
    a.SetAttributeValue(draco::AttributeValueIndex(v), saved.data() + k * comps_in);
    undo[v] = 1;
  }
  for (std::uint32_t w : c.order)
    if (undo[canonical[w]]) canonical[w] = w;
}

}  // namespace

void SetQuantization(draco::ExpertEncoder& encoder, const draco::Mesh& mesh,
                     const Quantization& q) {
  for (int i = 0; i < mesh.num_attributes(); ++i) {
    const Grid g = GridOf(*mesh.attribute(i), i, q);
    if (g.kind == Grid::kOctahedron)
      encoder.SetAttributeQuantization(i, g.bits);
    else if (g.kind == Grid::kBox)
      encoder.SetAttributeExplicitQuantization(i, g.bits, static_cast<int>(g.min.size()),
                                               g.min.data(), g.range);
  }
}

Result<Encoded> Encode(const draco::Mesh& mesh, const Quantization& q, int level) {
  auto check = [](const draco::Status& st) {
    return st.ok() ? Status::Ok()
                   : Status(ErrorCode::kUnsupported, "Draco encoder: " + st.error_msg_string());
  };
  constexpr int kDefault = draco::PREDICTION_UNDEFINED;
  // One encoding: Draco's speed, and a prediction per attribute (kDefault: the speed's).
  auto encode = [&](int speed, const std::vector<int>& predictions) -> Result<Encoded> {
    draco::ExpertEncoder encoder(mesh);
    encoder.SetSpeedOptions(speed, speed);
    encoder.SetTrackEncodedProperties(true);
    for (std::size_t i = 0; i < predictions.size(); ++i)
      if (predictions[i] != kDefault)
        RETURN_IF_ERROR(
            check(encoder.SetAttributePredictionScheme(static_cast<int>(i), predictions[i])));
    SetQuantization(encoder, mesh, q);
    draco::EncoderBuffer buffer;
    RETURN_IF_ERROR(check(encoder.EncodeToBuffer(&buffer)));
    Encoded e;
    e.bytes.assign(buffer.data(), buffer.data() + buffer.size());
    e.points = static_cast<std::uint32_t>(encoder.num_encoded_points());
    e.faces = static_cast<std::uint32_t>(encoder.num_encoded_faces());
    return e;
  };
  const int speed = 10 - std::clamp(level, 0, 10);
  const std::vector<int> defaults(static_cast<std::size_t>(mesh.num_attributes()), kDefault);
  ASSIGN_OR_RETURN(Encoded best, encode(speed, defaults));
  if (level < 10) return best;
  const std::uint32_t points = best.points, faces = best.faces;
  Encoded smallest = best;  // speed 0: the start of the search below
  auto keep_if_smaller = [&](Result<Encoded> e) {
    if (e.ok() && e->points == points && e->faces == faces && e->bytes.size() < best.bytes.size())
      best = std::move(*e);
  };
  keep_if_smaller(encode(3, defaults));
  // Then, from Draco's choice at speed 0 (its valence coder; the standard coder never came
  // out smaller on the corpus), each attribute's other predictions, one attribute at a time
  // (the attributes are coded one after another on the same traversal), the candidates of
  // one attribute on parallel threads.
  std::vector<int> chosen = defaults;
  for (int i = 0; i < mesh.num_attributes(); ++i) {
    std::vector<int> candidates;  // besides Draco's own at speed 0
    switch (mesh.attribute(i)->attribute_type()) {
      case GeometryAttribute::NORMAL:  // Draco's: geometric
        candidates = {draco::PREDICTION_DIFFERENCE};
        break;
      case GeometryAttribute::TEX_COORD:  // Draco's: portable (ours have two components)
        candidates = {draco::PREDICTION_DIFFERENCE, draco::MESH_PREDICTION_PARALLELOGRAM};
        break;
      default:  // Draco's: constrained multi-parallelogram, or parallelogram below 40 points
        candidates = {draco::PREDICTION_DIFFERENCE, draco::MESH_PREDICTION_PARALLELOGRAM,
                      draco::MESH_PREDICTION_CONSTRAINED_MULTI_PARALLELOGRAM};
        break;
    }
    std::vector<std::optional<Encoded>> trials(candidates.size());
    ParallelFor(candidates.size(), ThreadCount(0, candidates.size()), [&](std::size_t c, unsigned) {
      std::vector<int> trial = chosen;
      trial[static_cast<std::size_t>(i)] = candidates[c];
      Result<Encoded> e = encode(0, trial);
      if (e.ok() && e->points == points && e->faces == faces) trials[c] = std::move(*e);
    });
    for (std::size_t c = 0; c < candidates.size(); ++c)
      if (trials[c] && trials[c]->bytes.size() < smallest.bytes.size()) {
        chosen[static_cast<std::size_t>(i)] = candidates[c];
        smallest = std::move(*trials[c]);
      }
  }
  keep_if_smaller(std::move(smallest));
  return best;
}

std::uint64_t PrepareForEncoding(draco::Mesh& mesh, Quantization& q) {
  mesh.DeduplicateAttributeValues();
  mesh.DeduplicatePointIds();
  const std::uint32_t n = mesh.num_points();
  const draco::PointAttribute* position = mesh.GetNamedAttribute(GeometryAttribute::POSITION);
  if (position == nullptr) return 0;

  // Per quantized attribute: its values that quantize to the same integers (Draco's own
  // transforms, with the parameters SetQuantization gives the encoder) become one value at
  // the cell's centre.
  bool changed = false;
  for (int i = 0; i < mesh.num_attributes(); ++i) {
    draco::PointAttribute& a = *mesh.attribute(i);
    q.boxes.erase(i);  // computed again from the values before merging
    Grid grid = GridOf(a, i, q);
    if (grid.kind == Grid::kNone) continue;
    if (grid.kind == Grid::kBox && &a != position) q.boxes[i] = {grid.min, grid.range};
    std::unique_ptr<draco::AttributeTransform> t = grid.Transform();
    std::optional<Cells> cells = CellsOf(a, n, *t);
    if (!cells) continue;
    std::vector<std::uint32_t> canonical = CanonicalValues(mesh, a, *cells, &a == position);
    MoveToCentres(a, grid, *t, *cells, canonical);
    bool merges = false;
    for (std::uint32_t v : cells->order) merges = merges || canonical[v] != v;
    if (!merges) continue;
    changed = true;
    std::vector<std::uint32_t> mapped(n);
    for (std::uint32_t p = 0; p < n; ++p)
      mapped[p] = canonical[a.mapped_index(draco::PointIndex(p)).value()];
    // Values no point uses any more stay in the attribute (Draco encodes values per point, so
    // they cost nothing): the encoder then computes the box SetQuantization assumes.
    a.SetExplicitMapping(n);
    for (std::uint32_t p = 0; p < n; ++p)
      a.SetPointMapEntry(draco::PointIndex(p), draco::AttributeValueIndex(mapped[p]));
  }
  if (changed) mesh.DeduplicatePointIds();

  std::uint64_t degenerate = 0;
  for (draco::FaceIndex f(0); f < mesh.num_faces(); ++f) {
    const draco::Mesh::Face& face = mesh.face(f);
    const auto a = position->mapped_index(face[0]), b = position->mapped_index(face[1]),
               c = position->mapped_index(face[2]);
    if (a == b || b == c || a == c) ++degenerate;
  }
  return degenerate;
}

std::string DegenerateMessage(std::uint64_t faces) {
  return std::to_string(faces) +
         " zero-area triangle(s) with two corners at one position are not in the Draco data "
         "(its encoder drops them); a plain .glb (--no-draco) keeps them";
}

void AddSubmeshName(model::Asset& asset, std::uint16_t index, std::string name) {
  if (!asset.submesh_names) asset.submesh_names.emplace();
  asset.submesh_names->push_back({index, std::move(name)});
}

}  // namespace meshpress::formats::draco_io
