// SPDX-License-Identifier: GPL-3.0-or-later
// Damaged .3ds files: every prefix, random byte flips (fixed seed), corrupted chunk lengths,
// lying counts and bad indices give a clear error (offset and chunk path) or a valid partial
// read whose warnings say what was skipped; never a crash, a hang or a huge allocation (these
// tests also run under ASan+UBSan).
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "formats/max3ds/max3ds.h"
#include "tests/max3ds_testing.h"
#include "tests/test_util.h"

namespace meshpress {
namespace {

namespace m3 = formats::max3ds;

std::vector<std::vector<std::uint8_t>> CorpusBytes() {
  std::vector<std::vector<std::uint8_t>> out;
  for (const auto& f : testing::CorpusFiles("3ds"))
    if (f.filename() != "invalid_empty.3ds") out.push_back(testing::ReadBytes(f));
  return out;
}

// Either an error that says where, or a valid Asset.
void ExpectCleanOutcome(std::span<const std::uint8_t> bytes, bool salvage, const std::string& what,
                        Diagnostics* out_diag = nullptr, bool* accepted = nullptr) {
  Diagnostics diag;
  m3::ReadOptions o;
  o.salvage = salvage;
  Result<model::Asset> a = m3::Read(bytes, diag, o);
  if (accepted) *accepted = a.ok();
  if (out_diag) *out_diag = diag;
  if (!a.ok()) {
    EXPECT_EQ(a.status().code(), ErrorCode::kInvalidInput) << what;
    EXPECT_TRUE(a.status().location().starts_with("offset 0x"))
        << what << ": " << a.status().ToString();
    EXPECT_FALSE(a.status().message().empty()) << what;
    return;
  }
  EXPECT_EQ(testing::Invalidity(*a), "") << what;
}

std::uint32_t LengthAt(const std::vector<std::uint8_t>& b, std::size_t at) {
  std::uint32_t v;
  std::memcpy(&v, b.data() + at + 2, 4);
  return v;
}

// Chunk headers of a valid file found by walking the containers 3ds-format.md 3 lists (an
// independent walker, not the reader's).
struct Header {
  std::size_t offset;
  std::size_t parent_end;
};
void Walk(const std::vector<std::uint8_t>& b, std::size_t begin, std::size_t end,
          std::vector<Header>& out, int depth) {
  for (std::size_t pos = begin; pos + 6 <= end && depth < 8;) {
    std::uint16_t id = static_cast<std::uint16_t>(b[pos] | b[pos + 1] << 8);
    std::uint32_t len = LengthAt(b, pos);
    if (len < 6 || pos + len > end) return;
    out.push_back({pos, end});
    std::size_t body = pos + 6;
    switch (id) {
      case 0x4D4D:
      case 0x3D3D:
      case 0x4100:
      case 0xAFFF:
      case 0xA010:
      case 0xA020:
      case 0xA030:
      case 0xA200:
        Walk(b, body, pos + len, out, depth + 1);
        break;
      case 0x4000: {
        std::size_t z = body;
        while (z < pos + len && b[z] != 0) ++z;
        Walk(b, z + 1, pos + len, out, depth + 1);
        break;
      }
      case 0x4120: {
        std::size_t n = b[body] | b[body + 1] << 8;
        Walk(b, body + 2 + 8 * n, pos + len, out, depth + 1);
        break;
      }
      default:
        break;
    }
    pos += len;
  }
}

TEST(Max3dsRobustness, EveryPrefixIsRejected) {
  for (const auto& bytes : CorpusBytes()) {
    for (std::size_t len = 0; len < bytes.size(); ++len) {
      Diagnostics diag;
      Result<model::Asset> a = m3::Read(std::span(bytes).first(len), diag);
      ASSERT_FALSE(a.ok()) << "prefix " << len << " of " << bytes.size() << " accepted";
      ASSERT_EQ(a.status().code(), ErrorCode::kInvalidInput);
      ASSERT_TRUE(a.status().location().starts_with("offset 0x")) << a.status().ToString();
    }
  }
}

// In salvage mode a prefix is a valid partial read that says it is damaged (or an error when
// not even the MAIN header is there).
TEST(Max3dsRobustness, EveryPrefixIsSalvagedWithAWarning) {
  std::size_t salvaged = 0;
  for (const auto& bytes : CorpusBytes()) {
    for (std::size_t len = 0; len < bytes.size(); ++len) {
      Diagnostics diag;
      bool accepted = false;
      ExpectCleanOutcome(std::span(bytes).first(len), true, "prefix " + std::to_string(len), &diag,
                         &accepted);
      if (::testing::Test::HasFailure()) return;
      if (!accepted) {
        ASSERT_LT(len, 6u) << "only a prefix without the MAIN header is an error";
        continue;
      }
      ++salvaged;
      ASSERT_TRUE(diag.Names("damaged")) << "prefix " << len << " salvaged without a warning";
    }
  }
  EXPECT_GT(salvaged, 40000u);
}

TEST(Max3dsRobustness, RandomByteFlips) {
  std::mt19937 rng(20260613);
  for (const auto& original : CorpusBytes()) {
    for (int trial = 0; trial < 400; ++trial) {
      std::vector<std::uint8_t> bytes = original;
      const int flips = 1 + static_cast<int>(rng() % 4);
      for (int k = 0; k < flips; ++k)
        bytes[rng() % bytes.size()] ^= static_cast<std::uint8_t>(1u << (rng() % 8));
      for (bool salvage : {false, true}) {
        ExpectCleanOutcome(bytes, salvage, "trial " + std::to_string(trial));
        if (::testing::Test::HasFailure()) return;
      }
    }
  }
}

TEST(Max3dsRobustness, CorruptedChunkLengths) {
  std::size_t headers = 0;
  for (const auto& original : CorpusBytes()) {
    std::vector<Header> found;
    Walk(original, 0, original.size(), found, 0);
    ASSERT_GT(found.size(), 10u);
    for (const Header& h : found) {
      ++headers;
      const std::uint32_t len = LengthAt(original, h.offset);
      const std::uint32_t beyond = static_cast<std::uint32_t>(h.parent_end - h.offset + 1);
      for (std::uint32_t bad : {0u, 1u, 5u, beyond, 0xFFFFFFFFu, len - 1, len + 1, 6u}) {
        std::vector<std::uint8_t> bytes = original;
        std::memcpy(bytes.data() + h.offset + 2, &bad, 4);
        const std::string what = "chunk at " + std::to_string(h.offset) + " length " +
                                 std::to_string(bad) + " (was " + std::to_string(len) + ")";
        bool accepted = false;
        ExpectCleanOutcome(bytes, false, what, nullptr, &accepted);
        // A length shorter than the header, or one running past the parent, is always caught.
        if (bad < 6 || bad >= beyond) {
          EXPECT_FALSE(accepted) << what;
          Diagnostics diag;
          bool salvaged = false;
          ExpectCleanOutcome(bytes, true, what + " salvage", &diag, &salvaged);
          if (salvaged) {
            EXPECT_TRUE(diag.Names("damaged")) << what;
          }
        } else {
          ExpectCleanOutcome(bytes, true, what + " salvage");
        }
        if (::testing::Test::HasFailure()) return;
      }
    }
  }
  EXPECT_GT(headers, 300u);
}

// Counts larger than their chunk: an error naming the chunk; salvage keeps the whole ones.
TEST(Max3dsRobustness, LyingCountsAreCaught) {
  testing::TestMesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.faces = {{0, 1, 2}};
  std::vector<std::uint8_t> bytes = testing::Build3ds({m});
  // POINT_ARRAY is the first chunk of N_TRI_OBJECT; its count follows its header.
  const std::size_t at = 6 + 6 + 6 + 4 + 6 + 6;  // MAIN, MDATA, NAMED_OBJECT "obj", 4100, 4110
  ASSERT_EQ(bytes[at - 6], 0x10);
  ASSERT_EQ(bytes[at - 5], 0x41);
  bytes[at] = 0xFF;
  bytes[at + 1] = 0xFF;
  Diagnostics diag;
  Result<model::Asset> a = m3::Read(bytes, diag);
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.status().location().find("POINT_ARRAY"), std::string::npos) << a.status().ToString();
  EXPECT_NE(a.status().message().find("65535"), std::string::npos) << a.status().ToString();
  m3::ReadOptions o;
  o.salvage = true;
  Diagnostics sdiag;
  Result<model::Asset> s = m3::Read(bytes, sdiag, o);
  ASSERT_TRUE(s.ok());
  EXPECT_TRUE(sdiag.Names("damaged"));
  EXPECT_EQ(model::ComputeStats(*s).triangles, 1u);
}

// Content that does not fit together is dropped with a warning naming it.
TEST(Max3dsRobustness, BadIndicesAndListsAreDroppedWithWarnings) {
  testing::TestMesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.faces = {{0, 1, 2}, {0, 1, 7}};  // face 1 addresses a missing vertex
  m.groups = {{"mat", {0, 1, 9}}};   // entry 9 is beyond the faces
  m.masks = {1, 1, 1};               // one mask too many
  m.uvs = {{0, 0}, {1, 0}};          // one UV short
  Diagnostics diag;
  Result<model::Asset> a = m3::Read(testing::Build3ds({m}), diag);
  ASSERT_TRUE(a.ok()) << a.status().ToString();
  EXPECT_EQ(testing::Invalidity(*a), "");
  EXPECT_EQ(model::ComputeStats(*a).triangles, 1u);
  for (const char* part : {"bad_faces", "material_groups", "smoothing_groups", "uvs"})
    EXPECT_TRUE(diag.Names(part)) << part;

  testing::TestMesh no_vertices;
  no_vertices.faces = {{0, 1, 2}};
  Diagnostics d2;
  Result<model::Asset> b = m3::Read(testing::Build3ds({no_vertices, m}), d2);
  ASSERT_TRUE(b.ok());
  EXPECT_EQ(model::ComputeStats(*b).triangles, 1u);
  EXPECT_TRUE(d2.Names("bad_faces"));
}

TEST(Max3dsRobustness, ForeignAndTinyFilesAreRejected) {
  const std::vector<std::vector<std::uint8_t>> inputs = {
      {},
      {0x4D},
      {0x4D, 0x4D, 0x06, 0x00},
      {0x4D, 0x4D, 0x00, 0x00, 0x00, 0x00},              // MAIN length 0
      {0xAA, 0x3D, 0x06, 0x00, 0x00, 0x00},              // a material library
      {0x4D, 0x4D, 0x00, 0x2A, 0x00, 0x00, 0x00, 0x08},  // a big-endian TIFF
      {'h', 'e', 'l', 'l', 'o', '\n'},
  };
  for (const auto& bytes : inputs) {
    Diagnostics diag;
    Result<model::Asset> a = m3::Read(bytes, diag);
    ASSERT_FALSE(a.ok()) << bytes.size();
    EXPECT_EQ(a.status().location(), "offset 0x0");
    EXPECT_NE(m3::Probe(bytes), 100);
  }
  // A valid file whose MAIN is followed by padding reads, with a note.
  testing::TestMesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.faces = {{0, 1, 2}};
  std::vector<std::uint8_t> bytes = testing::Build3ds({m});
  EXPECT_EQ(m3::Probe(bytes), 100);
  bytes.insert(bytes.end(), 16, 0);
  Diagnostics diag;
  ASSERT_TRUE(m3::Read(bytes, diag).ok());
  EXPECT_TRUE(diag.Names("trailing_bytes"));
  EXPECT_FALSE(diag.HasLoss());
}

// A pile of faces on one position (degenerate, damaged input) stays fast: the smoothing
// rule's cost depends on the distinct masks, not on the number of faces at a vertex.
TEST(Max3dsRobustness, ManyFacesAtOnePositionStayFast) {
  testing::TestMesh m;
  m.points = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  for (int i = 0; i < 60000; ++i) {
    m.faces.push_back({0, 1, 2});
    m.masks.push_back(1u << (i % 32));
  }
  // And 5,000 distinct masks at one position (the sums cost d^2 in distinct masks d).
  testing::TestMesh d = m;
  d.faces.resize(5000);
  d.masks.resize(5000);
  for (std::uint32_t i = 0; i < 5000; ++i) d.masks[i] = i + 1;
  Diagnostics diag;
  Result<model::Asset> a = m3::Read(testing::Build3ds({m}), diag);
  ASSERT_TRUE(a.ok());
  Diagnostics wdiag;
  EXPECT_TRUE(m3::Write(*a, {}, wdiag).ok());
  Result<model::Asset> b = m3::Read(testing::Build3ds({d}), diag);
  ASSERT_TRUE(b.ok());
  EXPECT_TRUE(m3::Write(*b, {}, wdiag).ok());
}

}  // namespace
}  // namespace meshpress
