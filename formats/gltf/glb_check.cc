// SPDX-License-Identifier: GPL-3.0-or-later
// Structural checks of a .glb before Draco's glTF decoder sees it. That decoder trusts the
// file: an index beyond its accessors, a view beyond its buffer or a node cycle makes it read
// out of bounds or recurse forever (found by fuzzing). Here every reference and byte range it
// follows is checked first, so bad input is an error, never a crash.
//
// Compressed primitives are decoded here once more: tinygltf, inside Draco's glTF decoder,
// decodes each KHR_draco_mesh_compression bitstream and then looks the extension's attribute
// ids up without checking that they exist, sizes the decoded data by the accessor's component
// type but gives it the Draco attribute's stride, writes indices in the accessor's type
// (truncating them), and skips a view it has decoded before. So the ids, the accessors'
// shapes and the views are checked against the decoded mesh.
#include "formats/gltf/glb_check.h"

#include <draco/compression/decode.h>
#include <draco/mesh/mesh.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <nlohmann/json.hpp>
#include <set>
#include <vector>

namespace meshpress::formats::gltf {
namespace {

using Json = nlohmann::json;

std::uint32_t U32(std::span<const std::uint8_t> b, std::size_t at) {
  return static_cast<std::uint32_t>(b[at]) | static_cast<std::uint32_t>(b[at + 1]) << 8 |
         static_cast<std::uint32_t>(b[at + 2]) << 16 | static_cast<std::uint32_t>(b[at + 3]) << 24;
}

Status Bad(const std::string& what) { return InvalidInput("invalid glTF: " + what); }

// `j[key]` as an index below `limit` (absent is fine when !required).
Status Index(const Json& j, const char* key, std::size_t limit, const std::string& where,
             bool required = false) {
  if (!j.is_object() || !j.contains(key)) {
    if (required) return Bad(where + " has no " + key);
    return Status::Ok();
  }
  const Json& v = j[key];
  if (!v.is_number_unsigned() || v.get<std::uint64_t>() >= limit)
    return Bad(where + "." + key + " is not an index below " + std::to_string(limit));
  return Status::Ok();
}

std::uint64_t UInt(const Json& j, const char* key, std::uint64_t fallback = 0) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_number_unsigned()) return fallback;
  return j[key].get<std::uint64_t>();
}

std::size_t Count(const Json& doc, const char* key) {
  return doc.contains(key) && doc[key].is_array() ? doc[key].size() : 0;
}

int Components(const std::string& type) {
  if (type == "SCALAR") return 1;
  if (type == "VEC2") return 2;
  if (type == "VEC3") return 3;
  if (type == "VEC4" || type == "MAT2") return 4;
  if (type == "MAT3") return 9;
  if (type == "MAT4") return 16;
  return 0;
}

int ComponentBytes(std::uint64_t type) {
  switch (type) {
    case 5120:
    case 5121:
      return 1;
    case 5122:
    case 5123:
      return 2;
    case 5125:
    case 5126:
      return 4;
    default:
      return 0;
  }
}

// A KHR_draco_mesh_compression primitive `p` (its view already checked to lie in `bin`): the
// bitstream decodes, has every attribute the extension names, and each attribute has the
// shape its accessor declares, so that what tinygltf writes for it is what the decoder then
// reads. The accessors' counts may differ: tinygltf replaces them with the decoded ones.
Status CheckDracoPrimitive(const Json& doc, const Json& p, const std::uint8_t* bin) {
  const Json& ext = p["extensions"]["KHR_draco_mesh_compression"];
  if (!ext.contains("attributes") || !ext["attributes"].is_object())
    return Bad("a KHR_draco_mesh_compression extension has no attributes object");
  const Json& view = doc.at("bufferViews").at(UInt(ext, "bufferView"));
  draco::DecoderBuffer buffer;
  buffer.Init(reinterpret_cast<const char*>(bin + UInt(view, "byteOffset")),
              UInt(view, "byteLength"));
  auto decoded = draco::Decoder().DecodeMeshFromBuffer(&buffer);
  if (!decoded.ok())
    return Bad("a KHR_draco_mesh_compression bitstream does not decode: " +
               decoded.status().error_msg_string());
  const draco::Mesh& mesh = *decoded.value();
  const Json& accessors = doc.at("accessors");
  if (p.contains("indices")) {
    const Json& acc = accessors.at(UInt(p, "indices"));
    const std::uint64_t type = UInt(acc, "componentType");
    if ((type != 5121 && type != 5123 && type != 5125) ||
        Components(acc.value("type", std::string())) != 1)
      return Bad("an index accessor is not of unsigned scalars");
    if (type != 5125 && mesh.num_points() > (std::uint64_t{1} << (8 * ComponentBytes(type))))
      return Bad("a Draco primitive's index type cannot address its " +
                 std::to_string(mesh.num_points()) + " points");
  }
  for (const auto& [name, id] : ext["attributes"].items()) {
    if (!id.is_number_unsigned() || id.get<std::uint64_t>() > INT32_MAX)
      return Bad("KHR_draco_mesh_compression attribute " + name + " is not an attribute id");
    const draco::PointAttribute* a =
        mesh.GetAttributeByUniqueId(static_cast<std::uint32_t>(id.get<std::uint64_t>()));
    if (a == nullptr)
      return Bad("KHR_draco_mesh_compression attribute " + name + " names id " +
                 std::to_string(id.get<std::uint64_t>()) + ", which its bitstream lacks");
    if (!p["attributes"].contains(name))
      return Bad("KHR_draco_mesh_compression attribute " + name +
                 " is not among the primitive's attributes");
    const Json& acc = accessors.at(p["attributes"][name].get<std::size_t>());
    if (Components(acc.value("type", std::string())) != a->num_components() ||
        ComponentBytes(UInt(acc, "componentType")) != draco::DataTypeLength(a->data_type()) ||
        a->byte_offset() != 0)
      return Bad("the accessor of Draco attribute " + name +
                 " does not match its bitstream (components or component size)");
  }
  return Status::Ok();
}

}  // namespace

Status CheckGlbUnguarded(std::span<const std::uint8_t> glb);

Status CheckGlb(std::span<const std::uint8_t> glb) {
  try {  // nlohmann throws on a value of an unexpected type
    return CheckGlbUnguarded(glb);
  } catch (const nlohmann::json::exception& e) {
    return Bad(std::string("unexpected JSON: ") + e.what());
  }
}

Status CheckGlbUnguarded(std::span<const std::uint8_t> glb) {
  if (glb.size() < 20 || std::memcmp(glb.data(), "glTF", 4) != 0 || U32(glb, 4) != 2)
    return InvalidInput("not a glTF 2.0 binary (.glb) file", "offset 0x0");
  if (U32(glb, 8) > glb.size()) return InvalidInput("the .glb is truncated", "offset 0x8");
  const std::size_t json_len = U32(glb, 12);
  if (U32(glb, 16) != 0x4E4F534Au || 20 + json_len > glb.size())
    return InvalidInput("the .glb's first chunk is not a complete JSON chunk", "offset 0xc");
  std::size_t bin_size = 0;
  const std::size_t bin_at = 20 + ((json_len + 3) & ~std::size_t{3});
  if (bin_at + 8 <= glb.size() && U32(glb, bin_at + 4) == 0x004E4942u) {
    bin_size = U32(glb, bin_at);
    if (bin_at + 8 + bin_size > glb.size())
      return InvalidInput(
          "the .glb's binary chunk is truncated", "offset 0x" + [&] {
            char b[20];
            std::snprintf(b, sizeof b, "%zx", bin_at);
            return std::string(b);
          }());
  }
  const Json doc =
      Json::parse(glb.begin() + 20, glb.begin() + 20 + static_cast<long>(json_len), nullptr, false);
  if (doc.is_discarded() || !doc.is_object()) return Bad("the JSON chunk does not parse");

  const std::size_t n_buffers = Count(doc, "buffers"), n_views = Count(doc, "bufferViews"),
                    n_accessors = Count(doc, "accessors"), n_meshes = Count(doc, "meshes"),
                    n_nodes = Count(doc, "nodes"), n_materials = Count(doc, "materials"),
                    n_textures = Count(doc, "textures"), n_images = Count(doc, "images"),
                    n_samplers = Count(doc, "samplers");
  // Buffers: the binary chunk only (no files, no data URIs are read).
  std::vector<std::uint64_t> buffer_size;
  for (const Json& b : doc.value("buffers", Json::array())) {
    if (b.contains("uri")) return Bad("buffers with a uri (external data) are not read");
    const std::uint64_t len = UInt(b, "byteLength");
    if (buffer_size.size() > 0 || len > bin_size)
      return Bad("a buffer is larger than the binary chunk, or there is more than one");
    buffer_size.push_back(len);
  }
  for (const Json& im : doc.value("images", Json::array())) {
    if (im.contains("uri")) return Bad("images with a uri (external files) are not read");
    RETURN_IF_ERROR(Index(im, "bufferView", n_views, "image"));
  }
  std::vector<std::uint64_t> view_length;
  for (const Json& v : doc.value("bufferViews", Json::array())) {
    RETURN_IF_ERROR(Index(v, "buffer", n_buffers, "bufferView", true));
    const std::uint64_t off = UInt(v, "byteOffset"), len = UInt(v, "byteLength");
    if (off > buffer_size[UInt(v, "buffer")] || len > buffer_size[UInt(v, "buffer")] - off)
      return Bad("a bufferView runs past its buffer");
    view_length.push_back(len);
  }
  std::vector<std::uint64_t> accessor_count;
  for (const Json& a : doc.value("accessors", Json::array())) {
    if (a.contains("sparse")) return Bad("sparse accessors are not read");
    const int comp = ComponentBytes(UInt(a, "componentType"));
    const int n = Components(a.value("type", std::string()));
    const std::uint64_t count = UInt(a, "count");
    if (comp == 0 || n == 0) return Bad("an accessor has an unknown componentType or type");
    if (count > (std::uint64_t{1} << 32)) return Bad("an accessor's count is too large");
    accessor_count.push_back(count);
    RETURN_IF_ERROR(Index(a, "bufferView", n_views, "accessor"));
    if (!a.contains("bufferView") || count == 0) continue;
    const Json& view = doc.at("bufferViews").at(UInt(a, "bufferView"));
    const std::uint64_t elem = static_cast<std::uint64_t>(comp) * static_cast<std::uint64_t>(n);
    const std::uint64_t stride = UInt(view, "byteStride", elem);
    if (stride < elem) return Bad("a bufferView's byteStride is smaller than its elements");
    const std::uint64_t need = UInt(a, "byteOffset") + stride * (count - 1) + elem;
    if (need > view_length[UInt(a, "bufferView")]) return Bad("an accessor runs past its view");
  }
  for (const Json& m : doc.value("materials", Json::array())) {
    for (const char* slot : {"normalTexture", "occlusionTexture", "emissiveTexture"})
      if (m.contains(slot)) RETURN_IF_ERROR(Index(m[slot], "index", n_textures, slot, true));
    if (m.contains("pbrMetallicRoughness"))
      for (const char* slot : {"baseColorTexture", "metallicRoughnessTexture"})
        if (m["pbrMetallicRoughness"].contains(slot))
          RETURN_IF_ERROR(Index(m["pbrMetallicRoughness"][slot], "index", n_textures, slot, true));
  }
  for (const Json& t : doc.value("textures", Json::array())) {
    RETURN_IF_ERROR(Index(t, "source", n_images, "texture"));
    RETURN_IF_ERROR(Index(t, "sampler", n_samplers, "texture"));
  }
  const std::uint8_t* bin = glb.data() + bin_at + 8;
  std::set<std::uint64_t> draco_views;
  for (const Json& mesh : doc.value("meshes", Json::array())) {
    for (const Json& p : mesh.value("primitives", Json::array())) {
      RETURN_IF_ERROR(Index(p, "material", n_materials, "primitive"));
      RETURN_IF_ERROR(Index(p, "indices", n_accessors, "primitive"));
      if (!p.contains("attributes") || !p["attributes"].is_object())
        return Bad("a primitive has no attributes");
      std::uint64_t vertices = UINT64_MAX;
      for (const auto& [name, index] : p["attributes"].items()) {
        if (!index.is_number_unsigned() || index.get<std::uint64_t>() >= n_accessors)
          return Bad("primitive attribute " + name + " is not an accessor index");
        vertices = std::min(vertices, accessor_count[index.get<std::size_t>()]);
      }
      for (const Json& target : p.value("targets", Json::array()))
        for (const auto& [name, index] : target.items())
          if (!index.is_number_unsigned() || index.get<std::uint64_t>() >= n_accessors)
            return Bad("morph target attribute " + name + " is not an accessor index");
      const bool draco = p.contains("extensions") && p["extensions"].is_object() &&
                         p["extensions"].contains("KHR_draco_mesh_compression");
      if (draco) {
        const Json& ext = p["extensions"]["KHR_draco_mesh_compression"];
        RETURN_IF_ERROR(Index(ext, "bufferView", n_views, "KHR_draco_mesh_compression", true));
        if (!draco_views.insert(UInt(ext, "bufferView")).second)
          return Bad("two Draco primitives share one bufferView");
        RETURN_IF_ERROR(CheckDracoPrimitive(doc, p, bin));
      }
      // Accessors that the Draco data does not replace must have data of their own.
      for (const auto& [name, index] : p["attributes"].items())
        if ((!draco ||
             !p["extensions"]["KHR_draco_mesh_compression"]["attributes"].contains(name)) &&
            !doc.at("accessors").at(index.get<std::size_t>()).contains("bufferView"))
          return Bad("primitive attribute " + name +
                     " has no bufferView (data of zeros is not read)");
      if (draco) continue;
      if (!p.contains("indices")) continue;
      // Plain indices must address the attributes' vertices.
      const Json& acc = doc.at("accessors").at(UInt(p, "indices"));
      if (!acc.contains("bufferView")) return Bad("an index accessor has no bufferView");
      const int comp = ComponentBytes(UInt(acc, "componentType"));
      if (Components(acc.value("type", std::string())) != 1 ||
          (comp != 1 && comp != 2 && comp != 4))
        return Bad("an index accessor is not of unsigned scalars");
      const Json& view = doc.at("bufferViews").at(UInt(acc, "bufferView"));
      const std::uint64_t stride = UInt(view, "byteStride", static_cast<std::uint64_t>(comp));
      const std::uint64_t base = UInt(view, "byteOffset") + UInt(acc, "byteOffset");
      for (std::uint64_t i = 0; i < accessor_count[UInt(p, "indices")]; ++i) {
        const std::uint8_t* q = bin + base + i * stride;
        std::uint32_t v = comp == 1   ? q[0]
                          : comp == 2 ? static_cast<std::uint32_t>(q[0] | q[1] << 8)
                                      : U32(std::span<const std::uint8_t>(q, 4), 0);
        if (v >= vertices) return Bad("an index is beyond the primitive's vertices");
      }
    }
  }
  // Nodes: valid references, and a forest (every node the child of at most one, no cycle).
  std::vector<int> parents(n_nodes, 0);
  for (const Json& node : doc.value("nodes", Json::array())) {
    RETURN_IF_ERROR(Index(node, "mesh", n_meshes, "node"));
    RETURN_IF_ERROR(Index(node, "skin", Count(doc, "skins"), "node"));
    for (const Json& c : node.value("children", Json::array())) {
      if (!c.is_number_unsigned() || c.get<std::uint64_t>() >= n_nodes)
        return Bad("a node's child is not a node index");
      if (++parents[c.get<std::size_t>()] > 1) return Bad("a node has two parents");
    }
  }
  {  // With at most one parent each, a cycle is a chain that never reaches a root.
    std::vector<std::int64_t> parent(n_nodes, -1);
    for (std::size_t i = 0; i < n_nodes; ++i)
      for (const Json& c : doc.at("nodes").at(i).value("children", Json::array()))
        parent[c.get<std::size_t>()] = static_cast<std::int64_t>(i);
    for (std::size_t i = 0; i < n_nodes; ++i) {
      std::size_t steps = 0;
      for (std::int64_t at = static_cast<std::int64_t>(i); at >= 0; at = parent[at])
        if (++steps > n_nodes) return Bad("the node hierarchy has a cycle");
    }
  }
  for (const Json& scene : doc.value("scenes", Json::array()))
    for (const Json& n : scene.value("nodes", Json::array()))
      if (!n.is_number_unsigned() || n.get<std::uint64_t>() >= n_nodes)
        return Bad("a scene's node is not a node index");
  for (const Json& skin : doc.value("skins", Json::array())) {
    RETURN_IF_ERROR(Index(skin, "inverseBindMatrices", n_accessors, "skin"));
    RETURN_IF_ERROR(Index(skin, "skeleton", n_nodes, "skin"));
    for (const Json& j : skin.value("joints", Json::array()))
      if (!j.is_number_unsigned() || j.get<std::uint64_t>() >= n_nodes)
        return Bad("a skin's joint is not a node index");
  }
  for (const Json& anim : doc.value("animations", Json::array())) {
    const std::size_t n_anim_samplers = anim.value("samplers", Json::array()).size();
    for (const Json& s : anim.value("samplers", Json::array())) {
      RETURN_IF_ERROR(Index(s, "input", n_accessors, "animation sampler", true));
      RETURN_IF_ERROR(Index(s, "output", n_accessors, "animation sampler", true));
    }
    for (const Json& c : anim.value("channels", Json::array())) {
      RETURN_IF_ERROR(Index(c, "sampler", n_anim_samplers, "animation channel", true));
      if (c.contains("target")) RETURN_IF_ERROR(Index(c["target"], "node", n_nodes, "target"));
    }
  }
  return Status::Ok();
}

}  // namespace meshpress::formats::gltf
