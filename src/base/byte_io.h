// SPDX-License-Identifier: GPL-3.0-or-later
// Bounds-checked little/big-endian reading and writing of unaligned values in memory.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "src/base/float32.h"

namespace meshpress {

enum class ByteOrder : std::uint8_t { kLittle, kBig };

constexpr ByteOrder kHostOrder =
    std::endian::native == std::endian::little ? ByteOrder::kLittle : ByteOrder::kBig;

template <typename T>
constexpr T ByteSwap(T v) {
  static_assert(std::is_unsigned_v<T>);
  if constexpr (sizeof(T) == 1) {
    return v;
  } else if constexpr (sizeof(T) == 2) {
    return static_cast<T>(__builtin_bswap16(v));
  } else if constexpr (sizeof(T) == 4) {
    return __builtin_bswap32(v);
  } else {
    return __builtin_bswap64(v);
  }
}

// Reverses `size` bytes in place (one component of a vertex element, say).
inline void ReverseBytes(std::uint8_t* p, std::size_t size) {
  for (std::size_t i = 0, j = size - 1; i < j; ++i, --j) std::swap(p[i], p[j]);
}

// Loads an unsigned integer stored in `order` at an arbitrary address.
template <typename T>
T LoadUnsigned(const std::uint8_t* p, ByteOrder order) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return order == kHostOrder ? v : ByteSwap(v);
}

template <typename T>
void StoreUnsigned(std::uint8_t* p, T v, ByteOrder order) {
  if (order != kHostOrder) v = ByteSwap(v);
  std::memcpy(p, &v, sizeof(T));
}

// A cursor over a byte span. Every read checks the bytes left; the caller checks `ok()` or
// the bool results. It never reads past the end.
class ByteCursor {
 public:
  ByteCursor(std::span<const std::uint8_t> data, ByteOrder order = ByteOrder::kLittle)
      : data_(data), order_(order) {}

  std::size_t offset() const { return pos_; }
  std::size_t size() const { return data_.size(); }
  std::size_t remaining() const { return data_.size() - pos_; }
  bool at_end() const { return pos_ >= data_.size(); }
  ByteOrder order() const { return order_; }
  void set_order(ByteOrder order) { order_ = order; }
  std::span<const std::uint8_t> data() const { return data_; }
  // Moves to an absolute offset; false (and no move) when it is past the end.
  bool Seek(std::size_t offset) {
    if (offset > data_.size()) return false;
    pos_ = offset;
    return true;
  }

  bool ReadU8(std::uint8_t& v) { return Read(v); }
  bool ReadU16(std::uint16_t& v) { return Read(v); }
  bool ReadU32(std::uint32_t& v) { return Read(v); }
  bool ReadBool(bool& v) {
    std::uint8_t b;
    if (!Read(b)) return false;
    v = b != 0;
    return true;
  }
  bool ReadF32(Float32& v) {
    std::uint32_t bits;
    if (!Read(bits)) return false;
    v = Float32::FromBits(bits);
    return true;
  }
  // Copies `n` raw bytes.
  bool ReadBytes(std::size_t n, std::span<const std::uint8_t>& out) {
    if (remaining() < n) return false;
    out = data_.subspan(pos_, n);
    pos_ += n;
    return true;
  }
  bool Skip(std::size_t n) {
    if (remaining() < n) return false;
    pos_ += n;
    return true;
  }
  // Reads bytes up to a terminator byte, which is consumed and not returned. False when the
  // terminator is not found before the end.
  bool ReadTerminated(std::uint8_t terminator, std::string& out) {
    const std::uint8_t* begin = data_.data() + pos_;
    const void* hit = std::memchr(begin, terminator, remaining());
    if (hit == nullptr) return false;
    std::size_t n = static_cast<std::size_t>(static_cast<const std::uint8_t*>(hit) - begin);
    out.assign(reinterpret_cast<const char*>(begin), n);
    pos_ += n + 1;
    return true;
  }
  template <typename T>
  bool Read(T& v) {
    if (remaining() < sizeof(T)) return false;
    v = LoadUnsigned<T>(data_.data() + pos_, order_);
    pos_ += sizeof(T);
    return true;
  }

 private:
  std::span<const std::uint8_t> data_;
  std::size_t pos_ = 0;
  ByteOrder order_;
};

// Appends values in a byte order to a growing buffer; supports patching earlier bytes.
class ByteSink {
 public:
  explicit ByteSink(ByteOrder order = ByteOrder::kLittle) : order_(order) {}

  std::size_t size() const { return bytes_.size(); }
  ByteOrder order() const { return order_; }
  void Reserve(std::size_t n) { bytes_.reserve(n); }

  void U8(std::uint8_t v) { bytes_.push_back(v); }
  void Bool(bool v) { bytes_.push_back(v ? 1 : 0); }
  void U16(std::uint16_t v) { Put(v); }
  void U32(std::uint32_t v) { Put(v); }
  void F32(Float32 v) { Put(v.bits()); }
  void Bytes(std::span<const std::uint8_t> b) { bytes_.insert(bytes_.end(), b.begin(), b.end()); }
  void Text(std::string_view s) {
    bytes_.insert(bytes_.end(), reinterpret_cast<const std::uint8_t*>(s.data()),
                  reinterpret_cast<const std::uint8_t*>(s.data()) + s.size());
  }
  void PatchU32(std::size_t at, std::uint32_t v) { StoreUnsigned(bytes_.data() + at, v, order_); }
  // Grows the buffer by n bytes and returns a pointer to them (valid until the next append).
  std::uint8_t* Grow(std::size_t n) {
    std::size_t at = bytes_.size();
    bytes_.resize(at + n);
    return bytes_.data() + at;
  }

  std::vector<std::uint8_t>& bytes() { return bytes_; }
  std::vector<std::uint8_t> Take() { return std::move(bytes_); }

  // The chunk framing of the Ogre and 3DS formats: a u16 id and a u32 length that counts the
  // whole chunk (these 6 bytes and everything nested), patched when the chunk is closed.
  void BeginChunk(std::uint16_t id) {
    open_.push_back(bytes_.size());
    U16(id);
    U32(0);
  }
  // Closes the innermost chunk and gives its id; false (length left 0) when the chunk is too
  // large for a u32.
  bool EndChunk(std::uint16_t& id) {
    const std::size_t at = open_.back();
    open_.pop_back();
    id = LoadUnsigned<std::uint16_t>(bytes_.data() + at, order_);
    const std::size_t len = bytes_.size() - at;
    if (len > 0xFFFFFFFFu) return false;
    PatchU32(at + 2, static_cast<std::uint32_t>(len));
    return true;
  }

 private:
  template <typename T>
  void Put(T v) {
    std::uint8_t buf[sizeof(T)];
    StoreUnsigned(buf, v, order_);
    bytes_.insert(bytes_.end(), buf, buf + sizeof(T));
  }

  std::vector<std::uint8_t> bytes_;
  ByteOrder order_;
  std::vector<std::size_t> open_;  // starts of the open chunks
};

// "0x1a3c"
std::string HexOffset(std::size_t offset);

}  // namespace meshpress
