// SPDX-License-Identifier: GPL-3.0-or-later
// The geometric error of a web-delivery output (ours, gltfpack's, draco_transcoder's),
// measured the same way for every tool: the output .glb is decoded into world-space triangles
// (plain accessors of any component type including KHR_mesh_quantization,
// EXT_meshopt_compression / KHR_meshopt_compression bufferViews, KHR_draco_mesh_compression
// primitives; node matrices / TRS down the hierarchy) and compared with the original mesh by
// src/diff: the symmetric Hausdorff distance (diff::Diff: every vertex plus area-weighted
// samples on both sides, BVH closest points), and the largest distance of a decoded vertex
// from the original surface (diff::CornerDistances). Also, vertex to vertex, the deviation of
// positions (publish's vertex figure), unit normals, the first UV set (after
// KHR_texture_transform, where gltfpack puts its UV dequantization) and colours
// (src/diff/web_error.h: one definition for publish and this tool), and a size breakdown by
// stream. A raw Draco file (.drc) is
// read as one mesh without transform, texture coordinates as stored (meshpress writes Ogre's
// top-left origin there).
//   glb_error ORIGINAL.mesh|.mesh.xml|.3ds OUTPUT.glb|OUTPUT.drc [--json] [--samples N]
// Exit 0 on success, 1 on a usage error, 2 when a file cannot be read or decoded.
//
// Why not tinygltf: Debian's libtinygltf.so (2.7.0) refuses two of the three kinds of files
// this tool exists for: a GLB with an EXT_meshopt_compression fallback buffer (no uri, longer
// than the BIN chunk: "Invalid `byteLength'") and a Draco primitive whose index accessor has no
// bufferView ("accessor[0] invalid bufferView"; only a build with TINYGLTF_ENABLE_DRACO accepts
// it). Compiling our own TINYGLTF_IMPLEMENTATION with Draco enabled would not cure the first,
// and it would define a second copy of tinygltf's symbols next to the one libdraco.so exports
// (Draco's bundled tinygltf, an older version: its WriteImageData has another signature), so
// which copy runs would depend on symbol interposition. The glTF JSON is therefore read with
// nlohmann::json (the JSON library tinygltf itself is built on; Debian nlohmann-json3-dev),
// and libdraco is used only for draco::Decoder, which does not touch its tinygltf. No image is
// ever loaded: images are not looked at at all.
#include <draco/compression/decode.h>
#include <draco/core/decoder_buffer.h>
#include <draco/mesh/mesh.h>
#include <meshoptimizer.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "formats/registry.h"
#include "src/base/diagnostics.h"
#include "src/base/file_io.h"
#include "src/base/json.h"
#include "src/diff/diff.h"
#include "src/diff/surface.h"
#include "src/diff/web_error.h"
#include "src/model/asset.h"
#include "src/model/vertex_format.h"

namespace {

using namespace meshpress;
using diff::Corners;
using diff::Normalized;
using diff::Vec3;
using json = nlohmann::json;
using Mat4 = std::array<double, 16>;  // column-major, as glTF stores it

struct DecodeError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

[[noreturn]] void Fail(const std::string& what) { throw DecodeError(what); }

// One compressed or plain stream of the output, for the size breakdown.
struct Stream {
  std::string what;      // "POSITION", "NORMAL", "indices", "draco primitive"...
  std::string encoding;  // "plain", "meshopt ATTRIBUTES/OCTAHEDRAL", "draco"
  std::uint64_t bytes = 0;
  std::uint64_t count = 0;
  std::uint32_t stride = 0;
};

std::vector<std::uint8_t> ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) Fail("cannot open '" + path + "'");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::uint32_t Le32(const std::uint8_t* p) {
  return std::uint32_t{p[0]} | std::uint32_t{p[1]} << 8 | std::uint32_t{p[2]} << 16 |
         std::uint32_t{p[3]} << 24;
}

std::vector<std::uint8_t> Base64(std::string_view s) {
  auto value = [](char ch) -> int {
    if (ch >= 'A' && ch <= 'Z') return ch - 'A';
    if (ch >= 'a' && ch <= 'z') return ch - 'a' + 26;
    if (ch >= '0' && ch <= '9') return ch - '0' + 52;
    if (ch == '+' || ch == '-') return 62;
    if (ch == '/' || ch == '_') return 63;
    return -1;
  };
  std::vector<std::uint8_t> out;
  std::uint32_t acc = 0;
  int bits = 0;
  for (char ch : s) {
    int v = value(ch);
    if (v < 0) continue;  // padding, whitespace
    acc = acc << 6 | static_cast<std::uint32_t>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<std::uint8_t>(acc >> bits));
    }
  }
  return out;
}

Mat4 Identity() { return {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}; }

Mat4 Mul(const Mat4& a, const Mat4& b) {
  Mat4 r{};
  for (int c = 0; c < 4; ++c)
    for (int rr = 0; rr < 4; ++rr) {
      double s = 0;
      for (int k = 0; k < 4; ++k) s += a[k * 4 + rr] * b[c * 4 + k];
      r[c * 4 + rr] = s;
    }
  return r;
}

Vec3 Point(const Mat4& m, const Vec3& p) {
  return {m[0] * p[0] + m[4] * p[1] + m[8] * p[2] + m[12],
          m[1] * p[0] + m[5] * p[1] + m[9] * p[2] + m[13],
          m[2] * p[0] + m[6] * p[1] + m[10] * p[2] + m[14]};
}

// The matrix normals transform with: the cofactor matrix of the upper 3x3 (the inverse
// transpose times the determinant), signed so that mirroring keeps normals pointing out of
// the same side; directions only, normalised after.
std::array<double, 9> NormalMatrix(const Mat4& m) {
  auto a = [&](int r, int c) { return m[c * 4 + r]; };
  std::array<double, 9> cof{};  // row-major
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      int r1 = (r + 1) % 3, r2 = (r + 2) % 3, c1 = (c + 1) % 3, c2 = (c + 2) % 3;
      cof[r * 3 + c] = a(r1, c1) * a(r2, c2) - a(r1, c2) * a(r2, c1);
    }
  double det = a(0, 0) * cof[0] + a(0, 1) * cof[1] + a(0, 2) * cof[2];
  if (det < 0)
    for (double& v : cof) v = -v;
  return cof;
}

Vec3 Direction(const std::array<double, 9>& nm, const Vec3& n) {
  return Normalized({nm[0] * n[0] + nm[1] * n[1] + nm[2] * n[2],
                     nm[3] * n[0] + nm[4] * n[1] + nm[5] * n[2],
                     nm[6] * n[0] + nm[7] * n[1] + nm[8] * n[2]});
}

Mat4 NodeMatrix(const json& node) {
  if (node.contains("matrix")) {
    const json& m = node["matrix"];
    if (!m.is_array() || m.size() != 16) Fail("node matrix is not 16 numbers");
    Mat4 r;
    for (int i = 0; i < 16; ++i) r[i] = m[i].get<double>();
    return r;
  }
  Vec3 t{0, 0, 0}, s{1, 1, 1};
  std::array<double, 4> q{0, 0, 0, 1};
  if (node.contains("translation"))
    for (int i = 0; i < 3; ++i) t[i] = node["translation"][i].get<double>();
  if (node.contains("scale"))
    for (int i = 0; i < 3; ++i) s[i] = node["scale"][i].get<double>();
  if (node.contains("rotation"))
    for (int i = 0; i < 4; ++i) q[i] = node["rotation"][i].get<double>();
  const double x = q[0], y = q[1], z = q[2], w = q[3];
  // Columns of R * S, then T.
  Mat4 r = {(1 - 2 * (y * y + z * z)) * s[0],
            2 * (x * y + z * w) * s[0],
            2 * (x * z - y * w) * s[0],
            0,
            2 * (x * y - z * w) * s[1],
            (1 - 2 * (x * x + z * z)) * s[1],
            2 * (y * z + x * w) * s[1],
            0,
            2 * (x * z + y * w) * s[2],
            2 * (y * z - x * w) * s[2],
            (1 - 2 * (x * x + y * y)) * s[2],
            0,
            t[0],
            t[1],
            t[2],
            1};
  return r;
}

int Components(const std::string& type) {
  if (type == "SCALAR") return 1;
  if (type == "VEC2") return 2;
  if (type == "VEC3") return 3;
  if (type == "VEC4") return 4;
  Fail("accessor type " + type + " is not a vertex attribute or index type");
}

int ComponentSize(int component_type) {
  switch (component_type) {
    case 5120:  // BYTE
    case 5121:  // UNSIGNED_BYTE
      return 1;
    case 5122:  // SHORT
    case 5123:  // UNSIGNED_SHORT
      return 2;
    case 5125:  // UNSIGNED_INT
    case 5126:  // FLOAT
      return 4;
    default:
      Fail("unknown accessor componentType " + std::to_string(component_type));
  }
}

// One component at p, normalised as glTF 2.0 3.11 says when `normalized`.
double Component(int component_type, bool normalized, const std::uint8_t* p) {
  switch (component_type) {
    case 5120: {
      auto v = static_cast<std::int8_t>(p[0]);
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case 5121:
      return normalized ? p[0] / 255.0 : p[0];
    case 5122: {
      auto v = static_cast<std::int16_t>(p[0] | p[1] << 8);
      return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case 5123: {
      auto v = static_cast<std::uint16_t>(p[0] | p[1] << 8);
      return normalized ? v / 65535.0 : v;
    }
    case 5125:
      return Le32(p);
    default: {
      float f;
      std::memcpy(&f, p, 4);
      return f;
    }
  }
}

// The decoded values of one accessor: count * components doubles.
struct Values {
  int components = 0;
  std::size_t count = 0;
  std::vector<double> v;
  double at(std::size_t i, int k) const { return v[i * static_cast<std::size_t>(components) + k]; }
};

class Gltf {
 public:
  Gltf(const std::string& path, std::span<const std::uint8_t> file) : path_(path) {
    if (file.size() < 20 || Le32(file.data()) != 0x46546C67u) Fail("not a GLB file");
    if (Le32(file.data() + 4) != 2) Fail("GLB version is not 2");
    std::size_t length = std::min<std::size_t>(Le32(file.data() + 8), file.size());
    std::size_t at = 12;
    bool have_json = false;
    while (at + 8 <= length) {
      std::size_t chunk = Le32(file.data() + at);
      std::uint32_t type = Le32(file.data() + at + 4);
      if (at + 8 + chunk > length) Fail("GLB chunk runs past the end of the file");
      const std::uint8_t* data = file.data() + at + 8;
      if (type == 0x4E4F534Au && !have_json) {
        doc_ = json::parse(data, data + chunk);
        have_json = true;
      } else if (type == 0x004E4942u && bin_.empty()) {
        bin_.assign(data, data + chunk);
      }
      at += 8 + ((chunk + 3) & ~std::size_t{3});
    }
    if (!have_json) Fail("GLB has no JSON chunk");
    if (doc_.contains("extensionsRequired"))
      for (const json& e : doc_["extensionsRequired"]) {
        std::string name = e.get<std::string>();
        if (name == "EXT_mesh_gpu_instancing" || name == "KHR_mesh_quantization" ||
            name == "EXT_meshopt_compression" || name == "KHR_meshopt_compression" ||
            name == "KHR_draco_mesh_compression" || name == "KHR_texture_transform" ||
            name.rfind("KHR_materials_", 0) == 0 || name == "KHR_texture_basisu" ||
            name == "EXT_texture_webp")
          continue;  // decoded here, or not about geometry (instancing is refused per node)
        Fail("required extension " + name + " is not supported");
      }
    buffers_.resize(Array("buffers").size());
    views_.resize(Array("bufferViews").size());
  }

  // World-space triangles of the default scene (all root nodes without scenes).
  Corners Triangles() {
    Corners s;
    std::vector<int> roots;
    const json& scenes = Array("scenes");
    if (!scenes.empty()) {
      std::size_t scene = doc_.value("scene", 0);
      if (scene >= scenes.size()) Fail("default scene out of range");
      for (const json& n : scenes[scene].value("nodes", json::array()))
        roots.push_back(n.get<int>());
    } else {
      const json& nodes = Array("nodes");
      std::vector<bool> child(nodes.size(), false);
      for (const json& n : nodes)
        for (const json& c : n.value("children", json::array()))
          if (c.get<std::size_t>() < child.size()) child[c.get<std::size_t>()] = true;
      for (std::size_t i = 0; i < nodes.size(); ++i)
        if (!child[i]) roots.push_back(static_cast<int>(i));
    }
    for (int r : roots) Node(r, Identity(), 0, s);
    s.Finish();
    return s;
  }

  const std::vector<Stream>& streams() const { return streams_; }
  std::uint64_t primitives() const { return primitives_; }

 private:
  const json& Array(const char* key) const {
    static const json empty = json::array();
    auto it = doc_.find(key);
    return it != doc_.end() && it->is_array() ? *it : empty;
  }
  const json& Item(const char* key, std::size_t i) const {
    const json& a = Array(key);
    if (i >= a.size()) Fail(std::string(key) + "[" + std::to_string(i) + "] does not exist");
    return a[i];
  }

  std::span<const std::uint8_t> Buffer(std::size_t i) {
    const json& b = Item("buffers", i);
    if (!buffers_[i].loaded) {
      buffers_[i].loaded = true;
      if (b.contains("uri")) {
        std::string uri = b["uri"].get<std::string>();
        if (uri.rfind("data:", 0) == 0) {
          std::size_t comma = uri.find(',');
          if (comma == std::string::npos || uri.find(";base64") > comma)
            Fail("buffer " + std::to_string(i) + ": only base64 data URIs are supported");
          buffers_[i].data = Base64(std::string_view(uri).substr(comma + 1));
        } else {
          std::size_t slash = path_.find_last_of('/');
          buffers_[i].data =
              ReadAll((slash == std::string::npos ? "" : path_.substr(0, slash + 1)) + uri);
        }
      } else if (i == 0) {
        buffers_[i].data = bin_;
      } else {
        buffers_[i].missing = true;  // an EXT_meshopt_compression fallback buffer
      }
    }
    if (buffers_[i].missing)
      Fail("buffer " + std::to_string(i) + " has no data (a compression fallback) but is read");
    std::size_t length = b.value("byteLength", std::size_t{0});
    if (length > buffers_[i].data.size()) Fail("buffer " + std::to_string(i) + " is short");
    return {buffers_[i].data.data(), length};
  }

  // The bytes of a bufferView, decompressed when it is meshopt-compressed.
  std::span<const std::uint8_t> View(std::size_t i, const std::string& what) {
    const json& v = Item("bufferViews", i);
    ViewData& cache = views_[i];
    if (cache.loaded) return cache.bytes;
    cache.loaded = true;
    const json* ext = nullptr;
    std::string ext_name;
    if (v.contains("extensions"))
      for (const char* name : {"EXT_meshopt_compression", "KHR_meshopt_compression"})
        if (v["extensions"].contains(name)) {
          ext = &v["extensions"][name];
          ext_name = name;
        }
    if (ext == nullptr) {
      std::span<const std::uint8_t> b = Buffer(v.at("buffer").get<std::size_t>());
      std::size_t offset = v.value("byteOffset", std::size_t{0});
      std::size_t length = v.at("byteLength").get<std::size_t>();
      if (offset + length > b.size()) Fail("bufferView " + std::to_string(i) + " out of range");
      cache.bytes = b.subspan(offset, length);
      streams_.push_back({what, "plain", length, 0, v.value("byteStride", 0u)});
      return cache.bytes;
    }
    const json& e = *ext;
    std::span<const std::uint8_t> b = Buffer(e.at("buffer").get<std::size_t>());
    std::size_t offset = e.value("byteOffset", std::size_t{0});
    std::size_t length = e.at("byteLength").get<std::size_t>();
    if (offset + length > b.size()) Fail("compressed bufferView " + std::to_string(i) + " range");
    const std::uint8_t* src = b.data() + offset;
    std::size_t count = e.at("count").get<std::size_t>();
    std::size_t stride = e.at("byteStride").get<std::size_t>();
    std::string mode = e.at("mode").get<std::string>();
    std::string filter = e.value("filter", std::string("NONE"));
    cache.owned.resize(count * stride);
    int rc = 0;
    if (mode == "ATTRIBUTES") {
      rc = meshopt_decodeVertexBuffer(cache.owned.data(), count, stride, src, length);
      if (rc == 0 && filter == "OCTAHEDRAL") {
        meshopt_decodeFilterOct(cache.owned.data(), count, stride);
      } else if (rc == 0 && filter == "QUATERNION") {
        meshopt_decodeFilterQuat(cache.owned.data(), count, stride);
      } else if (rc == 0 && filter == "EXPONENTIAL") {
        meshopt_decodeFilterExp(cache.owned.data(), count, stride);
      } else if (filter != "NONE") {
        Fail(ext_name + " filter " + filter + " is not supported by meshoptimizer " +
             std::to_string(MESHOPTIMIZER_VERSION));
      }
    } else if (mode == "TRIANGLES") {
      rc = meshopt_decodeIndexBuffer(cache.owned.data(), count, stride, src, length);
    } else if (mode == "INDICES") {
      rc = meshopt_decodeIndexSequence(cache.owned.data(), count, stride, src, length);
    } else {
      Fail(ext_name + " mode " + mode + " is not supported");
    }
    if (rc != 0)
      Fail(ext_name + " bufferView " + std::to_string(i) + " does not decode (meshoptimizer " +
           std::to_string(MESHOPTIMIZER_VERSION) + ", error " + std::to_string(rc) + ")");
    cache.bytes = cache.owned;
    std::string enc = "meshopt " + mode;
    if (filter != "NONE") enc += "/" + filter;
    streams_.push_back({what, enc, length, count, static_cast<std::uint32_t>(stride)});
    return cache.bytes;
  }

  Values Accessor(std::size_t i, const std::string& what) {
    const json& a = Item("accessors", i);
    Values out;
    out.components = Components(a.at("type").get<std::string>());
    out.count = a.at("count").get<std::size_t>();
    const int ct = a.at("componentType").get<int>();
    const bool normalized = a.value("normalized", false);
    const std::size_t csize = static_cast<std::size_t>(ComponentSize(ct));
    const std::size_t esize = csize * static_cast<std::size_t>(out.components);
    out.v.assign(out.count * static_cast<std::size_t>(out.components), 0.0);
    if (a.contains("bufferView")) {
      std::size_t vi = a["bufferView"].get<std::size_t>();
      std::span<const std::uint8_t> bytes = View(vi, what);
      std::size_t stride = Item("bufferViews", vi).value("byteStride", std::size_t{0});
      if (stride == 0) stride = esize;
      std::size_t offset = a.value("byteOffset", std::size_t{0});
      if (out.count > 0 && offset + (out.count - 1) * stride + esize > bytes.size())
        Fail("accessor " + std::to_string(i) + " runs past its bufferView");
      for (std::size_t e = 0; e < out.count; ++e)
        for (int k = 0; k < out.components; ++k)
          out.v[e * static_cast<std::size_t>(out.components) + k] =
              Component(ct, normalized, bytes.data() + offset + e * stride + k * csize);
    }
    if (a.contains("sparse")) {
      const json& sp = a["sparse"];
      std::size_t n = sp.at("count").get<std::size_t>();
      const json& si = sp.at("indices");
      const json& sv = sp.at("values");
      std::span<const std::uint8_t> ib = View(si.at("bufferView").get<std::size_t>(), what);
      std::span<const std::uint8_t> vb = View(sv.at("bufferView").get<std::size_t>(), what);
      int ict = si.at("componentType").get<int>();
      std::size_t isz = static_cast<std::size_t>(ComponentSize(ict));
      std::size_t io = si.value("byteOffset", std::size_t{0}),
                  vo = sv.value("byteOffset", std::size_t{0});
      if (io + n * isz > ib.size() || vo + n * esize > vb.size()) Fail("sparse accessor range");
      for (std::size_t j = 0; j < n; ++j) {
        auto e = static_cast<std::size_t>(Component(ict, false, ib.data() + io + j * isz));
        if (e >= out.count) Fail("sparse index out of range");
        for (int k = 0; k < out.components; ++k)
          out.v[e * static_cast<std::size_t>(out.components) + k] =
              Component(ct, normalized, vb.data() + vo + j * esize + k * csize);
      }
    }
    return out;
  }

  void Node(int index, const Mat4& parent, int depth, Corners& s) {
    if (depth > 64) Fail("node hierarchy deeper than 64 (a cycle?)");
    const json& node = Item("nodes", static_cast<std::size_t>(index));
    const Mat4 world = Mul(parent, NodeMatrix(node));
    if (node.contains("extensions") && node["extensions"].contains("EXT_mesh_gpu_instancing"))
      Fail("EXT_mesh_gpu_instancing is not supported");
    if (node.contains("mesh")) {
      if (node.contains("skin")) Fail("skinned meshes are not supported");
      const json& mesh = Item("meshes", node["mesh"].get<std::size_t>());
      for (const json& prim : mesh.at("primitives")) Primitive(prim, world, s);
    }
    for (const json& c : node.value("children", json::array()))
      Node(c.get<int>(), world, depth + 1, s);
  }

  // The KHR_texture_transform of the material's first texture that reads TEXCOORD_0.
  std::array<double, 6> UvTransform(const json& prim) const {
    std::array<double, 6> m = {1, 0, 0, 0, 1, 0};  // row-major 2x3
    if (!prim.contains("material")) return m;
    const json& mat = Item("materials", prim["material"].get<std::size_t>());
    std::vector<const json*> infos;
    if (mat.contains("pbrMetallicRoughness")) {
      const json& pbr = mat["pbrMetallicRoughness"];
      for (const char* k : {"baseColorTexture", "metallicRoughnessTexture"})
        if (pbr.contains(k)) infos.push_back(&pbr[k]);
    }
    for (const char* k : {"normalTexture", "occlusionTexture", "emissiveTexture"})
      if (mat.contains(k)) infos.push_back(&mat[k]);
    for (const json* t : infos) {
      if (t->value("texCoord", 0) != 0 || !t->contains("extensions") ||
          !(*t)["extensions"].contains("KHR_texture_transform"))
        continue;
      const json& x = (*t)["extensions"]["KHR_texture_transform"];
      double tx = 0, ty = 0, sx = 1, sy = 1, r = x.value("rotation", 0.0);
      if (x.contains("offset")) {
        tx = x["offset"].at(0).get<double>();
        ty = x["offset"].at(1).get<double>();
      }
      if (x.contains("scale")) {
        sx = x["scale"].at(0).get<double>();
        sy = x["scale"].at(1).get<double>();
      }
      // T * R * S with R = [cos sin; -sin cos] (the extension's definition).
      const double c = std::cos(r), sn = std::sin(r);
      return {c * sx, sn * sy, tx, -sn * sx, c * sy, ty};
    }
    return m;
  }

  void Primitive(const json& prim, const Mat4& world, Corners& s) {
    ++primitives_;
    const int mode = prim.value("mode", 4);
    if (mode < 4) return;  // points and lines have no surface
    if (mode > 6) Fail("primitive mode " + std::to_string(mode));
    if (prim.contains("targets")) Fail("morph targets are not supported");
    const json& attrs = prim.at("attributes");
    if (!attrs.contains("POSITION")) Fail("primitive without POSITION");
    // Attribute name -> values; Draco-compressed ones from the decoded mesh.
    std::map<std::string, Values> values;
    std::vector<std::uint32_t> indices;
    bool have_indices = false;
    const json* draco = nullptr;
    if (prim.contains("extensions") && prim["extensions"].contains("KHR_draco_mesh_compression"))
      draco = &prim["extensions"]["KHR_draco_mesh_compression"];
    const char* wanted[] = {"POSITION", "NORMAL", "TEXCOORD_0", "COLOR_0"};
    if (draco != nullptr) {
      std::span<const std::uint8_t> bytes =
          View(draco->at("bufferView").get<std::size_t>(), "draco primitive");
      draco::DecoderBuffer buffer;
      buffer.Init(reinterpret_cast<const char*>(bytes.data()), bytes.size());
      draco::Decoder decoder;
      auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
      if (!decoded.ok()) Fail("Draco: " + decoded.status().error_msg_string());
      std::unique_ptr<draco::Mesh> mesh = std::move(decoded).value();
      for (draco::FaceIndex f(0); f < mesh->num_faces(); ++f)
        for (int k = 0; k < 3; ++k) indices.push_back(mesh->face(f)[k].value());
      have_indices = true;
      for (const char* name : wanted) {
        if (!draco->at("attributes").contains(name)) continue;
        if (!attrs.contains(name))
          Fail(std::string("Draco attribute ") + name + " has no accessor");
        const json& acc = Item("accessors", attrs[name].get<std::size_t>());
        const draco::PointAttribute* att =
            mesh->GetAttributeByUniqueId(draco->at("attributes")[name].get<std::uint32_t>());
        if (att == nullptr) Fail(std::string("Draco mesh lacks attribute ") + name);
        values[name] = DracoValues(*mesh, *att, acc);
      }
    }
    for (const char* name : wanted)
      if (attrs.contains(name) && !values.count(name))
        values[name] = Accessor(attrs[name].get<std::size_t>(), name);
    if (!have_indices && prim.contains("indices")) {
      Values iv = Accessor(prim["indices"].get<std::size_t>(), "indices");
      for (double d : iv.v) indices.push_back(static_cast<std::uint32_t>(d));
      have_indices = true;
    }
    const Values& pos = values["POSITION"];
    if (pos.components != 3) Fail("POSITION is not VEC3");
    if (!have_indices)
      for (std::size_t i = 0; i < pos.count; ++i) indices.push_back(static_cast<std::uint32_t>(i));
    const Values* nrm = values.count("NORMAL") ? &values["NORMAL"] : nullptr;
    const Values* uv = values.count("TEXCOORD_0") ? &values["TEXCOORD_0"] : nullptr;
    const Values* col = values.count("COLOR_0") ? &values["COLOR_0"] : nullptr;
    for (const Values* v : {nrm, uv, col})
      if (v != nullptr && v->count != pos.count) Fail("attribute counts differ in a primitive");
    s.has_n = s.has_n && nrm != nullptr;
    s.has_uv = s.has_uv && uv != nullptr;
    s.has_c = s.has_c && col != nullptr;
    const std::array<double, 9> nm = NormalMatrix(world);
    const std::array<double, 6> ut = UvTransform(prim);
    auto corner = [&](std::uint32_t i) {
      if (i >= pos.count) Fail("index out of range");
      s.p.push_back(Point(world, {pos.at(i, 0), pos.at(i, 1), pos.at(i, 2)}));
      if (nrm && s.has_n)
        s.n.push_back(Direction(nm, {nrm->at(i, 0), nrm->at(i, 1), nrm->at(i, 2)}));
      if (uv && s.has_uv) {
        double u = uv->at(i, 0), w = uv->at(i, 1);
        s.uv.push_back({ut[0] * u + ut[1] * w + ut[2], ut[3] * u + ut[4] * w + ut[5]});
      }
      if (col && s.has_c)
        s.c.push_back({col->at(i, 0), col->at(i, 1), col->at(i, 2),
                       col->components == 4 ? col->at(i, 3) : 1.0});
    };
    auto tri = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
      corner(a);
      corner(b);
      corner(c);
    };
    if (mode == 4) {
      for (std::size_t i = 0; i + 2 < indices.size(); i += 3)
        tri(indices[i], indices[i + 1], indices[i + 2]);
    } else if (mode == 5) {
      for (std::size_t i = 0; i + 2 < indices.size(); ++i)
        if (i % 2 == 0) {
          tri(indices[i], indices[i + 1], indices[i + 2]);
        } else {
          tri(indices[i + 1], indices[i], indices[i + 2]);
        }
    } else {
      for (std::size_t i = 1; i + 1 < indices.size(); ++i)
        tri(indices[0], indices[i], indices[i + 1]);
    }
    // An attribute a primitive lacks is dropped for the whole output (Corners::Finish); keep the
    // arrays aligned with the corners meanwhile.
    if (!s.has_n) s.n.clear();
    if (!s.has_uv) s.uv.clear();
    if (!s.has_c) s.c.clear();
  }

  // Draco attribute values per point, as the accessor describes them: raw components,
  // normalised only when the accessor says so (quantized Draco attributes decode to floats).
  static Values DracoValues(const draco::Mesh& mesh, const draco::PointAttribute& att,
                            const json& accessor) {
    Values out;
    out.components = Components(accessor.at("type").get<std::string>());
    out.count = mesh.num_points();
    if (att.num_components() < out.components) Fail("Draco attribute has too few components");
    const bool normalized = accessor.value("normalized", false);
    std::vector<std::uint8_t> raw(static_cast<std::size_t>(att.byte_stride()));
    out.v.reserve(out.count * static_cast<std::size_t>(out.components));
    for (draco::PointIndex p(0); p < mesh.num_points(); ++p) {
      att.GetMappedValue(p, raw.data());
      for (int k = 0; k < out.components; ++k) {
        const std::uint8_t* c =
            raw.data() + static_cast<std::size_t>(k) * draco::DataTypeLength(att.data_type());
        double v = 0;
        switch (att.data_type()) {
          case draco::DT_INT8:
            v = Component(5120, normalized, c);
            break;
          case draco::DT_UINT8:
            v = Component(5121, normalized, c);
            break;
          case draco::DT_INT16:
            v = Component(5122, normalized, c);
            break;
          case draco::DT_UINT16:
            v = Component(5123, normalized, c);
            break;
          case draco::DT_UINT32:
            v = Le32(c);
            break;
          case draco::DT_INT32:
            v = static_cast<std::int32_t>(Le32(c));
            break;
          case draco::DT_FLOAT32:
            v = Component(5126, false, c);
            break;
          case draco::DT_FLOAT64: {
            std::memcpy(&v, c, 8);
            break;
          }
          default:
            Fail("Draco attribute data type " + std::to_string(att.data_type()));
        }
        out.v.push_back(v);
      }
    }
    return out;
  }

  struct BufferData {
    bool loaded = false, missing = false;
    std::vector<std::uint8_t> data;
  };
  struct ViewData {
    bool loaded = false;
    std::vector<std::uint8_t> owned;
    std::span<const std::uint8_t> bytes;
  };
  std::string path_;
  json doc_;
  std::vector<std::uint8_t> bin_;
  std::vector<BufferData> buffers_;
  std::vector<ViewData> views_;
  std::vector<Stream> streams_;
  std::uint64_t primitives_ = 0;
};

// A raw Draco file: one mesh, attributes by their Draco type, no transform.
Corners DracoFile(std::span<const std::uint8_t> bytes, std::vector<Stream>& streams) {
  draco::DecoderBuffer buffer;
  buffer.Init(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  draco::Decoder decoder;
  auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
  if (!decoded.ok()) Fail("Draco: " + decoded.status().error_msg_string());
  std::unique_ptr<draco::Mesh> mesh = std::move(decoded).value();
  streams.push_back({"draco mesh", "draco", bytes.size(), mesh->num_points(), 0});
  const draco::PointAttribute* pos = mesh->GetNamedAttribute(draco::GeometryAttribute::POSITION);
  const draco::PointAttribute* nrm = mesh->GetNamedAttribute(draco::GeometryAttribute::NORMAL);
  const draco::PointAttribute* uv = mesh->GetNamedAttribute(draco::GeometryAttribute::TEX_COORD);
  const draco::PointAttribute* col = mesh->GetNamedAttribute(draco::GeometryAttribute::COLOR);
  if (pos == nullptr) Fail("Draco mesh without positions");
  Corners s;
  s.has_n = nrm != nullptr;
  s.has_uv = uv != nullptr;
  s.has_c = col != nullptr;
  for (draco::FaceIndex f(0); f < mesh->num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      draco::PointIndex p = mesh->face(f)[k];
      std::array<double, 4> v{0, 0, 0, 1};
      pos->ConvertValue<double>(pos->mapped_index(p), 3, v.data());
      s.p.push_back({v[0], v[1], v[2]});
      if (nrm) {
        nrm->ConvertValue<double>(nrm->mapped_index(p), 3, v.data());
        s.n.push_back(Normalized({v[0], v[1], v[2]}));
      }
      if (uv) {
        uv->ConvertValue<double>(uv->mapped_index(p), 2, v.data());
        s.uv.push_back({v[0], v[1]});
      }
      if (col) {
        v = {0, 0, 0, 1};
        int n = std::min<int>(col->num_components(), 4);
        col->ConvertValue<double>(col->mapped_index(p), static_cast<std::int8_t>(n), v.data());
        s.c.push_back(v);
      }
    }
  s.Finish();
  return s;
}

std::string AttributeList(const Corners& s) {
  std::string r = "position";
  if (s.has_n) r += " normal";
  if (s.has_uv) r += " uv";
  if (s.has_c) r += " colour";
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> files;
  bool as_json = false;
  diff::DiffOptions options;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--json") == 0) {
      as_json = true;
    } else if (std::strcmp(argv[i], "--samples") == 0 && i + 1 < argc) {
      options.samples = std::strtoull(argv[++i], nullptr, 10);
    } else if (argv[i][0] == '-') {
      files.clear();
      break;
    } else {
      files.push_back(argv[i]);
    }
  }
  if (files.size() != 2) {
    std::fprintf(stderr,
                 "usage: glb_error ORIGINAL.mesh|.mesh.xml|.3ds OUTPUT.glb|OUTPUT.drc [--json] "
                 "[--samples N]\n");
    return 1;
  }
  const std::string& original_path = files[0];
  const std::string& output_path = files[1];

  auto file = FileBytes::Open(original_path);
  if (!file.ok()) {
    std::fprintf(stderr, "%s: %s\n", original_path.c_str(), file.status().ToString().c_str());
    return 2;
  }
  Diagnostics diag;
  auto asset = formats::ReadAsset(original_path, file->bytes(), diag);  // the CLI's defaults
  if (!asset.ok()) {
    std::fprintf(stderr, "%s: %s\n", original_path.c_str(), asset.status().ToString().c_str());
    return 2;
  }
  const diff::Surface original_surface = diff::BuildSurface(*asset);
  const Corners original = diff::CornersOf(original_surface);

  Corners output;
  std::vector<Stream> streams;
  std::uint64_t primitives = 0;
  std::uint64_t output_bytes = 0;
  try {
    std::vector<std::uint8_t> bytes = ReadAll(output_path);
    output_bytes = bytes.size();
    if (bytes.size() >= 5 && std::memcmp(bytes.data(), "DRACO", 5) == 0) {
      output = DracoFile(bytes, streams);
      primitives = 1;
    } else {
      Gltf gltf(output_path, bytes);
      output = gltf.Triangles();
      streams = gltf.streams();
      primitives = gltf.primitives();
    }
  } catch (const std::exception& e) {  // DecodeError and nlohmann's parse/type errors
    std::fprintf(stderr, "%s: %s\n", output_path.c_str(), e.what());
    return 2;
  }
  if (output.triangles() == 0) {
    std::fprintf(stderr, "%s: no triangles\n", output_path.c_str());
    return 2;
  }

  const diff::WebError e = diff::MeasureWebError(original, output, options);
  const diff::DiffReport& d = e.surface;
  const diff::Deviation& dev = e.attributes;
  const bool cmp_n = e.normals, cmp_uv = e.uvs, cmp_c = e.colours;
  const double vertex_max = e.vertex_max;
  const double diag_len = d.diagonal > 0 ? d.diagonal : 1;

  if (as_json) {
    JsonWriter w;
    w.BeginObject();
    w.String("original", original_path).String("output", output_path);
    w.UInt("output_bytes", output_bytes);
    w.UInt("original_triangles", original.triangles()).UInt("output_triangles", output.triangles());
    w.UInt("output_primitives", primitives);
    w.String("original_attributes", AttributeList(original));
    w.String("output_attributes", AttributeList(output));
    w.Double("diagonal", d.diagonal);
    w.Double("hausdorff", d.hausdorff).Double("hausdorff_relative", d.hausdorff / diag_len);
    w.Double("original_to_output", d.hausdorff_ab).Double("output_to_original", d.hausdorff_ba);
    w.Double("mean_original_to_output", d.mean_ab).Double("mean_output_to_original", d.mean_ba);
    w.Double("vertex_max", vertex_max).Double("vertex_max_relative", vertex_max / diag_len);
    w.Double("vertex_to_nearest_vertex", dev.position_max);
    w.Double("vertex_deviation", e.vertex_deviation);
    auto opt = [&](const char* key, bool on, double v) {
      if (on) {
        w.Double(key, v);
      } else {
        w.Null(key);
      }
    };
    opt("normal_deviation", cmp_n, dev.normal_max);
    opt("normal_deviation_mean", cmp_n, dev.normal_mean);
    opt("uv_deviation", cmp_uv, dev.uv_max);
    opt("uv_deviation_mean", cmp_uv, dev.uv_mean);
    opt("colour_deviation", cmp_c, dev.colour_max);
    w.UInt("queries", d.queries);
    w.BeginArray("streams");
    for (const Stream& s : streams) {
      w.BeginObject();
      w.String("what", s.what).String("encoding", s.encoding).UInt("bytes", s.bytes);
      w.UInt("count", s.count).UInt("stride", s.stride);
      w.EndObject();
    }
    w.EndArray();
    w.EndObject();
    std::printf("%s\n", w.str().c_str());
    return 0;
  }
  std::printf("original: %s, %llu triangles (%s), diagonal %.9g\n", original_path.c_str(),
              static_cast<unsigned long long>(original.triangles()),
              AttributeList(original).c_str(), d.diagonal);
  std::printf("output:   %s, %llu bytes, %llu triangles in %llu primitives (%s)\n",
              output_path.c_str(), static_cast<unsigned long long>(output_bytes),
              static_cast<unsigned long long>(output.triangles()),
              static_cast<unsigned long long>(primitives), AttributeList(output).c_str());
  std::map<std::string, std::uint64_t> by_what;
  for (const Stream& s : streams) by_what[s.what + " (" + s.encoding + ")"] += s.bytes;
  for (const auto& [what, bytes] : by_what)
    std::printf("  %-40s %10llu bytes\n", what.c_str(), static_cast<unsigned long long>(bytes));
  std::printf(
      "hausdorff:  %.6g (%.6g of the diagonal); original->output %.6g, "
      "output->original %.6g\n",
      d.hausdorff, d.hausdorff / diag_len, d.hausdorff_ab, d.hausdorff_ba);
  std::printf("vertex max: %.6g (%.6g of the diagonal)  [decoded vertices to the original]\n",
              vertex_max, vertex_max / diag_len);
  std::printf("mean:       %.6g / %.6g\n", d.mean_ab, d.mean_ba);
  auto show = [](bool on, double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", v);
    return on ? std::string(buf) : std::string("-");
  };
  std::printf(
      "attribute deviation (max / mean, best counterpart vertex): normal %s / %s, uv %s / %s, "
      "colour %s  [largest displacement: %.6g]\n",
      show(cmp_n, dev.normal_max).c_str(), show(cmp_n, dev.normal_mean).c_str(),
      show(cmp_uv, dev.uv_max).c_str(), show(cmp_uv, dev.uv_mean).c_str(),
      show(cmp_c, dev.colour_max).c_str(), dev.position_max);
  return 0;
}
