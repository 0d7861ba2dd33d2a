// SPDX-License-Identifier: GPL-3.0-or-later
// Helpers for the test suites: corpus files, temporary folders, byte comparison, subprocesses.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace meshpress::testing {

// The corpus of real files: $MESHPRESS_CORPUS when set, else ../shared/corpus beside the
// project (set by CMake).
std::filesystem::path CorpusDir();
// Whether CorpusDir() exists. The test programs that need it skip every test, with one
// message, when it does not (tests/corpus_main.cc); ctest's `corpus` test says so once.
bool HaveCorpus();
// Sorted paths of the regular files in CorpusDir()/<sub> (none when it is missing).
std::vector<std::filesystem::path> CorpusFiles(const std::string& sub);
std::filesystem::path CorpusFile(const std::string& sub, const std::string& name);

std::vector<std::uint8_t> ReadBytes(const std::filesystem::path& path);
void WriteBytes(const std::filesystem::path& path, const std::vector<std::uint8_t>& bytes);
std::string ReadText(const std::filesystem::path& path);

// "" when equal, else where and how two byte strings first differ.
std::string FirstDifference(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b);

// A fresh folder under the system temporary folder, removed with its content at the end.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

struct CommandResult {
  int exit_code = -1;  // -1 when the process did not exit normally
  std::string out;     // standard output
  std::string err;     // standard error
};
// Runs argv[0] with arguments (no shell), in `cwd` if given, with a time limit.
CommandResult Run(const std::vector<std::string>& argv, const std::filesystem::path& cwd = {},
                  int timeout_seconds = 120);
// True when `program` is found on PATH.
bool HaveProgram(const std::string& program);

// The meshpress binary under test (set by CMake).
std::string MeshpressBinary();

}  // namespace meshpress::testing
