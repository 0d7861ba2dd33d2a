// SPDX-License-Identifier: GPL-3.0-or-later
#include "src/base/page_buffer.h"

#include <sys/mman.h>

#include <cstdint>
#include <cstring>
#include <new>

namespace meshpress {
namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;

std::size_t RoundUp(std::size_t n, std::size_t to) { return (n + to - 1) / to * to; }

}  // namespace

PageBuffer::PageBuffer(std::size_t bytes) : size_(bytes) {
  if (bytes < kHugeFrom) {
    data_ = ::operator new(bytes == 0 ? 1 : bytes);
    std::memset(data_, 0, bytes);
    return;
  }
  // A mapping with a 2 MB-aligned start inside it, and the range from there marked.
  const std::size_t length = RoundUp(bytes, kHugePage);
  map_size_ = length + kHugePage;
  map_ = ::mmap(nullptr, map_size_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (map_ == MAP_FAILED) {
    map_ = nullptr;
    throw std::bad_alloc();
  }
  const auto start = reinterpret_cast<std::uintptr_t>(map_);
  const std::uintptr_t aligned = RoundUp(start, kHugePage);
  data_ = reinterpret_cast<void*>(aligned);
  // Advice only: without it (no THP in this kernel) the memory is still there.
  (void)::madvise(data_, length, MADV_HUGEPAGE);
}

PageBuffer& PageBuffer::operator=(PageBuffer&& other) noexcept {
  if (this == &other) return *this;
  Release();
  data_ = other.data_;
  size_ = other.size_;
  map_ = other.map_;
  map_size_ = other.map_size_;
  other.data_ = other.map_ = nullptr;
  other.size_ = other.map_size_ = 0;
  return *this;
}

void PageBuffer::Release() {
  if (map_ != nullptr)
    ::munmap(map_, map_size_);
  else if (data_ != nullptr)
    ::operator delete(data_);
  data_ = map_ = nullptr;
  size_ = map_size_ = 0;
}

}  // namespace meshpress
