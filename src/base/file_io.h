// SPDX-License-Identifier: GPL-3.0-or-later
// Whole-file reading and atomic writing (temporary file in the same folder, then rename).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "src/base/output.h"
#include "src/base/status.h"

namespace meshpress {

// Reads a whole file. Errors have code kIoError.
Result<std::vector<std::uint8_t>> ReadFile(const std::string& path);

// A whole file, mapped read-only (no copy into fresh memory: that costs page faults), or
// read into memory when it cannot be mapped. Move-only.
class FileBytes {
 public:
  static Result<FileBytes> Open(const std::string& path);
  FileBytes(FileBytes&& other) noexcept { *this = std::move(other); }
  FileBytes& operator=(FileBytes&& other) noexcept;
  FileBytes(const FileBytes&) = delete;
  FileBytes& operator=(const FileBytes&) = delete;
  ~FileBytes();
  std::span<const std::uint8_t> bytes() const { return {data_, size_}; }

 private:
  FileBytes() = default;
  const std::uint8_t* data_ = nullptr;
  std::size_t size_ = 0;
  bool mapped_ = false;
  std::vector<std::uint8_t> copy_;
};

// A file written in pieces that appears under its name whole or not at all: the pieces go
// to a temporary file beside `path`, which Commit() renames over `path` (no fsync: this
// protects against our own failures, not against a power cut). Destroyed without a
// successful Commit(), it removes the temporary file and `path` keeps its old content.
// Errors have code kIoError. Move-only.
class AtomicFile final : public ByteOutput {
 public:
  static Result<AtomicFile> Create(const std::string& path);
  AtomicFile(AtomicFile&& other) noexcept { *this = std::move(other); }
  AtomicFile& operator=(AtomicFile&& other) noexcept;
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile() override { Discard(); }

  Status Write(std::span<const std::uint8_t> bytes) override;
  Status Commit();

 private:
  AtomicFile() = default;
  Status Fail(const char* what);
  void Discard();

  std::string path_;
  std::string tmp_;
  int fd_ = -1;
};

// Writes `bytes` to `path` so that `path` either keeps its old content or gets all the new
// bytes: the data go to a temporary file beside it, which is then renamed over `path`
// (no fsync: this protects against our own failures, not against a power cut).
// On failure no temporary file is left. Errors have code kIoError.
Status WriteFileAtomic(const std::string& path, std::span<const std::uint8_t> bytes);

}  // namespace meshpress
