// SPDX-License-Identifier: GPL-3.0-or-later
// Every corpus .mesh is read; rewriting it at its own version gives the same Asset and, where
// the stored lengths are exact (v1.100), the same bytes; every other version and byte order
// keeps everything the warnings did not name.
#include <gtest/gtest.h>

#include "formats/ogre_binary/ogre_binary.h"
#include "formats/ogre_binary/versions.h"
#include "tests/asset_testing.h"
#include "tests/test_util.h"

namespace meshpress {
namespace {

namespace ob = formats::ogre_binary;
using testing::AssetDifference;

class OgreCorpus : public ::testing::TestWithParam<std::filesystem::path> {};

model::Asset MustRead(const std::vector<std::uint8_t>& bytes, Diagnostics& diag) {
  Result<model::Asset> a = ob::Read(bytes, diag);
  EXPECT_TRUE(a.ok()) << a.status().ToString();
  return a.ok() ? std::move(a).value() : model::Asset{};
}

std::vector<std::uint8_t> MustWrite(const model::Asset& a, const std::string& version,
                                    ByteOrder order, Diagnostics& diag) {
  ob::WriteOptions o;
  o.version = version;
  o.byte_order = order;
  Result<std::vector<std::uint8_t>> bytes = ob::Write(a, o, diag);
  EXPECT_TRUE(bytes.ok()) << bytes.status().ToString();
  return bytes.ok() ? std::move(bytes).value() : std::vector<std::uint8_t>{};
}

TEST_P(OgreCorpus, RewriteAtOwnVersionIsLossless) {
  const std::vector<std::uint8_t> original = testing::ReadBytes(GetParam());
  Diagnostics diag;
  model::Asset a = MustRead(original, diag);
  ASSERT_FALSE(a.submeshes.empty());
  EXPECT_FALSE(diag.HasLoss()) << diag.warnings().front().message;
  Diagnostics wdiag;
  std::vector<std::uint8_t> rewritten = MustWrite(a, "", a.source.byte_order, wdiag);
  EXPECT_TRUE(wdiag.empty()) << wdiag.warnings().front().message;
  Diagnostics rdiag;
  model::Asset b = MustRead(rewritten, rdiag);
  EXPECT_EQ(AssetDifference(a, b), "");
  EXPECT_TRUE(rdiag.empty()) << "our output must have exact lengths";
  const ob::VersionTraits* v = ob::FindVersionByHeader(a.source.version);
  ASSERT_NE(v, nullptr);
  if (v->exact_lengths) {
    EXPECT_EQ(testing::FirstDifference(original, rewritten), "");
  }
}

// Down to every older version (and big-endian), then back up to v1.100 little-endian: the
// result equals the source apart from what the warnings of the trip named.
TEST_P(OgreCorpus, EveryVersionAndByteOrderKeepsWhatWarningsDoNotName) {
  const std::vector<std::uint8_t> original = testing::ReadBytes(GetParam());
  Diagnostics diag;
  const model::Asset source = MustRead(original, diag);
  for (const ob::VersionTraits& v : ob::AllVersions()) {
    if (!v.writable) continue;
    for (ByteOrder order : {ByteOrder::kLittle, ByteOrder::kBig}) {
      SCOPED_TRACE(std::string(v.header) + (order == ByteOrder::kBig ? " big" : " little"));
      Diagnostics trip;
      std::vector<std::uint8_t> down = MustWrite(source, std::string(v.header), order, trip);
      Diagnostics d2;
      model::Asset mid = MustRead(down, d2);
      EXPECT_EQ(mid.source.version, v.header);
      EXPECT_EQ(mid.source.byte_order, order);
      EXPECT_TRUE(d2.empty()) << d2.warnings().front().message;
      std::vector<std::uint8_t> up =
          MustWrite(mid, std::string(ob::LatestVersion().header), ByteOrder::kLittle, trip);
      Diagnostics d3;
      model::Asset back = MustRead(up, d3);
      std::set<std::string> named = testing::NamedParts(trip);
      for (const std::string& part : named)
        EXPECT_TRUE(testing::kForgettableParts.count(part)) << "unexpected loss: " << part;
      model::Asset expected = source;
      testing::ForgetNamedParts(named, expected, back);
      EXPECT_EQ(AssetDifference(expected, back), "");
      // Byte order alone changes nothing: the big-endian file turns back into the very bytes.
      if (&v == &ob::LatestVersion() && ob::FindVersionByHeader(source.source.version) == &v) {
        EXPECT_EQ(testing::FirstDifference(original, up), "");
      }
    }
  }
}

std::string Name(const ::testing::TestParamInfo<std::filesystem::path>& info) {
  std::string s = info.param.filename().string();
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

INSTANTIATE_TEST_SUITE_P(Corpus, OgreCorpus, ::testing::ValuesIn(testing::CorpusFiles("ogre")),
                         Name);

TEST(OgreCorpusInventory, HasTheFiftyOneFiles) {
  EXPECT_EQ(testing::CorpusFiles("ogre").size(), 51u);
}

}  // namespace
}  // namespace meshpress
