// SPDX-License-Identifier: GPL-3.0-or-later
// Bad input to the Ogre binary reader: every prefix, corrupted chunk headers, foreign files and
// impossible counts give a clear error (offset and chunk path), never a crash or a huge
// allocation (these tests also run under ASan+UBSan).
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "formats/ogre_binary/chunk_ids.h"
#include "formats/ogre_binary/ogre_binary.h"
#include "src/base/byte_io.h"
#include "tests/test_util.h"

namespace meshpress {
namespace {

namespace ob = formats::ogre_binary;

// v1.100 files (exact lengths) of every family: small geometry, shared geometry with 32-bit
// indices, edge lists, bone assignments, LOD, poses and animations.
const char* const kFiles[] = {
    "testmirroreduvmesh.mesh", "models_cube.mesh",  "models_column.mesh",   "models_Barrel.mesh",
    "models_WoodPallet.mesh",  "models_robot.mesh", "models_ogrehead.mesh", "models_facial.mesh"};

void ExpectCleanError(std::span<const std::uint8_t> bytes, const std::string& what) {
  Diagnostics diag;
  Result<model::Asset> a = ob::Read(bytes, diag);
  ASSERT_FALSE(a.ok()) << what << ": accepted";
  EXPECT_EQ(a.status().code(), ErrorCode::kInvalidInput) << what;
  EXPECT_NE(a.status().location().find("offset 0x"), std::string::npos)
      << what << ": " << a.status().ToString();
  EXPECT_FALSE(a.status().message().empty()) << what;
}

TEST(OgreBinaryRobustness, EveryPrefixIsRejected) {
  for (const char* name : kFiles) {
    std::vector<std::uint8_t> bytes = testing::ReadBytes(testing::CorpusFile("ogre", name));
    for (std::size_t len = 0; len < bytes.size(); ++len) {
      ExpectCleanError(std::span(bytes).first(len),
                       std::string(name) + " prefix " + std::to_string(len));
      if (::testing::Test::HasFailure()) return;
    }
  }
}

// Old files store wrong lengths, so a prefix that ends between two chunks is a valid file of
// fewer chunks (Ogre reads it too). Such a prefix is accepted only at a chunk boundary of the
// whole file (where a chunk starts, where its header ends, where it ends), and only with a note
// on the lengths; every other prefix is an error.
TEST(OgreBinaryRobustness, PrefixesOfOldFilesAreRejectedOrEndAtAChunk) {
  for (const char* name : {"PCZAppMedia_ROOM_NX.mesh", "PCZAppMedia_room_nxpz.mesh"}) {
    std::vector<std::uint8_t> bytes = testing::ReadBytes(testing::CorpusFile("ogre", name));
    std::vector<ob::ChunkSpan> map;
    ob::ReadOptions o;
    o.chunk_map = &map;
    Diagnostics full;
    ASSERT_TRUE(ob::Read(bytes, full, o).ok());
    std::set<std::size_t> chunk_ends;  // boundaries
    for (const ob::ChunkSpan& c : map) {
      chunk_ends.insert(c.offset);
      chunk_ends.insert(c.offset + 6);
      chunk_ends.insert(c.offset + c.parsed_length);
    }
    for (std::size_t len = 0; len < bytes.size(); ++len) {
      Diagnostics diag;
      Result<model::Asset> a = ob::Read(std::span(bytes).first(len), diag);
      if (!a.ok()) {
        EXPECT_NE(a.status().location().find("offset 0x"), std::string::npos);
        continue;
      }
      EXPECT_TRUE(chunk_ends.count(len)) << name << " prefix " << len << " accepted";
      EXPECT_TRUE(diag.Names("chunk_lengths")) << name << " prefix " << len;
    }
  }
}

// Offsets of every chunk header of a valid file, as the reader's chunk map gives them; each
// is checked to hold that id and length, so a wrong map cannot make the test pass.
std::vector<std::size_t> ChunkHeaders(const std::vector<std::uint8_t>& bytes) {
  std::vector<ob::ChunkSpan> map;
  ob::ReadOptions o;
  o.chunk_map = &map;
  Diagnostics diag;
  EXPECT_TRUE(ob::Read(bytes, diag, o).ok());
  std::vector<std::size_t> at;
  for (const ob::ChunkSpan& c : map) {
    EXPECT_EQ(LoadUnsigned<std::uint16_t>(bytes.data() + c.offset, ByteOrder::kLittle), c.id);
    EXPECT_EQ(LoadUnsigned<std::uint32_t>(bytes.data() + c.offset + 2, ByteOrder::kLittle),
              c.stored_length);
    EXPECT_EQ(c.stored_length, c.parsed_length) << "v1.100 corpus files have exact lengths";
    at.push_back(c.offset);
  }
  return at;
}

// Corrupting a chunk header either makes the file invalid (a clear error), or turns that
// chunk into one of unknown id that we keep and report at its offset (Ogre stops there).
TEST(OgreBinaryRobustness, CorruptedChunkHeadersAreReported) {
  std::size_t cases = 0, errors = 0, kept = 0;
  for (const char* name : kFiles) {
    std::vector<std::uint8_t> bytes = testing::ReadBytes(testing::CorpusFile("ogre", name));
    std::vector<std::size_t> headers = ChunkHeaders(bytes);
    if (bytes.size() > 64 * 1024 && headers.size() > 400) headers.resize(400);
    ASSERT_GT(headers.size(), 5u) << name;
    for (std::size_t h : headers) {
      for (std::size_t k = 0; k < 6; ++k) {
        for (std::uint8_t mask : {std::uint8_t{0x01}, std::uint8_t{0x80}, std::uint8_t{0xFF}}) {
          std::vector<std::uint8_t> bad = bytes;
          bad[h + k] ^= mask;
          ++cases;
          Diagnostics diag;
          Result<model::Asset> a = ob::Read(bad, diag);
          std::string what = std::string(name) + " header at " + HexOffset(h) + " byte " +
                             std::to_string(k) + " ^ " + std::to_string(mask);
          if (!a.ok()) {
            ++errors;
            EXPECT_EQ(a.status().code(), ErrorCode::kInvalidInput) << what;
            EXPECT_NE(a.status().location().find("offset 0x"), std::string::npos) << what;
            continue;
          }
          bool reported = false;
          for (const Warning& w : diag.warnings())
            reported = reported || (w.part == "unknown_chunks" &&
                                    w.message.find("offset " + HexOffset(h)) != std::string::npos);
          EXPECT_TRUE(reported) << what << ": accepted without a word";
          ++kept;
          if (::testing::Test::HasFailure()) return;
        }
      }
    }
  }
  std::printf("%zu corruptions: %zu errors, %zu kept as unknown chunks\n", cases, errors, kept);
  EXPECT_GT(errors, kept);
}

TEST(OgreBinaryRobustness, ForeignFilesAreRejected) {
  auto bytes = [](std::string_view s) { return std::vector<std::uint8_t>(s.begin(), s.end()); };
  ExpectCleanError({}, "empty file");
  ExpectCleanError(bytes(std::string_view("\0", 1)), "one byte");
  ExpectCleanError(bytes("solid cube\nfacet normal 0 0 1\n"), "text file");
  ExpectCleanError(bytes("\x89PNG\r\n\x1a\n"), "png header");
  ExpectCleanError(testing::ReadBytes(testing::CorpusFile("3ds", "fels.3ds")), "3ds file");
  ExpectCleanError(bytes(std::string_view("\x00\x10[MeshSerializer_v2.1 R2]\n", 27)),
                   "Ogre-next mesh");
}

// A tiny valid mesh: one submesh, three vertices, one triangle.
std::vector<std::uint8_t> TinyMesh() {
  model::Asset a;
  model::SubMesh& sm = a.submeshes.emplace_back();
  sm.material = "m";
  sm.index.indices = {0, 1, 2};
  sm.operation = model::kTriangleList;
  model::VertexData& vd = sm.geometry.emplace();
  vd.vertex_count = 3;
  vd.elements.push_back({0, 2, 1, 0, 0});  // FLOAT3 POSITION
  vd.buffers.push_back({0, 12, std::vector<std::uint8_t>(36, 0)});
  Diagnostics diag;
  return ob::Write(a, {}, diag).value();
}

TEST(OgreBinaryRobustness, CountsBeyondTheBytesLeftAreRejectedBeforeAllocating) {
  std::vector<std::uint8_t> bytes = TinyMesh();
  Diagnostics diag;
  ASSERT_TRUE(ob::Read(bytes, diag).ok());
  // Index count: after header(26) + M_MESH(6) + bool(1) + M_SUBMESH(6) + "m\n"(2) + bool(1).
  std::vector<std::uint8_t> bad = bytes;
  StoreUnsigned<std::uint32_t>(bad.data() + 42, 0xFFFFFFF0u, ByteOrder::kLittle);
  Result<model::Asset> a = ob::Read(bad, diag);
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.status().message().find("index count 4294967280"), std::string::npos)
      << a.status().ToString();
  EXPECT_NE(a.status().location().find("M_SUBMESH[0]"), std::string::npos);
  // Vertex count: the u32 right after the M_GEOMETRY header, which follows the 6 index bytes.
  std::size_t geometry = 42 + 4 + 1 + 6;
  ASSERT_EQ(LoadUnsigned<std::uint16_t>(bytes.data() + geometry, ByteOrder::kLittle),
            ob::M_GEOMETRY);
  bad = bytes;
  StoreUnsigned<std::uint32_t>(bad.data() + geometry + 6, 0x7FFFFFFFu, ByteOrder::kLittle);
  a = ob::Read(bad, diag);
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.status().message().find("vertex count 2147483647"), std::string::npos)
      << a.status().ToString();
  EXPECT_NE(a.status().location().find("M_GEOMETRY_VERTEX_BUFFER_DATA"), std::string::npos)
      << a.status().ToString();
}

// Found by fuzz_ogre_binary: a second vertex declaration inside one M_GEOMETRY was read but
// could not be written back in its place.
TEST(OgreBinaryRobustness, SecondVertexDeclarationIsRejected) {
  Diagnostics diag;
  model::Asset tiny = ob::Read(TinyMesh(), diag).value();
  ob::WriteOptions old;
  old.version = "[MeshSerializer_v1.40]";  // lengths are not checked: only the content counts
  std::vector<std::uint8_t> bytes = ob::Write(tiny, old, diag).value();
  std::vector<ob::ChunkSpan> map;
  ob::ReadOptions o;
  o.chunk_map = &map;
  ASSERT_TRUE(ob::Read(bytes, diag, o).ok());
  auto op = std::find_if(map.begin(), map.end(),
                         [](const ob::ChunkSpan& c) { return c.id == ob::M_SUBMESH_OPERATION; });
  ASSERT_NE(op, map.end());
  const std::uint8_t empty_declaration[] = {0x00, 0x51, 6, 0, 0, 0};
  bytes.insert(bytes.begin() + static_cast<long>(op->offset), std::begin(empty_declaration),
               std::end(empty_declaration));
  ExpectCleanError(bytes, "second declaration");
}

// Found by fuzz_ogre_binary: a geometry without elements and without a declaration chunk was
// written back with an empty declaration, which is not the file it came from.
TEST(OgreBinaryRobustness, GeometryWithoutDeclarationStaysWithout) {
  model::Asset a;
  a.source.version = "[MeshSerializer_v1.40]";
  model::SubMesh& sm = a.submeshes.emplace_back();
  sm.material = "empty";
  sm.geometry.emplace();  // no vertices, no elements, no buffers
  Diagnostics diag;
  ob::WriteOptions o;
  o.version = a.source.version;
  std::vector<std::uint8_t> bytes = ob::Write(a, o, diag).value();
  std::vector<ob::ChunkSpan> map;
  ob::ReadOptions ro;
  ro.chunk_map = &map;
  Result<model::Asset> b = ob::Read(bytes, diag, ro);
  ASSERT_TRUE(b.ok()) << b.status().ToString();
  for (const ob::ChunkSpan& c : map) EXPECT_NE(c.id, ob::M_GEOMETRY_VERTEX_DECLARATION);
  EXPECT_EQ(testing::FirstDifference(bytes, ob::Write(*b, o, diag).value()), "");
  EXPECT_TRUE(b->submeshes[0].geometry->child_order.empty());
  // And the other way round: an empty declaration chunk that is there stays there.
  a.submeshes[0].geometry->child_order = {ob::M_GEOMETRY_VERTEX_DECLARATION};
  bytes = ob::Write(a, o, diag).value();
  map.clear();
  Result<model::Asset> c = ob::Read(bytes, diag, ro);
  ASSERT_TRUE(c.ok()) << c.status().ToString();
  EXPECT_EQ(c->submeshes[0].geometry->child_order,
            std::vector<std::uint16_t>{ob::M_GEOMETRY_VERTEX_DECLARATION});
  EXPECT_EQ(testing::FirstDifference(bytes, ob::Write(*c, o, diag).value()), "");
}

TEST(OgreBinaryRobustness, IgnoreLengthsAcceptsWhatOgreAccepts) {
  std::vector<std::uint8_t> bytes = TinyMesh();
  // Make M_MESH's stored length wrong without touching the content.
  StoreUnsigned<std::uint32_t>(bytes.data() + 28, 9999, ByteOrder::kLittle);
  Diagnostics diag;
  EXPECT_FALSE(ob::Read(bytes, diag).ok());
  ob::ReadOptions lenient;
  lenient.ignore_lengths = true;
  Result<model::Asset> a = ob::Read(bytes, diag, lenient);
  ASSERT_TRUE(a.ok()) << a.status().ToString();
  EXPECT_TRUE(diag.Names("chunk_lengths"));
}

}  // namespace
}  // namespace meshpress
