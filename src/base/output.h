// SPDX-License-Identifier: GPL-3.0-or-later
// Where a writer's bytes go as it makes them: a file (AtomicFile, file_io.h) or memory
// (VectorOutput), and the fixed buffer a text writer fills between two hand-overs.
//
// Why not a whole std::vector per output: on these machines fresh memory costs about 2 ms per
// MB in page faults, so a 1 MB document built in memory and then written costs more than
// making it; written 64 KB at a time from one reused buffer it costs nothing extra.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <span>
#include <string_view>
#include <vector>

#include "src/base/status.h"

namespace meshpress {

class ByteOutput {
 public:
  virtual ~ByteOutput() = default;
  // Appends `bytes`; an error (kIoError) means the output is unusable.
  virtual Status Write(std::span<const std::uint8_t> bytes) = 0;
};

// Hands a whole output made in memory (or the error that came instead) to `out`.
inline Status WriteResult(const Result<std::vector<std::uint8_t>>& bytes, ByteOutput& out) {
  if (!bytes.ok()) return bytes.status();
  return out.Write(*bytes);
}

// The bytes in memory, for callers that want them (tests, an embedded file, a library user).
class VectorOutput final : public ByteOutput {
 public:
  Status Write(std::span<const std::uint8_t> b) override {
    bytes.insert(bytes.end(), b.begin(), b.end());
    return Status::Ok();
  }
  std::vector<std::uint8_t> bytes;
};

// A text writer's buffer: pieces are copied into a fixed buffer that is handed to `out`
// whenever the next piece does not fit (a larger piece gets a larger buffer for itself).
// Finish() hands over the rest and gives the first error of any hand-over; after an error
// the text still goes into the buffer but is not handed over.
class OutputBuffer {
 public:
  explicit OutputBuffer(ByteOutput& out, std::size_t capacity = 64 * 1024)
      : out_(out), buffer_(capacity) {}

  // n bytes to fill now (valid until the next call).
  std::uint8_t* Room(std::size_t n) {
    if (n > buffer_.size() - used_) MakeRoom(n);
    std::uint8_t* at = buffer_.data() + used_;
    used_ += n;
    return at;
  }
  void Put(std::string_view s) {
    if (!s.empty()) std::memcpy(Room(s.size()), s.data(), s.size());
  }
  void Put(char c) { *Room(1) = static_cast<std::uint8_t>(c); }
  void Fill(std::size_t n, char c) {
    if (n != 0) std::memset(Room(n), c, n);
  }
  Status Finish() {
    HandOver();
    return status_;
  }

 private:
  void HandOver() {
    if (used_ != 0 && status_.ok()) status_ = out_.Write({buffer_.data(), used_});
    used_ = 0;
  }
  void MakeRoom(std::size_t n) {
    HandOver();
    if (n > buffer_.size()) buffer_.resize(n);
  }

  ByteOutput& out_;
  std::vector<std::uint8_t> buffer_;
  std::size_t used_ = 0;
  Status status_;
};

}  // namespace meshpress
