// SPDX-License-Identifier: GPL-3.0-or-later
// Where writers' bytes go: an atomic file written in pieces, the text buffer that hands them
// over, and the big blocks that may be backed by huge pages.
#include "src/base/output.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "src/base/file_io.h"
#include "src/base/page_buffer.h"
#include "tests/test_util.h"

namespace meshpress {
namespace {

std::vector<std::uint8_t> Bytes(std::string_view s) { return {s.begin(), s.end()}; }

// The files in `dir`, by name.
std::vector<std::string> Files(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(AtomicFile, PiecesBecomeTheFileOnlyAtCommit) {
  testing::TempDir dir;
  const std::string path = (dir / "out.txt").string();
  testing::WriteBytes(path, Bytes("old"));
  Result<AtomicFile> file = AtomicFile::Create(path);
  ASSERT_TRUE(file.ok()) << file.status().ToString();
  ASSERT_TRUE(file->Write(Bytes("new ")).ok());
  ASSERT_TRUE(file->Write(Bytes("content")).ok());
  EXPECT_EQ(testing::ReadText(path), "old");  // not yet
  EXPECT_EQ(Files(dir.path()).size(), 2u);    // the temporary file beside it
  ASSERT_TRUE(file->Commit().ok());
  EXPECT_EQ(testing::ReadText(path), "new content");
  EXPECT_EQ(Files(dir.path()), std::vector<std::string>{"out.txt"});
  EXPECT_EQ(std::filesystem::status(path).permissions() & std::filesystem::perms::all,
            std::filesystem::perms(0644));
  EXPECT_FALSE(file->Write(Bytes("more")).ok());  // committed: closed
}

TEST(AtomicFile, DroppedWithoutCommitLeavesTheOldFileAndNoTemporary) {
  testing::TempDir dir;
  const std::string path = (dir / "out.txt").string();
  testing::WriteBytes(path, Bytes("old"));
  {
    Result<AtomicFile> file = AtomicFile::Create(path);
    ASSERT_TRUE(file.ok());
    ASSERT_TRUE(file->Write(Bytes("half of it")).ok());
  }
  EXPECT_EQ(testing::ReadText(path), "old");
  EXPECT_EQ(Files(dir.path()), std::vector<std::string>{"out.txt"});
  // Moved: only the last owner commits or discards.
  Result<AtomicFile> a = AtomicFile::Create(path);
  ASSERT_TRUE(a.ok());
  AtomicFile b = std::move(*a);
  ASSERT_TRUE(b.Write(Bytes("moved")).ok());
  ASSERT_TRUE(b.Commit().ok());
  EXPECT_EQ(testing::ReadText(path), "moved");
}

TEST(AtomicFile, AFolderThatIsNotThereIsAnIoError) {
  testing::TempDir dir;
  Result<AtomicFile> file = AtomicFile::Create((dir / "no" / "out.txt").string());
  ASSERT_FALSE(file.ok());
  EXPECT_EQ(file.status().code(), ErrorCode::kIoError);
  EXPECT_NE(file.status().message().find("no/out.txt"), std::string::npos);
}

// An output that keeps what it is given, in pieces, and can be told to fail.
class Recorder final : public ByteOutput {
 public:
  Status Write(std::span<const std::uint8_t> b) override {
    if (fail_after == 0) return {ErrorCode::kIoError, "disk full"};
    --fail_after;
    pieces.emplace_back(b.begin(), b.end());
    return Status::Ok();
  }
  std::string Text() const {
    std::string s;
    for (const auto& p : pieces) s.append(p.begin(), p.end());
    return s;
  }
  std::vector<std::vector<std::uint8_t>> pieces;
  int fail_after = 1 << 30;
};

TEST(OutputBuffer, HandsOverFullBuffersAndAPieceLargerThanOne) {
  Recorder out;
  OutputBuffer buffer(out, 8);
  std::string expected;
  for (const char* piece : {"abc", "defgh", "ij", "a piece of more than eight bytes", "k"}) {
    buffer.Put(piece);
    expected += piece;
  }
  buffer.Fill(3, '\t');
  buffer.Put('!');
  expected += "\t\t\t!";
  EXPECT_TRUE(out.pieces.size() >= 3u);  // handed over while filling, not all at the end
  ASSERT_TRUE(buffer.Finish().ok());
  EXPECT_EQ(out.Text(), expected);
  for (const auto& p : out.pieces) EXPECT_FALSE(p.empty());
}

TEST(OutputBuffer, FinishGivesTheFirstFailure) {
  Recorder out;
  out.fail_after = 1;
  OutputBuffer buffer(out, 4);
  for (int i = 0; i < 10; ++i) buffer.Put("xyz");
  const Status s = buffer.Finish();
  EXPECT_EQ(s.code(), ErrorCode::kIoError);
  EXPECT_EQ(s.message(), "disk full");
  EXPECT_EQ(out.pieces.size(), 1u);  // nothing handed over after the failure
}

TEST(PageBuffer, BlocksAreZeroedWritableAndMovable) {
  for (std::size_t bytes : {std::size_t{0}, std::size_t{100}, PageBuffer::kHugeFrom - 1,
                            PageBuffer::kHugeFrom, std::size_t{5} << 20}) {
    PageBuffer b(bytes);
    ASSERT_NE(b.data(), nullptr);
    EXPECT_EQ(b.size(), bytes);
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(b.data()) % alignof(std::max_align_t), 0u);
    auto* p = static_cast<std::uint8_t*>(b.data());
    std::size_t nonzero = 0;
    for (std::size_t i = 0; i < bytes; ++i) nonzero += p[i] != 0;
    EXPECT_EQ(nonzero, 0u) << bytes;
    if (bytes != 0) {
      std::memset(p, 0xAB, bytes);
      PageBuffer moved = std::move(b);
      EXPECT_EQ(moved.data(), p);
      EXPECT_EQ(static_cast<std::uint8_t*>(moved.data())[bytes - 1], 0xAB);
      EXPECT_EQ(b.data(), nullptr);  // NOLINT(bugprone-use-after-move): moved-from is empty
    }
  }
}

}  // namespace
}  // namespace meshpress
