// SPDX-License-Identifier: GPL-3.0-or-later
// Implementation of the .3ds test helpers. Chunk ids are spelled out from 3ds-format.md so
// that the tests do not share the reader's table.
#include "tests/max3ds_testing.h"

#include <bit>
#include <cstring>
#include <sstream>

#include "src/model/vertex_format.h"
#include "tests/test_util.h"

namespace meshpress::testing {

ChunkBuilder& ChunkBuilder::Begin(std::uint16_t id) {
  open_.push_back(bytes_.size());
  U16(id);
  return U32(0);
}

ChunkBuilder& ChunkBuilder::End() {
  const std::size_t start = open_.back();
  open_.pop_back();
  const std::uint32_t length = static_cast<std::uint32_t>(bytes_.size() - start);
  std::memcpy(bytes_.data() + start + 2, &length, 4);  // little-endian host
  return *this;
}

ChunkBuilder& ChunkBuilder::U16(std::uint16_t v) {
  bytes_.push_back(static_cast<std::uint8_t>(v));
  bytes_.push_back(static_cast<std::uint8_t>(v >> 8));
  return *this;
}

ChunkBuilder& ChunkBuilder::U32(std::uint32_t v) {
  U16(static_cast<std::uint16_t>(v));
  return U16(static_cast<std::uint16_t>(v >> 16));
}

ChunkBuilder& ChunkBuilder::F32(float v) { return U32(std::bit_cast<std::uint32_t>(v)); }

ChunkBuilder& ChunkBuilder::Str(const std::string& s) {
  bytes_.insert(bytes_.end(), s.begin(), s.end());
  bytes_.push_back(0);
  return *this;
}

std::vector<std::uint8_t> Build3ds(const std::vector<TestMesh>& meshes) {
  ChunkBuilder b;
  b.Begin(0x4D4D).Begin(0x3D3D);
  for (const TestMesh& m : meshes) {
    b.Begin(0x4000).Str(m.name).Begin(0x4100);
    b.Begin(0x4110).U16(static_cast<std::uint16_t>(m.points.size()));
    for (const auto& p : m.points) b.F32(p[0]).F32(p[1]).F32(p[2]);
    b.End();
    if (!m.uvs.empty()) {
      b.Begin(0x4140).U16(static_cast<std::uint16_t>(m.uvs.size()));
      for (const auto& uv : m.uvs) b.F32(uv[0]).F32(uv[1]);
      b.End();
    }
    b.Begin(0x4120).U16(static_cast<std::uint16_t>(m.faces.size()));
    for (const auto& f : m.faces) b.U16(f[0]).U16(f[1]).U16(f[2]).U16(7);
    for (const auto& [material, faces] : m.groups) {
      b.Begin(0x4130).Str(material).U16(static_cast<std::uint16_t>(faces.size()));
      for (std::uint16_t f : faces) b.U16(f);
      b.End();
    }
    if (!m.masks.empty()) {
      b.Begin(0x4150);
      for (std::uint32_t mask : m.masks) b.U32(mask);
      b.End();
    }
    b.End().End().End();
  }
  b.End().End();
  return b.Take();
}

std::vector<Corner> Corners(const model::Asset& a, std::size_t s) {
  const model::SubMesh& sm = a.submeshes[s];
  const model::VertexData* vd = a.GeometryOf(sm);
  std::vector<Corner> out;
  if (vd == nullptr) return out;
  const model::VertexElement* pos = vd->FindElement(model::kPosition);
  const model::VertexElement* nrm = vd->FindElement(model::kNormal);
  const model::VertexElement* tex = vd->FindElement(model::kTexCoord, 0);
  for (std::uint32_t i : sm.index.indices) {
    Corner c;
    auto p = model::DecodeElement(pos->type, vd->ElementBytes(*pos, i));
    for (int k = 0; k < 3; ++k) c.position[k] = static_cast<float>(p[k]);
    if (nrm) {
      auto n = model::DecodeElement(nrm->type, vd->ElementBytes(*nrm, i));
      for (int k = 0; k < 3; ++k) c.normal[k] = static_cast<float>(n[k]);
      c.has_normal = true;
    }
    if (tex) {
      auto t = model::DecodeElement(tex->type, vd->ElementBytes(*tex, i));
      c.uv = {static_cast<float>(t[0]), static_cast<float>(t[1])};
      c.has_uv = true;
    }
    out.push_back(c);
  }
  return out;
}

std::string Invalidity(const model::Asset& a) {
  for (std::size_t s = 0; s < a.submeshes.size(); ++s) {
    const model::SubMesh& sm = a.submeshes[s];
    const std::string where = "submesh " + std::to_string(s) + ": ";
    if (sm.operation_or_default() != model::kTriangleList) return where + "not a triangle list";
    const model::VertexData* vd = a.GeometryOf(sm);
    if (vd == nullptr) return where + "no geometry";
    if (vd->FindElement(model::kPosition) == nullptr) return where + "no positions";
    for (const model::VertexBuffer& b : vd->buffers)
      if (b.data.size() != std::size_t{b.vertex_size} * vd->vertex_count)
        return where + "buffer size";
    if (sm.index.indices.size() % 3 != 0 || sm.index.indices.empty()) return where + "index count";
    for (std::uint32_t i : sm.index.indices)
      if (i >= vd->vertex_count) return where + "index out of range";
    if (!sm.index.is_32bit && vd->vertex_count > 0x10000) return where + "16-bit overflow";
    const std::size_t tris = sm.index.indices.size() / 3;
    if (sm.smoothing_groups.size() != tris || sm.face_flags.size() != tris)
      return where + "per-triangle lists";
  }
  if (a.submesh_names && a.submesh_names->size() != a.submeshes.size())
    return "submesh name table size";
  return "";
}

AssimpInfo RunAssimpInfo(const std::filesystem::path& file) {
  AssimpInfo info;
  CommandResult r = Run({"assimp", "info", file.string(), "-r"}, {}, 60);
  if (r.exit_code != 0) {
    info.error = "assimp exit " + std::to_string(r.exit_code) + ": " + r.out + r.err;
    return info;
  }
  // Lines "Faces:              108" and, after "Named Materials:", "    'name' (prop) ...".
  // (Parsed by hand: std::regex trips GCC 12's -Wmaybe-uninitialized under ASan.)
  std::istringstream in(r.out);
  std::string line;
  bool in_materials = false;
  while (std::getline(in, line)) {
    for (const char* key : {"Meshes:", "Materials:", "Vertices:", "Faces:"}) {
      if (!line.starts_with(key)) continue;
      const std::string rest = line.substr(std::strlen(key));
      const std::size_t digits = rest.find_first_not_of(' ');
      if (digits == std::string::npos ||
          rest.find_first_not_of("0123456789", digits) != std::string::npos)
        continue;
      const std::uint64_t v = std::stoull(rest.substr(digits));
      const std::string k = key;
      if (k == "Meshes:") info.meshes = v;
      if (k == "Materials:") info.materials = v;
      if (k == "Vertices:") info.vertices = v;
      if (k == "Faces:") info.faces = v;
    }
    if (line.starts_with("Named Materials:")) in_materials = true;
    const std::string suffix = "' (prop)";
    if (in_materials && line.starts_with("    '")) {
      const std::size_t end = line.rfind(suffix);
      if (end != std::string::npos && end >= 5)
        info.material_names.push_back(line.substr(5, end - 5));
    }
  }
  info.ok = true;
  return info;
}

std::string Lib3dsOracle() { return MESHPRESS_LIB3DS_ORACLE; }

Lib3dsInfo RunLib3ds(const std::filesystem::path& file) {
  Lib3dsInfo info;
  CommandResult r = Run({Lib3dsOracle(), file.string()}, {}, 30);
  if (r.exit_code != 0) {
    info.error = "lib3ds oracle exit " + std::to_string(r.exit_code) + ": " + r.err;
    return info;
  }
  std::istringstream in(r.out);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::size_t start = 0;
    for (std::size_t tab; (tab = line.find('\t', start)) != std::string::npos; start = tab + 1)
      f.push_back(line.substr(start, tab - start));
    f.push_back(line.substr(start));
    if (f[0] == "material" && f.size() == 3) info.materials.push_back({f[1], f[2]});
    if (f[0] == "mesh" && f.size() == 5)
      info.meshes.push_back({f[1], std::stoull(f[2]), std::stoull(f[3]), std::stoull(f[4]), {}});
    if (f[0] == "group" && f.size() == 4 && !info.meshes.empty())
      info.meshes.back().groups.push_back({f[2], std::stoull(f[3])});
  }
  info.ok = true;
  return info;
}

}  // namespace meshpress::testing
