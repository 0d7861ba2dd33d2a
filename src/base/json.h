// SPDX-License-Identifier: GPL-3.0-or-later
// A minimal streaming JSON writer for reports and --json output (stable key order).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace meshpress {

// Writes compact-but-readable JSON: objects and arrays with two-space indentation. The caller
// pairs Begin/End calls; keys are written in call order, so output is stable.
class JsonWriter {
 public:
  JsonWriter& BeginObject(std::string_view key = {});
  JsonWriter& EndObject();
  JsonWriter& BeginArray(std::string_view key = {});
  JsonWriter& EndArray();
  JsonWriter& String(std::string_view key, std::string_view value);
  JsonWriter& Int(std::string_view key, std::int64_t value);
  JsonWriter& UInt(std::string_view key, std::uint64_t value);
  // Shortest round-trip form; non-finite values are written as null.
  JsonWriter& Double(std::string_view key, double value);
  // A float read from a file: its shortest round-trip form as a float (1.1666666, not the
  // double digits of the same value); non-finite values are written as null.
  JsonWriter& Float(std::string_view key, float value);
  JsonWriter& Bool(std::string_view key, bool value);
  JsonWriter& Null(std::string_view key);
  // Array elements: call with an empty key.
  const std::string& str() const { return out_; }

  static std::string Escape(std::string_view s);

 private:
  void Key(std::string_view key);
  std::string out_;
  std::vector<bool> first_;  // per open container: nothing written yet
};

}  // namespace meshpress
