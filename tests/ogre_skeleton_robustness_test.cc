// SPDX-License-Identifier: GPL-3.0-or-later
// Bad input to the .skeleton reader: prefixes of every corpus skeleton and a sweep of corrupted
// chunk headers give a clear error (offset and chunk path), or, where the corruption leaves a
// file Ogre's walk can read, a skeleton that rewrites byte-identically and a note naming the
// corrupted chunk; never a crash (these tests also run under ASan+UBSan).
#include <gtest/gtest.h>

#include <cctype>
#include <chrono>
#include <cstdio>
#include <set>

#include "formats/ogre_skeleton/ogre_skeleton.h"
#include "src/base/byte_io.h"
#include "src/model/skeleton.h"
#include "tests/skeleton_corpus.h"
#include "tests/test_util.h"

namespace meshpress {
namespace {

namespace fs = std::filesystem;
namespace os = formats::ogre_skeleton;

// Files up to this size get every prefix and every chunk header corrupted; larger ones a dense
// sample (see the tests), thinned out further in a sanitizer build, where a read costs about
// 17 times more (every prefix of Sinbad's skeleton alone would take hours there).
constexpr std::size_t kSmallFile = 20000;
#if defined(__SANITIZE_ADDRESS__)
constexpr std::size_t kSanitizerThinning = 8;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr std::size_t kSanitizerThinning = 8;
#else
constexpr std::size_t kSanitizerThinning = 1;
#endif
#else
constexpr std::size_t kSanitizerThinning = 1;
#endif

// Every n-th element of `all`, and every one that `keep` says to keep.
template <typename T, typename Keep>
std::vector<T> Thin(const std::vector<T>& all, std::size_t n, Keep keep) {
  if (n <= 1) return all;
  std::vector<T> some;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (i % n == 0 || keep(all[i])) some.push_back(all[i]);
  return some;
}

// Every chunk of a valid little-endian file, found with the test's own walk (Ogre's nesting,
// the exact lengths of the corpus files): where it starts, where its children (an animation's
// tracks, a track's keyframes) start, where it ends.
struct Chunk {
  std::size_t start, children, end;
  std::uint16_t id;
};
std::vector<Chunk> WalkChunks(const std::vector<std::uint8_t>& b) {
  auto u16 = [&](std::size_t at) {
    return LoadUnsigned<std::uint16_t>(b.data() + at, ByteOrder::kLittle);
  };
  auto u32 = [&](std::size_t at) {
    return LoadUnsigned<std::uint32_t>(b.data() + at, ByteOrder::kLittle);
  };
  auto after_string = [&](std::size_t at) {
    while (at < b.size() && b[at] != '\n') ++at;
    return at + 1;
  };
  std::vector<Chunk> out;
  std::size_t pos = after_string(2);
  EXPECT_EQ(pos, 21u);
  while (pos + 6 <= b.size()) {
    const std::uint16_t id = u16(pos);
    std::size_t end = pos + u32(pos + 2);
    if (id == model::kSkeletonBone) end = after_string(pos + 6) + (end - pos - 6);
    if (id != model::kSkeletonAnimation) {
      out.push_back({pos, end, end, id});
      pos = end;
      continue;
    }
    std::size_t p = after_string(pos + 6) + 4;
    out.push_back({pos, p, end, id});
    while (p < end) {
      const std::size_t track_end = p + u32(p + 2);
      EXPECT_EQ(u16(p), model::kSkeletonAnimationTrack);
      out.push_back({p, p + 8, track_end, model::kSkeletonAnimationTrack});
      for (std::size_t k = p + 8; k < track_end; k += u32(k + 2)) {
        EXPECT_EQ(u16(k), model::kSkeletonAnimationKeyframe);
        out.push_back({k, k + u32(k + 2), k + u32(k + 2), model::kSkeletonAnimationKeyframe});
      }
      p = track_end;
    }
    EXPECT_EQ(p, end);
    pos = end;
  }
  EXPECT_EQ(pos, b.size()) << "the walk must end at the end of the file";
  return out;
}

// The chunks of a big file whose boundaries and headers the tests try: every chunk but
// keyframes, and of the keyframes the first and last of each track and every 16th (a small
// file: all of them).
std::vector<Chunk> Sample(const std::vector<std::uint8_t>& bytes, const std::vector<Chunk>& all) {
  if (bytes.size() <= kSmallFile) return all;
  std::vector<Chunk> some;
  for (std::size_t i = 0; i < all.size(); ++i) {
    const bool key = all[i].id == model::kSkeletonAnimationKeyframe;
    const bool first = key && all[i - 1].id != model::kSkeletonAnimationKeyframe;
    const bool last =
        key && (i + 1 == all.size() || all[i + 1].id != model::kSkeletonAnimationKeyframe);
    if (!key || first || last || i % 16 == 0) some.push_back(all[i]);
  }
  return some;
}

// Prefixes to try: all of them for a small file; for a big one every 7th length, the first 40,
// and the boundaries (start, end of the header, start of the children, end) +-2 of the
// sampled chunks.
std::set<std::size_t> PrefixLengths(const std::vector<std::uint8_t>& bytes,
                                    const std::vector<Chunk>& chunks) {
  std::set<std::size_t> lens;
  const std::size_t step = bytes.size() <= kSmallFile ? 1 : 7;
  for (std::size_t len = 0; len < bytes.size(); len += step) lens.insert(len);
  for (std::size_t len = 0; len < 40 && len < bytes.size(); ++len) lens.insert(len);
  for (const Chunk& c : Sample(bytes, chunks))
    for (std::size_t at : {c.start, c.start + 6, c.children, c.end})
      for (std::size_t d = 0; d <= 4; ++d)
        if (at + d >= 2 && at + d - 2 < bytes.size()) lens.insert(at + d - 2);
  return lens;
}

// A .skeleton has no root chunk: a file cut exactly between two top-level chunks is a valid
// skeleton of fewer chunks, for Ogre and for us (nothing can tell it from one written that
// way). Every other prefix is an error. Read as Ogre does (ignore_lengths), a prefix that ends
// where a nested chunk ends, or before the first track or keyframe of its parent, is valid
// too (the lengths of its parents then disagree, which a note says). Each prefix is copied
// into a buffer of its own, so that ASan sees any read past its end.
void CheckPrefixes(bool ignore_lengths, std::size_t thin_big_files) {
  std::size_t reads = 0, accepted = 0;
  for (const std::string& name : testing::CorpusSkeletonPaths()) {
    std::vector<std::uint8_t> bytes = testing::ReadCorpusSkeleton(name);
    ASSERT_FALSE(bytes.empty());
    const std::vector<Chunk> chunks = WalkChunks(bytes);
    std::set<std::size_t> valid = {21}, nested;
    for (const Chunk& c : chunks) {
      const bool top =
          c.id != model::kSkeletonAnimationTrack && c.id != model::kSkeletonAnimationKeyframe;
      (top ? valid : nested).insert(c.end);
      nested.insert(c.children);
    }
    for (std::size_t at : valid) nested.erase(at);
    const std::set<std::size_t> dense = PrefixLengths(bytes, chunks);
    std::vector<std::size_t> lens(dense.begin(), dense.end());
    if (bytes.size() > kSmallFile)
      lens = Thin(lens, thin_big_files * kSanitizerThinning,
                  [&](std::size_t len) { return kSanitizerThinning == 1 && valid.count(len); });
    const auto t0 = std::chrono::steady_clock::now();
    for (std::size_t len : lens) {
      const std::string what = std::string(name) + " prefix " + std::to_string(len) +
                               (ignore_lengths ? " (lengths ignored)" : "");
      std::vector<std::uint8_t> prefix(bytes.begin(),
                                       bytes.begin() + static_cast<std::ptrdiff_t>(len));
      Diagnostics diag;
      os::ReadOptions o;
      o.ignore_lengths = ignore_lengths;
      Result<model::Skeleton> s = os::Read(prefix, diag, o);
      const bool may_read = valid.count(len) || (ignore_lengths && nested.count(len));
      if (!s.ok()) {
        EXPECT_FALSE(may_read) << what << ": " << s.status().ToString();
        EXPECT_EQ(s.status().code(), ErrorCode::kInvalidInput) << what;
        EXPECT_FALSE(s.status().message().empty()) << what;
        EXPECT_EQ(s.status().location().rfind("offset 0x", 0), 0u)
            << what << ": " << s.status().ToString();
      } else {
        ++accepted;
        EXPECT_TRUE(may_read) << what << " accepted";
        if (!valid.count(len)) {
          EXPECT_TRUE(diag.Names("chunk_lengths")) << what;
        }
        Diagnostics w;
        Result<std::vector<std::uint8_t>> out = os::Write(*s, {}, w);
        ASSERT_TRUE(out.ok()) << what;
        EXPECT_EQ(testing::FirstDifference(*out, prefix), "") << what;
      }
      if (::testing::Test::HasFailure()) return;
    }
    reads += lens.size();
    const double secs =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("%s: %zu of %zu prefixes in %.2f s\n", name.c_str(), lens.size(), bytes.size(),
                secs);
  }
  std::printf("%zu prefix reads, %zu accepted (valid shorter files)\n", reads, accepted);
}

TEST(SkeletonRobustness, EveryPrefixIsRejectedButAtATopLevelBoundary) { CheckPrefixes(false, 1); }

TEST(SkeletonRobustness, PrefixesReadAsOgreDoesEndAtAChunkBoundary) { CheckPrefixes(true, 4); }

// True when `message` names `offset` ("offset 0x1a3c" not followed by another hex digit).
bool NamesOffset(const std::string& message, std::size_t offset) {
  const std::string key = "offset " + HexOffset(offset);
  for (std::size_t at = message.find(key); at != std::string::npos;
       at = message.find(key, at + 1)) {
    const std::size_t next = at + key.size();
    if (next == message.size() || !std::isxdigit(static_cast<unsigned char>(message[next])))
      return true;
  }
  return false;
}

// The corruptions of one chunk header: its length +1, -1, 0, 5, 0xFFFFFFFF; its id replaced by
// 0xFFFF and by every other id of the format.
std::vector<std::pair<std::string, std::vector<std::uint8_t>>> Corruptions(
    const std::vector<std::uint8_t>& bytes, const Chunk& c) {
  std::vector<std::pair<std::string, std::vector<std::uint8_t>>> out;
  const std::uint32_t length =
      LoadUnsigned<std::uint32_t>(bytes.data() + c.start + 2, ByteOrder::kLittle);
  for (std::uint32_t l : {length + 1, length - 1, 0u, 5u, 0xFFFFFFFFu}) {
    out.emplace_back("length " + std::to_string(l), bytes);
    StoreUnsigned<std::uint32_t>(out.back().second.data() + c.start + 2, l, ByteOrder::kLittle);
  }
  for (int id : {0xFFFF, 0x1000, 0x1010, 0x2000, 0x3000, 0x4000, 0x4010, 0x4100, 0x4110, 0x5000}) {
    if (id == c.id) continue;
    out.emplace_back("id " + HexOffset(id), bytes);
    StoreUnsigned<std::uint16_t>(out.back().second.data() + c.start, static_cast<std::uint16_t>(id),
                                 ByteOrder::kLittle);
  }
  return out;
}

// Every corruption of a sampled chunk header (all of them in a small file) is an error with an
// offset, or gives a file that Ogre's walk reads: that must rewrite byte-identically, with a
// note naming the corrupted chunk's offset.
void CheckCorruptedHeaders(bool ignore_lengths) {
  {
    std::size_t cases = 0, errors = 0, kept = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (const std::string& name : testing::CorpusSkeletonPaths()) {
      std::vector<std::uint8_t> bytes = testing::ReadCorpusSkeleton(name);
      ASSERT_FALSE(bytes.empty());
      std::vector<Chunk> chunks = Sample(bytes, WalkChunks(bytes));
      if (bytes.size() > kSmallFile)
        chunks = Thin(chunks, 2 * kSanitizerThinning, [](const Chunk& c) {
          return kSanitizerThinning == 1 && c.id != model::kSkeletonAnimationKeyframe;
        });
      for (const Chunk& c : chunks) {
        for (auto& [what, bad] : Corruptions(bytes, c)) {
          ++cases;
          const std::string where = std::string(name) + " chunk at " + HexOffset(c.start) + ", " +
                                    what + (ignore_lengths ? " (lengths ignored)" : "");
          Diagnostics diag;
          os::ReadOptions o;
          o.ignore_lengths = ignore_lengths;
          Result<model::Skeleton> s = os::Read(bad, diag, o);
          if (!s.ok()) {
            ++errors;
            EXPECT_EQ(s.status().code(), ErrorCode::kInvalidInput) << where;
            EXPECT_FALSE(s.status().message().empty()) << where;
            EXPECT_EQ(s.status().location().rfind("offset 0x", 0), 0u)
                << where << ": " << s.status().ToString();
            continue;
          }
          ++kept;
          Diagnostics w;
          Result<std::vector<std::uint8_t>> out = os::Write(*s, {}, w);
          ASSERT_TRUE(out.ok()) << where << ": " << out.status().ToString();
          EXPECT_EQ(testing::FirstDifference(*out, bad), "") << where;
          bool noted = false;
          for (const Warning& n : diag.warnings())
            noted = noted || (!n.loss && NamesOffset(n.message, c.start));
          EXPECT_TRUE(noted) << where << ": accepted without a note naming the chunk";
          if (::testing::Test::HasFailure()) return;
        }
      }
    }
    const double secs =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("%s: %zu corruptions, %zu errors, %zu accepted with a note, %.2f s\n",
                ignore_lengths ? "lengths ignored" : "default", cases, errors, kept, secs);
    EXPECT_GT(errors, kept);
  }
}

TEST(SkeletonRobustness, CorruptedChunkHeadersAreErrorsOrKeptWithANote) {
  CheckCorruptedHeaders(false);
}

TEST(SkeletonRobustness, CorruptedChunkHeadersReadAsOgreDoesAreErrorsOrKeptWithANote) {
  CheckCorruptedHeaders(true);
}

TEST(SkeletonRobustness, ForeignFilesAreRejected) {
  auto expect_error = [](const std::vector<std::uint8_t>& bytes, const std::string& what) {
    Diagnostics diag;
    Result<model::Skeleton> s = os::Read(bytes, diag);
    ASSERT_FALSE(s.ok()) << what;
    EXPECT_EQ(s.status().location().rfind("offset 0x", 0), 0u) << what;
  };
  expect_error(testing::ReadBytes(testing::CorpusFile("ogre-media", "models/fish.mesh")), "a mesh");
  expect_error(testing::ReadBytes(testing::CorpusFile("ogre-media", "models/cube.mesh")), "a mesh");
  const std::string text = "<skeleton><bones/></skeleton>";
  expect_error({text.begin(), text.end()}, "XML");
}

}  // namespace
}  // namespace meshpress
