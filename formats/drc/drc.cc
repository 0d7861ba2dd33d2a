// SPDX-License-Identifier: GPL-3.0-or-later
// .drc: all submeshes in one Draco mesh with a MATERIAL attribute, on one position grid.
#include "formats/drc/drc.h"

#include <draco/attributes/geometry_attribute.h>
#include <draco/attributes/point_attribute.h>
#include <draco/compression/decode.h>
#include <draco/compression/encode.h>
#include <draco/compression/expert_encode.h>
#include <draco/mesh/mesh.h>
#include <draco/metadata/geometry_metadata.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>

#include "src/model/bounds.h"

namespace meshpress::formats::drc {
namespace {

using draco::GeometryAttribute;

constexpr char kMetaPrefix[] = "meshpress:submesh:";
constexpr char kSubmeshAttribute[] = "meshpress:submesh";
// Draco's bitstream has no tangent type (its decoder gives GENERIC): named in the metadata.
constexpr char kTangentAttribute[] = "meshpress:tangent";

std::string MetaKey(std::size_t k, const char* what) {
  return kMetaPrefix + std::to_string(k) + ":" + what;
}

// One attribute of the combined mesh: a type and its ordinal (the n-th TEX_COORD).
struct Slot {
  GeometryAttribute::Type type;
  int ordinal;
  int components;
  draco::DataType data_type;
  bool normalized;
};

}  // namespace

Result<std::vector<std::uint8_t>> Write(const model::Asset& asset,
                                        const draco_io::WebWriteOptions& options,
                                        Diagnostics& diag) {
  ASSIGN_OR_RETURN(std::vector<draco_io::SubmeshMesh> parts,
                   draco_io::ToDracoMeshes(asset, draco_io::VOrigin::kAsIs, ".drc", diag));
  if (parts.empty()) return Status(ErrorCode::kUnsupported, "no triangles to write to .drc");

  // The attribute slots: every (type, ordinal) some part has, with the first part's layout
  // (a colour stored as bytes in one part and floats in another becomes floats).
  std::vector<Slot> slots;
  for (const draco_io::SubmeshMesh& p : parts) {
    std::map<GeometryAttribute::Type, int> ordinal;
    for (int i = 0; i < p.mesh->num_attributes(); ++i) {
      const draco::PointAttribute* a = p.mesh->attribute(i);
      const int o = ordinal[a->attribute_type()]++;
      auto it = std::find_if(slots.begin(), slots.end(), [&](const Slot& s) {
        return s.type == a->attribute_type() && s.ordinal == o;
      });
      if (it == slots.end())
        slots.push_back(
            {a->attribute_type(), o, a->num_components(), a->data_type(), a->normalized()});
      else if (it->data_type != a->data_type()) {
        it->data_type = draco::DT_FLOAT32;
        it->normalized = false;
      }
    }
  }
  std::uint32_t total = 0;
  for (const draco_io::SubmeshMesh& p : parts) total += p.mesh->num_points();

  draco::Mesh mesh;
  mesh.set_num_points(total);
  for (const Slot& s : slots) {
    GeometryAttribute ga;
    const int size = static_cast<int>(draco::DataTypeLength(s.data_type)) * s.components;
    ga.Init(s.type, nullptr, static_cast<std::uint8_t>(s.components), s.data_type, s.normalized,
            size, 0);
    const int id = mesh.AddAttribute(ga, true, total);
    draco::PointAttribute* dst = mesh.attribute(id);
    std::uint32_t base = 0;
    std::vector<std::uint8_t> zero(static_cast<std::size_t>(size), 0);
    for (const draco_io::SubmeshMesh& p : parts) {
      const draco::PointAttribute* src = p.mesh->GetNamedAttribute(s.type, s.ordinal);
      if (src == nullptr)
        diag.Warn("vertex_elements", "submesh " + std::to_string(p.submesh) + " has no " +
                                         GeometryAttribute::TypeToString(s.type) + " " +
                                         std::to_string(s.ordinal) +
                                         ", which other submeshes have; .drc stores zeros for it");
      for (std::uint32_t v = 0; v < p.mesh->num_points(); ++v) {
        const draco::AttributeValueIndex to(base + v);
        if (src == nullptr) {
          dst->SetAttributeValue(to, zero.data());
        } else if (src->data_type() == s.data_type) {
          dst->SetAttributeValue(to, src->GetAddress(src->mapped_index(draco::PointIndex(v))));
        } else {
          float x[4] = {0, 0, 0, 1};
          src->ConvertValue<float>(src->mapped_index(draco::PointIndex(v)),
                                   static_cast<std::int8_t>(s.components), x);
          if (src->data_type() == draco::DT_UINT8 && src->normalized())
            for (float& c : x) c /= 255.0f;
          dst->SetAttributeValue(to, x);
        }
      }
      base += p.mesh->num_points();
    }
  }
  {  // The part number of each point. Draco's bitstream has no MATERIAL type (the encoder
     // stores it as GENERIC), so it is a GENERIC attribute named in its metadata.
    GeometryAttribute ga;
    ga.Init(GeometryAttribute::GENERIC, nullptr, 1, draco::DT_UINT16, false, 2, 0);
    const int id = mesh.AddAttribute(ga, true, total);
    draco::PointAttribute* dst = mesh.attribute(id);
    std::uint32_t base = 0;
    for (std::size_t k = 0; k < parts.size(); ++k) {
      const std::uint16_t value = static_cast<std::uint16_t>(k);
      for (std::uint32_t v = 0; v < parts[k].mesh->num_points(); ++v)
        dst->SetAttributeValue(draco::AttributeValueIndex(base + v), &value);
      base += parts[k].mesh->num_points();
    }
  }
  if (parts.size() > 65535)
    return Status(ErrorCode::kUnsupported, "more than 65535 submeshes for one .drc mesh");
  std::uint32_t base = 0;
  for (const draco_io::SubmeshMesh& p : parts) {
    for (draco::FaceIndex f(0); f < p.mesh->num_faces(); ++f) {
      const draco::Mesh::Face& face = p.mesh->face(f);
      mesh.AddFace({draco::PointIndex(face[0].value() + base),
                    draco::PointIndex(face[1].value() + base),
                    draco::PointIndex(face[2].value() + base)});
    }
    base += p.mesh->num_points();
  }
  auto metadata = std::make_unique<draco::GeometryMetadata>();
  mesh.AddMetadata(std::move(metadata));
  {
    auto att_metadata = std::make_unique<draco::AttributeMetadata>();
    att_metadata->AddEntryString("name", kSubmeshAttribute);
    mesh.AddAttributeMetadata(mesh.GetNamedAttributeId(GeometryAttribute::GENERIC),
                              std::move(att_metadata));
  }
  if (const int tangent = mesh.GetNamedAttributeId(GeometryAttribute::TANGENT); tangent >= 0) {
    auto att_metadata = std::make_unique<draco::AttributeMetadata>();
    att_metadata->AddEntryString("name", kTangentAttribute);
    mesh.AddAttributeMetadata(tangent, std::move(att_metadata));
    mesh.attribute(tangent)->set_attribute_type(GeometryAttribute::GENERIC);
  }
  draco::GeometryMetadata* meta = mesh.metadata();
  for (std::size_t k = 0; k < parts.size(); ++k) {
    meta->AddEntryString(MetaKey(k, "name"), parts[k].name);
    meta->AddEntryString(MetaKey(k, "material"), parts[k].material);
  }

  // One grid: origin on a multiple of the spacing, enough bits for the whole extent.
  const double max_error =
      options.max_error > 0 ? options.max_error : draco_io::DefaultMaxError(asset);
  const double spacing = draco_io::GridSpacing(max_error > 0 ? max_error : 1e-6);
  const draco::PointAttribute* pos = mesh.GetNamedAttribute(GeometryAttribute::POSITION);
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  for (std::uint32_t i = 0; i < total; ++i) {
    float p[3];
    pos->GetValue(draco::AttributeValueIndex(i), p);
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], static_cast<double>(p[k]));
      hi[k] = std::max(hi[k], static_cast<double>(p[k]));
    }
  }
  float origin[3];
  double extent = 0;
  for (int k = 0; k < 3; ++k) {
    origin[k] = static_cast<float>(std::floor(lo[k] / spacing) * spacing);
    extent = std::max(extent, hi[k] - origin[k]);
  }
  int bits = 1;
  while (bits <= 30 && std::ldexp(1.0, bits) - 1 < std::ceil(extent / spacing)) ++bits;
  if (bits > 30)
    return Status(ErrorCode::kUnsupported,
                  "a largest position error of " + std::to_string(max_error) +
                      " needs more than 30 quantization bits for this model's extent")
        .About(Setting::kMaxError);
  const float range = static_cast<float>(spacing * (std::ldexp(1.0, bits) - 1));

  draco_io::Quantization q;
  q.position_bits = bits;
  std::copy(origin, origin + 3, q.position_origin);
  q.position_range = range;
  if (const std::uint64_t degenerate = draco_io::PrepareForEncoding(mesh, q))
    diag.Warn("degenerate_triangles", draco_io::DegenerateMessage(degenerate));
  ASSIGN_OR_RETURN(draco_io::Encoded encoded, draco_io::Encode(mesh, q, options.compression_level));
  return std::move(encoded.bytes);
}

Result<model::Asset> Read(std::span<const std::uint8_t> bytes, Diagnostics& diag) {
  (void)diag;
  draco::DecoderBuffer buffer;
  buffer.Init(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  auto type = draco::Decoder::GetEncodedGeometryType(&buffer);
  if (!type.ok())
    return InvalidInput("not a Draco file: " + type.status().error_msg_string(), "offset 0x0");
  if (type.value() != draco::TRIANGULAR_MESH)
    return InvalidInput("the Draco file holds a point cloud, not a triangle mesh", "offset 0x0");
  draco::Decoder decoder;
  auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
  if (!decoded.ok()) return InvalidInput("Draco decoder: " + decoded.status().error_msg_string());
  draco::Mesh& decoded_mesh = *decoded.value();
  if (const int tangent = decoded_mesh.GetAttributeIdByMetadataEntry("name", kTangentAttribute);
      tangent >= 0) {
    // A copy, so that the mesh's index of named attributes learns the type.
    auto copy = std::make_unique<draco::PointAttribute>();
    copy->CopyFrom(*decoded_mesh.attribute(tangent));
    copy->set_attribute_type(GeometryAttribute::TANGENT);
    decoded_mesh.SetAttribute(tangent, std::move(copy));
  }
  const draco::Mesh& mesh = decoded_mesh;

  ASSIGN_OR_RETURN(model::SubMesh all,
                   draco_io::FromDracoMesh(mesh, draco_io::VOrigin::kAsIs, nullptr, ""));
  model::Asset asset;
  asset.source.format = "drc";
  asset.shared_geometry = std::move(*all.geometry);
  const int material_id = mesh.GetAttributeIdByMetadataEntry("name", kSubmeshAttribute);
  const draco::PointAttribute* material = material_id >= 0
                                              ? mesh.attribute(material_id)
                                              : mesh.GetNamedAttribute(GeometryAttribute::MATERIAL);
  const draco::GeometryMetadata* metadata = mesh.GetMetadata();
  // Faces grouped by the submesh value of their first corner, submeshes in value order.
  auto value_of = [&](std::size_t f) {
    std::uint32_t value = 0;
    if (material)
      material->ConvertValue<std::uint32_t>(
          material->mapped_index(draco::PointIndex(all.index.indices[f * 3])), 1, &value);
    return value;
  };
  std::map<std::uint32_t, std::vector<std::uint32_t>> faces_of;
  for (std::size_t f = 0; f * 3 < all.index.indices.size(); ++f) {
    std::vector<std::uint32_t>& idx = faces_of[value_of(f)];
    idx.insert(idx.end(), all.index.indices.begin() + static_cast<std::ptrdiff_t>(f * 3),
               all.index.indices.begin() + static_cast<std::ptrdiff_t>(f * 3 + 3));
  }
  for (auto& [value, indices] : faces_of) {
    model::SubMesh& sm = asset.submeshes.emplace_back();
    sm.use_shared_vertices = true;
    sm.index.is_32bit = all.index.is_32bit;
    sm.index.indices = std::move(indices);
    std::string name, mat;
    if (metadata && metadata->GetEntryString(MetaKey(value, "material"), &mat)) sm.material = mat;
    if (metadata && metadata->GetEntryString(MetaKey(value, "name"), &name))
      draco_io::AddSubmeshName(asset, static_cast<std::uint16_t>(asset.submeshes.size() - 1), name);
  }
  asset.bounds =
      model::ComputeBounds(asset, model::BoundsArithmetic::kDouble).value_or(model::Bounds{});
  return asset;
}

}  // namespace meshpress::formats::drc
