// SPDX-License-Identifier: GPL-3.0-or-later
// .glb through Draco's Scene and GltfEncoder (the glTF document, materials, nodes, plain
// accessors) and GltfDecoder (reading). The Draco bitstreams of compressed primitives are
// encoded here with draco::ExpertEncoder on one explicit grid for the whole scene: Draco
// 1.5.5's glTF encoder quantizes each mesh in its own box and has no grid mode ("Grid
// quantization not implemented yet"), which would open cracks between submeshes.
#include <draco/compression/decode.h>
#include <draco/compression/expert_encode.h>
#include <draco/io/gltf_decoder.h>
#include <draco/io/gltf_encoder.h>
#include <draco/material/material.h>
#include <draco/mesh/mesh.h>
#include <draco/scene/scene.h>
#include <draco/texture/texture.h>
#include <draco/texture/texture_map.h>
#include <draco/texture/texture_transform.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "formats/gltf/glb_check.h"
#include "formats/gltf/gltf.h"
#include "src/model/bounds.h"

namespace meshpress::formats::gltf {
namespace {

using Json = nlohmann::ordered_json;

// The scene's quantization grid: origin on a multiple of the spacing, 2^bits - 1 cells.
struct Grid {
  int bits = 11;
  float lo[3] = {0, 0, 0};
  float hi[3] = {0, 0, 0};
};

Result<Grid> SceneGrid(const std::vector<draco_io::SubmeshMesh>& parts, double spacing,
                       double max_error) {
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  for (const draco_io::SubmeshMesh& p : parts) {
    const draco::PointAttribute* pos =
        p.mesh->GetNamedAttribute(draco::GeometryAttribute::POSITION);
    for (std::uint32_t i = 0; i < p.mesh->num_points(); ++i) {
      float x[3];
      pos->GetValue(draco::AttributeValueIndex(i), x);
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], static_cast<double>(x[k]));
        hi[k] = std::max(hi[k], static_cast<double>(x[k]));
      }
    }
  }
  Grid g;
  double extent = 0;
  double origin[3];
  for (int k = 0; k < 3; ++k) {
    origin[k] = std::floor(lo[k] / spacing) * spacing;
    extent = std::max(extent, hi[k] - origin[k]);
  }
  g.bits = 1;
  while (g.bits <= 30 && std::ldexp(1.0, g.bits) - 1 < std::ceil(extent / spacing)) ++g.bits;
  if (g.bits > 30)
    return Status(ErrorCode::kUnsupported,
                  "a largest position error of " + std::to_string(max_error) +
                      " needs more than 30 quantization bits for this model's extent")
        .About(Setting::kMaxError);
  const double range = spacing * (std::ldexp(1.0, g.bits) - 1);
  for (int k = 0; k < 3; ++k) {
    g.lo[k] = static_cast<float>(origin[k]);
    g.hi[k] = static_cast<float>(origin[k] + range);
  }
  return g;
}

// The GLB's JSON chunk and binary chunk.
struct GlbChunks {
  std::string json;
  std::span<const std::uint8_t> bin;
};

std::optional<GlbChunks> SplitGlb(std::span<const std::uint8_t> glb) {
  auto u32 = [&](std::size_t at) {
    return static_cast<std::uint32_t>(glb[at]) | static_cast<std::uint32_t>(glb[at + 1]) << 8 |
           static_cast<std::uint32_t>(glb[at + 2]) << 16 |
           static_cast<std::uint32_t>(glb[at + 3]) << 24;
  };
  if (glb.size() < 20 || u32(16) != 0x4E4F534Au) return std::nullopt;
  const std::size_t json_len = u32(12);
  if (20 + json_len > glb.size()) return std::nullopt;
  GlbChunks c;
  c.json.assign(reinterpret_cast<const char*>(glb.data() + 20), json_len);
  const std::size_t at = 20 + json_len;
  if (at + 8 <= glb.size() && u32(at + 4) == 0x004E4942u) {
    const std::size_t bin_len = u32(at);
    if (at + 8 + bin_len <= glb.size()) c.bin = glb.subspan(at + 8, bin_len);
  }
  return c;
}

std::vector<std::uint8_t> JoinGlb(std::string json, std::span<const std::uint8_t> bin) {
  while (json.size() % 4) json.push_back(' ');
  std::vector<std::uint8_t> out;
  auto put = [&](std::uint32_t v) {
    for (int k = 0; k < 4; ++k) out.push_back(static_cast<std::uint8_t>(v >> (8 * k)));
  };
  const std::size_t bin_padded = (bin.size() + 3) / 4 * 4;
  const std::size_t total = 12 + 8 + json.size() + (bin.empty() ? 0 : 8 + bin_padded);
  out.reserve(total);
  put(0x46546C67u);  // "glTF"
  put(2);
  put(static_cast<std::uint32_t>(total));
  put(static_cast<std::uint32_t>(json.size()));
  put(0x4E4F534Au);  // "JSON"
  out.insert(out.end(), json.begin(), json.end());
  if (!bin.empty()) {
    put(static_cast<std::uint32_t>(bin_padded));
    put(0x004E4942u);  // "BIN\0"
    out.insert(out.end(), bin.begin(), bin.end());
    out.resize(total, 0);
  }
  return out;
}

// The exact texture coordinates of a plain file: the encoder writes 1 - v of the mesh's
// values, and float(1 - float(1 - v)) is not always v.
using ExactUvs = std::vector<std::vector<std::vector<float>>>;  // mesh, set, u v per point

void FixTexcoords(Json& doc, std::vector<std::uint8_t>& bin, const ExactUvs& exact_uvs) {
  std::size_t mesh_index = 0;
  for (auto& mesh : doc["meshes"]) {
    if (mesh_index >= exact_uvs.size()) break;
    const auto& sets = exact_uvs[mesh_index++];
    auto& attributes = mesh["primitives"][0]["attributes"];
    for (std::size_t set = 0; set < sets.size(); ++set) {
      const std::string key = "TEXCOORD_" + std::to_string(set);
      if (!attributes.contains(key)) continue;
      const auto& accessor = doc["accessors"][attributes[key].get<std::size_t>()];
      const auto& view = doc["bufferViews"][accessor["bufferView"].get<std::size_t>()];
      const std::size_t offset =
          view.value("byteOffset", std::size_t{0}) + accessor.value("byteOffset", std::size_t{0});
      const std::size_t stride = view.value("byteStride", std::size_t{8});
      const std::size_t count = accessor["count"].get<std::size_t>();
      if (count * 2 != sets[set].size() || offset + (count - 1) * stride + 8 > bin.size())
        continue;  // not the layout we know: leave the encoder's values
      for (std::size_t i = 0; i < count; ++i)
        std::memcpy(bin.data() + offset + i * stride, sets[set].data() + 2 * i, 8);
    }
  }
}

// The shortest decimal that reads back as `f` (a double nlohmann prints short).
double ShortFloat(float f) {
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, f);
  return std::strtod(std::string(buf, r.ptr).c_str(), nullptr);
}

// Leaves out what glTF defaults anyway (primitive mode 4, white base colour, black emission,
// opaque) and writes accessor bounds as their shortest float text.
void Trim(Json& doc) {
  for (auto& mesh : doc["meshes"])
    for (auto& prim : mesh["primitives"])
      if (prim.value("mode", 4) == 4) prim.erase("mode");
  for (auto& m : doc["materials"]) {
    if (m.contains("pbrMetallicRoughness")) {
      Json& pbr = m["pbrMetallicRoughness"];
      if (pbr.value("baseColorFactor", Json::array({1, 1, 1, 1})) == Json::array({1, 1, 1, 1}))
        pbr.erase("baseColorFactor");
      for (const char* factor : {"metallicFactor", "roughnessFactor"})
        if (pbr.value(factor, 1.0) == 1.0) pbr.erase(factor);
      if (pbr.empty()) m.erase("pbrMetallicRoughness");
    }
    if (m.value("emissiveFactor", Json::array({0, 0, 0})) == Json::array({0, 0, 0}))
      m.erase("emissiveFactor");
    if (m.value("alphaMode", std::string("OPAQUE")) == "OPAQUE") m.erase("alphaMode");
  }
  for (auto& a : doc["accessors"])
    for (const char* key : {"min", "max"})
      if (a.contains(key) && a.value("componentType", 0) == 5126)
        for (auto& v : a[key]) v = ShortFloat(v.get<float>());
}

// Buffer view targets (the encoder leaves them out; validators hint at it).
void SetTargets(Json& doc) {
  for (auto& mesh : doc["meshes"])
    for (auto& prim : mesh["primitives"]) {
      auto target = [&](std::size_t accessor, int value) {
        auto& a = doc["accessors"][accessor];
        if (a.contains("bufferView"))
          doc["bufferViews"][a["bufferView"].get<std::size_t>()]["target"] = value;
      };
      if (prim.contains("indices")) target(prim["indices"].get<std::size_t>(), 34963);
      for (auto& [name, accessor] : prim["attributes"].items())
        target(accessor.get<std::size_t>(), 34962);
    }
}

// One primitive's Draco bitstream and what the accessors must say about it.
struct Compressed {
  std::vector<std::uint8_t> bytes;
  std::uint32_t points = 0, faces = 0;
  std::uint32_t degenerate = 0;  // faces with a vertex twice, which Draco does not encode
  float lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};  // of the decoded positions
  std::map<std::string, int> attribute_ids;    // glTF attribute name -> Draco unique id
};

Result<Compressed> Compress(draco::Mesh& mesh, const Grid& grid, int level) {
  Compressed c;
  int texcoord = 0;
  for (int i = 0; i < mesh.num_attributes(); ++i) {
    draco::PointAttribute* a = mesh.attribute(i);
    const int id = static_cast<int>(a->unique_id());
    switch (a->attribute_type()) {
      case draco::GeometryAttribute::POSITION:
        c.attribute_ids["POSITION"] = id;
        break;
      case draco::GeometryAttribute::NORMAL:
        c.attribute_ids["NORMAL"] = id;
        break;
      case draco::GeometryAttribute::COLOR:
        c.attribute_ids["COLOR_0"] = id;
        break;
      case draco::GeometryAttribute::TEX_COORD:
        c.attribute_ids["TEXCOORD_" + std::to_string(texcoord++)] = id;
        break;
      case draco::GeometryAttribute::TANGENT:
        // The bitstream has no tangent type: KHR_draco_mesh_compression maps it by id.
        c.attribute_ids["TANGENT"] = id;
        a->set_attribute_type(draco::GeometryAttribute::GENERIC);
        break;
      default:
        break;
    }
  }
  draco_io::Quantization q;
  q.position_bits = grid.bits;
  std::copy(grid.lo, grid.lo + 3, q.position_origin);
  q.position_range = grid.hi[0] - grid.lo[0];
  c.degenerate = static_cast<std::uint32_t>(draco_io::PrepareForEncoding(mesh, q));
  ASSIGN_OR_RETURN(draco_io::Encoded encoded, draco_io::Encode(mesh, q, level));
  c.points = encoded.points;
  c.faces = encoded.faces;
  c.bytes = std::move(encoded.bytes);
  // The decoded bounds, for POSITION's min/max.
  draco::DecoderBuffer in;
  in.Init(reinterpret_cast<const char*>(c.bytes.data()), c.bytes.size());
  auto decoded = draco::Decoder().DecodeMeshFromBuffer(&in);
  if (!decoded.ok())
    return Status(ErrorCode::kUnsupported,
                  "our Draco bitstream does not decode: " + decoded.status().error_msg_string());
  const draco::PointAttribute* pos =
      decoded.value()->GetNamedAttribute(draco::GeometryAttribute::POSITION);
  std::fill(c.lo, c.lo + 3, INFINITY);
  std::fill(c.hi, c.hi + 3, -INFINITY);
  for (std::uint32_t i = 0; i < decoded.value()->num_points(); ++i) {
    float x[3];
    pos->GetMappedValue(draco::PointIndex(i), x);
    for (int k = 0; k < 3; ++k) {
      c.lo[k] = std::min(c.lo[k], x[k]);
      c.hi[k] = std::max(c.hi[k], x[k]);
    }
  }
  return c;
}

// Turns the encoder's plain document into one whose primitives are the given bitstreams:
// accessors lose their data (count and type stay, as KHR_draco_mesh_compression wants),
// the binary chunk holds only the bitstreams.
Status UseCompressed(Json& doc, std::vector<std::uint8_t>& bin,
                     const std::vector<Compressed>& parts) {
  std::vector<std::uint8_t> out;
  Json views = Json::array();
  const Json old_views = doc.value("bufferViews", Json::array());
  std::size_t next = 0;
  for (auto& mesh : doc["meshes"])
    for (auto& prim : mesh["primitives"]) {
      if (next >= parts.size())
        return Status(ErrorCode::kUnsupported, "more glTF primitives than Draco meshes");
      const Compressed& c = parts[next++];
      views.push_back({{"buffer", 0}, {"byteOffset", out.size()}, {"byteLength", c.bytes.size()}});
      out.insert(out.end(), c.bytes.begin(), c.bytes.end());
      out.resize((out.size() + 3) / 4 * 4, 0);
      Json ext_attributes = Json::object();
      for (auto& [name, accessor] : prim["attributes"].items()) {
        auto id = c.attribute_ids.find(name);
        if (id == c.attribute_ids.end())
          return Status(ErrorCode::kUnsupported, "glTF attribute " + name + " has no Draco twin");
        ext_attributes[name] = id->second;
        Json& a = doc["accessors"][accessor.get<std::size_t>()];
        a.erase("bufferView");
        a.erase("byteOffset");
        a["count"] = c.points;
        if (name == "POSITION") {
          a["min"] = {c.lo[0], c.lo[1], c.lo[2]};
          a["max"] = {c.hi[0], c.hi[1], c.hi[2]};
        }
      }
      if (prim.contains("indices")) {
        Json& a = doc["accessors"][prim["indices"].get<std::size_t>()];
        a.erase("bufferView");
        a.erase("byteOffset");
        a["count"] = std::uint64_t{c.faces} * 3;
        a["componentType"] = c.points <= 0xFF ? 5121 : c.points <= 0xFFFF ? 5123 : 5125;
      }
      prim["extensions"]["KHR_draco_mesh_compression"] = {{"bufferView", views.size() - 1},
                                                          {"attributes", ext_attributes}};
    }
  // The images keep their bytes: copied after the bitstreams, their views renumbered.
  if (doc.contains("images"))
    for (auto& image : doc["images"]) {
      if (!image.contains("bufferView")) continue;
      const std::size_t view = image["bufferView"].get<std::size_t>();
      if (view >= old_views.size())
        return Status(ErrorCode::kUnsupported,
                      "a glTF image names a buffer view that is not there");
      const std::size_t offset = old_views[view].value("byteOffset", std::size_t{0});
      const std::size_t length = old_views[view]["byteLength"].get<std::size_t>();
      if (offset > bin.size() || length > bin.size() - offset)
        return Status(ErrorCode::kUnsupported, "a glTF image's bytes are past the buffer");
      views.push_back({{"buffer", 0}, {"byteOffset", out.size()}, {"byteLength", length}});
      out.insert(out.end(), bin.begin() + static_cast<std::ptrdiff_t>(offset),
                 bin.begin() + static_cast<std::ptrdiff_t>(offset + length));
      out.resize((out.size() + 3) / 4 * 4, 0);
      image["bufferView"] = views.size() - 1;
    }
  doc["bufferViews"] = views;
  doc["buffers"] = Json::array({{{"byteLength", out.size()}}});
  for (const char* key : {"extensionsUsed", "extensionsRequired"}) {
    Json list = doc.value(key, Json::array());
    if (std::find(list.begin(), list.end(), "KHR_draco_mesh_compression") == list.end())
      list.push_back("KHR_draco_mesh_compression");
    doc[key] = list;
  }
  bin = std::move(out);
  return Status();
}

// Draco's encoder pads each image's buffer view to 4 bytes, so a view ends with up to 3
// bytes that are not the image's: each view is cut back to the image it holds, whose bytes
// are kept exactly (PNG and JPEG are embedded as they are).
void ExactImageViews(Json& doc, const std::vector<std::uint8_t>& bin,
                     const model::WebMaterials& all) {
  if (!doc.contains("images") || !doc.contains("bufferViews")) return;
  for (const Json& image : doc["images"]) {
    if (!image.contains("bufferView")) continue;
    Json& view = doc["bufferViews"][image["bufferView"].get<std::size_t>()];
    const std::size_t at = view.value("byteOffset", std::size_t{0});
    const std::size_t length = view["byteLength"].get<std::size_t>();
    if (at > bin.size() || length > bin.size() - at) continue;
    for (const model::WebImage& w : all.images)
      if (w.bytes.size() <= length && length - w.bytes.size() < 4 &&
          std::equal(w.bytes.begin(), w.bytes.end(),
                     bin.begin() + static_cast<std::ptrdiff_t>(at))) {
        view["byteLength"] = w.bytes.size();
        break;
      }
  }
}

draco::TextureMap::AxisWrappingMode WrapOf(int gl) {
  if (gl == 33071) return draco::TextureMap::CLAMP_TO_EDGE;
  if (gl == 33648) return draco::TextureMap::MIRRORED_REPEAT;
  return draco::TextureMap::REPEAT;
}

draco::TextureMap::FilterType FilterOf(int gl) {
  switch (gl) {
    case 9728:
      return draco::TextureMap::NEAREST;
    case 9729:
      return draco::TextureMap::LINEAR;
    case 9984:
      return draco::TextureMap::NEAREST_MIPMAP_NEAREST;
    case 9985:
      return draco::TextureMap::LINEAR_MIPMAP_NEAREST;
    case 9986:
      return draco::TextureMap::NEAREST_MIPMAP_LINEAR;
    case 9987:
      return draco::TextureMap::LINEAR_MIPMAP_LINEAR;
    default:
      return draco::TextureMap::UNSPECIFIED;
  }
}

// A texture slot of `web`: its image (one draco::Texture per image, in the material
// library's texture library, so that Draco's encoder writes each image once), sampler,
// texture coordinate set and KHR_texture_transform.
Status SetSlot(const model::WebTextureRef& ref, draco::TextureMap::Type type,
               const model::WebMaterials& all, draco::Scene& scene,
               std::vector<draco::Texture*>& textures, draco::Material& m) {
  if (ref.image >= all.images.size()) return Status::Ok();  // no file: the slot stays empty
  if (textures.size() < all.images.size()) textures.resize(all.images.size(), nullptr);
  if (textures[ref.image] == nullptr) {
    const model::WebImage& image = all.images[ref.image];
    auto texture = std::make_unique<draco::Texture>();
    draco::SourceImage& source = texture->source_image();
    source.set_filename(image.name);
    source.set_mime_type(image.mime_type);
    source.MutableEncodedData() = image.bytes;
    textures[ref.image] = texture.get();
    scene.GetMaterialLibrary().MutableTextureLibrary().PushTexture(std::move(texture));
  }
  draco::TextureTransform transform;
  if (ref.transform) {
    transform.set_offset(ref.transform->offset);
    transform.set_rotation(ref.transform->rotation);
    transform.set_scale(ref.transform->scale);
  }
  const draco::TextureMap::WrappingMode wrap(WrapOf(ref.sampler.wrap_s),
                                             WrapOf(ref.sampler.wrap_t));
  const draco::Status st =
      m.SetTextureMap(textures[ref.image], type, wrap, FilterOf(ref.sampler.min_filter),
                      FilterOf(ref.sampler.mag_filter), transform, static_cast<int>(ref.tex_coord));
  if (!st.ok())
    return Status(ErrorCode::kProcessing, "Draco refuses a texture of material '" + m.GetName() +
                                              "': " + st.error_msg_string());
  return Status::Ok();
}

// The factors, flags and textures of a publish material (model::WebMaterial).
Status SetWebMaterial(const model::WebMaterial& w, const model::WebMaterials& all,
                      draco::Scene& scene, std::vector<draco::Texture*>& textures,
                      draco::Material& m) {
  m.SetColorFactor(
      draco::Vector4f(static_cast<float>(w.base_colour[0]), static_cast<float>(w.base_colour[1]),
                      static_cast<float>(w.base_colour[2]), static_cast<float>(w.base_colour[3])));
  m.SetMetallicFactor(static_cast<float>(w.metallic));
  m.SetRoughnessFactor(static_cast<float>(w.roughness));
  m.SetEmissiveFactor(draco::Vector3f(static_cast<float>(w.emissive[0]),
                                      static_cast<float>(w.emissive[1]),
                                      static_cast<float>(w.emissive[2])));
  m.SetDoubleSided(w.double_sided);
  m.SetUnlit(w.unlit);
  if (w.alpha_mode == model::AlphaMode::kMask) {
    m.SetTransparencyMode(draco::Material::TransparencyMode::TRANSPARENCY_MASK);
    m.SetAlphaCutoff(static_cast<float>(w.alpha_cutoff));
  } else if (w.alpha_mode == model::AlphaMode::kBlend) {
    m.SetTransparencyMode(draco::Material::TransparencyMode::TRANSPARENCY_BLEND);
  }
  using T = draco::TextureMap;
  const std::pair<const std::optional<model::WebTextureRef>*, T::Type> slots[] = {
      {&w.base_colour_texture, T::COLOR},
      {&w.emissive_texture, T::EMISSIVE},
      {&w.normal_texture, T::NORMAL_TANGENT_SPACE},
      {&w.metal_roughness_texture, T::METALLIC_ROUGHNESS},
      {&w.occlusion_texture, T::AMBIENT_OCCLUSION}};
  for (const auto& [slot, type] : slots)
    if (*slot) RETURN_IF_ERROR(SetSlot(**slot, type, all, scene, textures, m));
  return Status::Ok();
}

}  // namespace

Result<std::vector<std::uint8_t>> Write(const model::Asset& asset,
                                        const draco_io::WebWriteOptions& options,
                                        Diagnostics& diag) {
  // Draco's glTF encoder writes 1 - v of its meshes' texture coordinates (Draco keeps them
  // with the origin at the bottom), and glTF shares Ogre's top-left origin: flip here.
  ASSIGN_OR_RETURN(std::vector<draco_io::SubmeshMesh> parts,
                   draco_io::ToDracoMeshes(asset, draco_io::VOrigin::kFlipped, ".glb", diag));
  if (parts.empty()) return Status(ErrorCode::kUnsupported, "no triangles to write to .glb");

  // Compressed: each primitive's bitstream on the scene's grid, from meshes as glTF has them
  // (no flip; the warnings were given above).
  std::vector<Compressed> compressed;
  if (options.compress) {
    Diagnostics again;
    ASSIGN_OR_RETURN(std::vector<draco_io::SubmeshMesh> raw,
                     draco_io::ToDracoMeshes(asset, draco_io::VOrigin::kAsIs, ".glb", again));
    const double max_error =
        options.max_error > 0 ? options.max_error : draco_io::DefaultMaxError(asset);
    ASSIGN_OR_RETURN(
        Grid grid,
        SceneGrid(raw, draco_io::GridSpacing(max_error > 0 ? max_error : 1e-6), max_error));
    std::uint64_t degenerate = 0;
    for (draco_io::SubmeshMesh& part : raw) {
      ASSIGN_OR_RETURN(Compressed c, Compress(*part.mesh, grid, options.compression_level));
      degenerate += c.degenerate;
      compressed.push_back(std::move(c));
    }
    if (degenerate) diag.Warn("degenerate_triangles", draco_io::DegenerateMessage(degenerate));
  }

  std::map<std::string, const model::EmbeddedMaterial*> defined;
  for (const model::EmbeddedMaterial& m : asset.materials) defined.emplace(m.name, &m);

  draco::Scene scene;
  std::vector<draco::Texture*> textures;  // one per WebMaterials image, made when first used
  std::map<std::string, int> material_index;
  ExactUvs exact_uvs;
  for (draco_io::SubmeshMesh& part : parts) {
    auto& sets = exact_uvs.emplace_back();  // the exact values, un-flipped
    for (int t = 0; t < part.mesh->NumNamedAttributes(draco::GeometryAttribute::TEX_COORD); ++t) {
      const draco::PointAttribute* a =
          part.mesh->GetNamedAttribute(draco::GeometryAttribute::TEX_COORD, t);
      auto& values = sets.emplace_back();
      for (std::uint32_t i = 0; i < part.mesh->num_points(); ++i) {
        float uv[2];
        a->GetMappedValue(draco::PointIndex(i), uv);
        values.push_back(uv[0]);
        values.push_back(part.exact_v.empty() ? uv[1] : part.exact_v[t][i]);
      }
    }
    auto [it, added] =
        material_index.try_emplace(part.material, static_cast<int>(material_index.size()));
    if (added) {
      draco::Material* m = scene.GetMaterialLibrary().MutableMaterial(it->second);
      m->SetName(part.material);
      m->SetMetallicFactor(0.0f);  // Ogre's fixed-function materials are not metals
      m->SetRoughnessFactor(1.0f);
      const model::WebMaterial* web =
          options.materials != nullptr ? options.materials->Find(part.material) : nullptr;
      auto d = defined.find(part.material);
      if (web != nullptr) {
        RETURN_IF_ERROR(SetWebMaterial(*web, *options.materials, scene, textures, *m));
      } else if (d != defined.end() && d->second->diffuse) {
        const auto& c = *d->second->diffuse;
        m->SetColorFactor(draco::Vector4f(c[0], c[1], c[2], 1.0f));
      }
    }
    part.mesh->SetCompressionEnabled(false);
    const draco::MeshIndex mi = scene.AddMesh(std::move(part.mesh));
    const draco::MeshGroupIndex gi = scene.AddMeshGroup();
    draco::MeshGroup* group = scene.GetMeshGroup(gi);
    group->SetName(part.name);
    group->AddMeshInstance(draco::MeshGroup::MeshInstance(mi, it->second));
    const draco::SceneNodeIndex ni = scene.AddNode();
    scene.GetNode(ni)->SetName(part.name);
    scene.GetNode(ni)->SetMeshGroupIndex(gi);
    scene.AddRootNodeIndex(ni);
  }

  draco::GltfEncoder encoder;
  draco::EncoderBuffer buffer;
  draco::Status st = encoder.EncodeToBuffer(scene, &buffer);
  if (!st.ok())
    return Status(ErrorCode::kUnsupported, "Draco glTF encoder: " + st.error_msg_string());
  const std::span<const std::uint8_t> plain(reinterpret_cast<const std::uint8_t*>(buffer.data()),
                                            buffer.size());
  std::optional<GlbChunks> chunks = SplitGlb(plain);
  if (!chunks) return Status(ErrorCode::kUnsupported, "the Draco glTF encoder wrote no GLB");
  Json doc = Json::parse(chunks->json, nullptr, false);
  if (doc.is_discarded() || !doc.contains("meshes"))
    return Status(ErrorCode::kUnsupported, "the Draco glTF encoder wrote unexpected JSON");
  doc["asset"]["generator"] = "meshpress " MESHPRESS_VERSION_STRING;  // not "draco_decoder"
  std::vector<std::uint8_t> bin(chunks->bin.begin(), chunks->bin.end());
  if (options.compress) {
    RETURN_IF_ERROR(UseCompressed(doc, bin, compressed));
  } else {
    FixTexcoords(doc, bin, exact_uvs);
    SetTargets(doc);
  }
  if (options.materials != nullptr) ExactImageViews(doc, bin, *options.materials);
  Trim(doc);
  return JoinGlb(doc.dump(), bin);
}

namespace {

std::uint32_t LoadU32(std::span<const std::uint8_t> b, std::size_t at) {
  return static_cast<std::uint32_t>(b[at]) | static_cast<std::uint32_t>(b[at + 1]) << 8 |
         static_cast<std::uint32_t>(b[at + 2]) << 16 | static_cast<std::uint32_t>(b[at + 3]) << 24;
}
void StoreU32(std::vector<std::uint8_t>& b, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) b.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

// Every "...Texture" member (a texture reference), recursively.
void DropTextureRefs(Json& j) {
  if (!j.is_object()) return;
  for (auto it = j.begin(); it != j.end();) {
    if (it.key().ends_with("Texture")) {
      it = j.erase(it);
    } else {
      DropTextureRefs(it.value());
      ++it;
    }
  }
}

// The .glb without its images, textures and samplers, for Draco's glTF decoder. Debian's
// libdraco 1.5.5 was built against another tinygltf than the libtinygltf-dev headers its
// own headers make us compile with: the decoder's tinygltf::Model then holds samplers of
// another layout, whose destruction (inline, in our code) frees garbage. The reader needs
// the geometry and the material names only. `glb` has passed CheckGlb.
std::vector<std::uint8_t> WithoutTextures(std::span<const std::uint8_t> glb) {
  const std::size_t json_len = LoadU32(glb, 12);
  Json doc =
      Json::parse(glb.begin() + 20, glb.begin() + 20 + static_cast<std::ptrdiff_t>(json_len));
  if (!doc.contains("images") && !doc.contains("textures") && !doc.contains("samplers"))
    return {glb.begin(), glb.end()};
  doc.erase("images");
  doc.erase("textures");
  doc.erase("samplers");
  if (doc.contains("materials"))
    for (Json& m : doc["materials"]) DropTextureRefs(m);
  std::string text = doc.dump();
  text.resize((text.size() + 3) / 4 * 4, ' ');
  std::vector<std::uint8_t> out;
  out.insert(out.end(), glb.begin(), glb.begin() + 8);
  const std::size_t rest = glb.size() - (20 + json_len);  // the BIN chunk, as it was
  StoreU32(out, static_cast<std::uint32_t>(12 + 8 + text.size() + rest));
  StoreU32(out, static_cast<std::uint32_t>(text.size()));
  StoreU32(out, 0x4E4F534Au);  // "JSON"
  out.insert(out.end(), text.begin(), text.end());
  out.insert(out.end(), glb.begin() + 20 + static_cast<std::ptrdiff_t>(json_len), glb.end());
  return out;
}

}  // namespace

Result<model::Asset> Read(std::span<const std::uint8_t> bytes, Diagnostics& diag) {
  (void)diag;
  RETURN_IF_ERROR(CheckGlb(bytes));
  const std::vector<std::uint8_t> geometry = WithoutTextures(bytes);
  draco::DecoderBuffer buffer;
  buffer.Init(reinterpret_cast<const char*>(geometry.data()), geometry.size());
  draco::GltfDecoder decoder;
  auto decoded = decoder.DecodeFromBufferToScene(&buffer);
  if (!decoded.ok())
    return InvalidInput("Draco glTF decoder: " + decoded.status().error_msg_string());
  const draco::Scene& scene = *decoded.value();

  model::Asset asset;
  asset.source.format = "glb";
  std::map<std::string, bool> material_seen;
  std::function<Status(draco::SceneNodeIndex, const Eigen::Matrix4d&)> visit =
      [&](draco::SceneNodeIndex ni, const Eigen::Matrix4d& parent) -> Status {
    const draco::SceneNode* node = scene.GetNode(ni);
    const Eigen::Matrix4d world = parent * node->GetTrsMatrix().ComputeTransformationMatrix();
    if (node->GetMeshGroupIndex() != draco::kInvalidMeshGroupIndex) {
      const draco::MeshGroup* group = scene.GetMeshGroup(node->GetMeshGroupIndex());
      const bool identity = world.isIdentity(0);
      for (int k = 0; k < group->NumMeshInstances(); ++k) {
        const auto& instance = group->GetMeshInstance(k);
        const draco::Material* mat =
            scene.GetMaterialLibrary().GetMaterial(instance.material_index);
        std::string material_name = mat ? mat->GetName() : "";
        ASSIGN_OR_RETURN(
            model::SubMesh sm,
            draco_io::FromDracoMesh(scene.GetMesh(instance.mesh_index), draco_io::VOrigin::kFlipped,
                                    identity ? nullptr : world.data(), material_name));
        std::string name = !group->GetName().empty() ? group->GetName() : node->GetName();
        if (!name.empty())
          draco_io::AddSubmeshName(asset, static_cast<std::uint16_t>(asset.submeshes.size()), name);
        if (mat && !material_seen[material_name]) {
          material_seen[material_name] = true;
          model::EmbeddedMaterial& m = asset.materials.emplace_back();
          m.name = material_name;
          const draco::Vector4f c = mat->GetColorFactor();
          m.diffuse = std::array<Float32, 3>{Float32(c[0]), Float32(c[1]), Float32(c[2])};
        }
        asset.submeshes.push_back(std::move(sm));
      }
    }
    for (int c = 0; c < node->NumChildren(); ++c) RETURN_IF_ERROR(visit(node->Child(c), world));
    return Status();
  };
  for (int r = 0; r < scene.NumRootNodes(); ++r)
    RETURN_IF_ERROR(visit(scene.GetRootNodeIndex(r), Eigen::Matrix4d::Identity()));
  asset.bounds =
      model::ComputeBounds(asset, model::BoundsArithmetic::kDouble).value_or(model::Bounds{});
  return asset;
}

}  // namespace meshpress::formats::gltf
