// SPDX-License-Identifier: GPL-3.0-or-later
// The pre-1.0 layouts (v1.20, v1.10): positions inline in M_GEOMETRY, normals, colours and
// texture coordinates in chunks of their own that reuse later ids (ogre-mesh-format.md 3.6).
// No tool writes them any more, so the files are built here byte by byte from the spec.
#include <gtest/gtest.h>

#include <cstring>

#include "formats/ogre_binary/ogre_binary.h"
#include "src/base/byte_io.h"
#include "src/model/vertex_format.h"

namespace meshpress {
namespace {

namespace ob = formats::ogre_binary;

// Builds chunks with correct lengths, little-endian.
class Bytes {
 public:
  void U16(std::uint16_t v) { sink_.U16(v); }
  void U32(std::uint32_t v) { sink_.U32(v); }
  void Bool(bool v) { sink_.Bool(v); }
  void F32(float v) { sink_.F32(v); }
  void Str(const std::string& s) {
    sink_.Text(s);
    sink_.U8('\n');
  }
  void Begin(std::uint16_t id) { sink_.BeginChunk(id); }
  void End() {
    std::uint16_t id = 0;
    ASSERT_TRUE(sink_.EndChunk(id));
  }
  std::vector<std::uint8_t> Take() { return sink_.Take(); }

 private:
  ByteSink sink_;
};

std::vector<std::uint8_t> LegacyMesh(const std::string& version) {
  Bytes b;
  b.U16(0x1000);
  b.Str(version);
  b.Begin(0x3000);  // M_MESH
  b.Bool(false);
  b.Begin(0x4000);  // M_SUBMESH
  b.Str("Legacy/Material");
  b.Bool(false);
  b.U32(3);
  b.Bool(false);
  for (std::uint16_t i = 0; i < 3; ++i) b.U16(i);
  b.Begin(0x5000);  // M_GEOMETRY, legacy layout
  b.U32(3);
  for (float f : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) b.F32(f);  // inline positions
  b.Begin(0x5100);                                                         // M_GEOMETRY_NORMALS
  for (int v = 0; v < 3; ++v)
    for (float f : {0.f, 0.f, 1.f}) b.F32(f);
  b.End();
  b.Begin(0x5200);  // M_GEOMETRY_COLOURS
  for (std::uint32_t c : {0xFF0000FFu, 0xFF00FF00u, 0xFFFF0000u}) b.U32(c);
  b.End();
  b.Begin(0x5300);  // M_GEOMETRY_TEXCOORDS
  b.U16(2);
  for (float f : {0.f, 0.25f, 1.f, 0.25f, 0.f, 1.f}) b.F32(f);
  b.End();
  b.End();          // M_GEOMETRY
  b.Begin(0x4010);  // M_SUBMESH_OPERATION
  b.U16(4);
  b.End();
  b.End();  // M_SUBMESH
  b.End();  // M_MESH
  return b.Take();
}

TEST(OgreBinaryLegacy, Version120GeometryBecomesOneSourcePerAttribute) {
  Diagnostics diag;
  Result<model::Asset> a = ob::Read(LegacyMesh("[MeshSerializer_v1.20]"), diag);
  ASSERT_TRUE(a.ok()) << a.status().ToString();
  const model::VertexData& g = *a->submeshes[0].geometry;
  ASSERT_EQ(g.elements.size(), 4u);
  EXPECT_EQ(g.elements[0], (model::VertexElement{0, model::kFloat3, model::kPosition, 0, 0}));
  EXPECT_EQ(g.elements[1], (model::VertexElement{1, model::kFloat3, model::kNormal, 0, 0}));
  EXPECT_EQ(g.elements[2], (model::VertexElement{2, model::kColour, model::kDiffuse, 0, 0}));
  EXPECT_EQ(g.elements[3], (model::VertexElement{3, model::kFloat2, model::kTexCoord, 0, 0}));
  std::array<double, 4> p1 = model::DecodeElement(model::kFloat3, g.ElementBytes(g.elements[0], 1));
  EXPECT_EQ(p1[0], 1.0);
  std::array<double, 4> uv = model::DecodeElement(model::kFloat2, g.ElementBytes(g.elements[3], 0));
  EXPECT_EQ(uv[1], 0.25);
  // Not writable as v1.20: by default the newest version is written, and it says so.
  Diagnostics wdiag;
  Result<std::vector<std::uint8_t>> out = ob::Write(*a, {}, wdiag);
  ASSERT_TRUE(out.ok()) << out.status().ToString();
  EXPECT_TRUE(wdiag.Names("version"));
  Result<model::Asset> b = ob::Read(*out, diag);
  ASSERT_TRUE(b.ok()) << b.status().ToString();
  EXPECT_EQ(b->source.version, "[MeshSerializer_v1.100]");
  EXPECT_EQ(b->submeshes[0].geometry->buffers, g.buffers);
}

TEST(OgreBinaryLegacy, Version110FlipsTextureCoordinates) {
  Diagnostics diag;
  Result<model::Asset> a = ob::Read(LegacyMesh("[MeshSerializer_v1.10]"), diag);
  ASSERT_TRUE(a.ok()) << a.status().ToString();
  const model::VertexData& g = *a->submeshes[0].geometry;
  std::array<double, 4> uv = model::DecodeElement(model::kFloat2, g.ElementBytes(g.elements[3], 0));
  EXPECT_EQ(uv[1], 0.75) << "v1.10 readers turn v into 1 - v";
}

TEST(OgreBinaryLegacy, TruncatedLegacyFilesAreRejected) {
  std::vector<std::uint8_t> bytes = LegacyMesh("[MeshSerializer_v1.20]");
  Diagnostics diag;
  // Cut inside the inline positions: the reader must notice, whatever the stored lengths say.
  Result<model::Asset> a = ob::Read(std::span(bytes).first(90), diag);
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.status().location().find("M_GEOMETRY"), std::string::npos) << a.status().ToString();
}

}  // namespace
}  // namespace meshpress
