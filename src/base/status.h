// SPDX-License-Identifier: GPL-3.0-or-later
// Status and Result<T>: how every library call reports failure (code, message, location).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <variant>

namespace meshpress {

// Error classes. The CLI maps them to its documented exit codes (README.md, "Exit codes").
enum class ErrorCode : std::uint8_t {
  kOk = 0,
  kInvalidInput,  // the input bytes are not a valid file of the format (exit 2)
  kIoError,       // a file could not be read (exit 2) or written (exit 4)
  kUnsupported,   // valid input, but something we cannot process (exit 3)
  kProcessing,    // an algorithm failed (exit 3)
  kStrict,        // a warning turned into an error by the caller's strict mode (exit 5)
};

// The caller's setting a failure concerns, so that a front end can name its own control for
// it (the CLI its flag) while the message stays in the library's terms.
enum class Setting : std::uint8_t {
  kNone = 0,
  kIgnoreLengths,       // formats::ReadOptions::ignore_lengths would read the file by content
  kVersionOrByteOrder,  // formats::WriteOptions::version / byte_order, where they do not apply
  kDraco,               // formats::WriteOptions::draco, off where compression cannot be
  kMaxError,            // formats::WriteOptions::max_error, too small for the model
};

// A failure with a human message. `location` names where in the input the problem is:
// "offset 0x1a3c, M_MESH/M_SUBMESH[2]/M_GEOMETRY" for binary files, "line 12" for text.
class [[nodiscard]] Status {
 public:
  Status() = default;
  Status(ErrorCode code, std::string message, std::string location = {})
      : code_(code), message_(std::move(message)), location_(std::move(location)) {}

  static Status Ok() { return {}; }
  bool ok() const { return code_ == ErrorCode::kOk; }
  ErrorCode code() const { return code_; }
  const std::string& message() const { return message_; }
  const std::string& location() const { return location_; }
  Setting setting() const { return setting_; }
  // The same failure with `setting` named (see Setting).
  Status About(Setting setting) && {
    setting_ = setting;
    return std::move(*this);
  }
  // The same failure at another location (a caller adding the file it read, say).
  Status At(std::string location) const {
    Status s = *this;
    s.location_ = std::move(location);
    return s;
  }
  // "location: message", or just the message when there is no location.
  std::string ToString() const;

 private:
  ErrorCode code_ = ErrorCode::kOk;
  std::string message_;
  std::string location_;
  Setting setting_ = Setting::kNone;
};

inline Status InvalidInput(std::string message, std::string location = {}) {
  return {ErrorCode::kInvalidInput, std::move(message), std::move(location)};
}

// Either a value or a failed Status.
template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : v_(std::move(value)) {}         // NOLINT: implicit on purpose
  Result(Status status) : v_(std::move(status)) {}  // NOLINT: must not be ok

  bool ok() const { return std::holds_alternative<T>(v_); }
  const Status& status() const {
    static const Status kOk;
    return ok() ? kOk : std::get<Status>(v_);
  }
  T& value() & { return std::get<T>(v_); }
  const T& value() const& { return std::get<T>(v_); }
  T&& value() && { return std::get<T>(std::move(v_)); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }

 private:
  std::variant<T, Status> v_;
};

}  // namespace meshpress

#define MESHPRESS_CONCAT_INNER(a, b) a##b
#define MESHPRESS_CONCAT(a, b) MESHPRESS_CONCAT_INNER(a, b)

// Returns the Status from the enclosing function when `expr` is not ok.
#define RETURN_IF_ERROR(expr)             \
  do {                                    \
    ::meshpress::Status status_ = (expr); \
    if (!status_.ok()) return status_;    \
  } while (false)

// `ASSIGN_OR_RETURN(auto x, F())`: x = F().value(), or return its Status.
#define ASSIGN_OR_RETURN(lhs, expr) \
  ASSIGN_OR_RETURN_IMPL(MESHPRESS_CONCAT(result_, __LINE__), lhs, expr)
#define ASSIGN_OR_RETURN_IMPL(tmp, lhs, expr) \
  auto tmp = (expr);                          \
  if (!tmp.ok()) return tmp.status();         \
  lhs = std::move(tmp).value()
