// SPDX-License-Identifier: GPL-3.0-or-later
// A large block of fresh memory that the kernel may back with 2 MB pages.
//
// Why: on these machines the first touch of each 4 KB page costs a page fault of several
// microseconds, so filling 1 MB of fresh memory costs about 1.9 ms, often more than the work
// done in it. A range marked for transparent huge pages (madvise, Debian's default THP mode)
// is mapped 2 MB per fault: filling 2 MB then costs no measurable time (docs/benchmarks.md).
// The price is memory: a touched 2 MB page is resident whole. So this is for big working
// arrays whose size is known up front (a document's element table), not for everything.
// Where the kernel gives no huge pages the block is ordinary memory.
#pragma once

#include <cstddef>

namespace meshpress {

class PageBuffer {
 public:
  PageBuffer() = default;
  // Zero-filled, at least `bytes` long, aligned for any type. Throws std::bad_alloc.
  explicit PageBuffer(std::size_t bytes);
  PageBuffer(PageBuffer&& other) noexcept { *this = static_cast<PageBuffer&&>(other); }
  PageBuffer& operator=(PageBuffer&& other) noexcept;
  PageBuffer(const PageBuffer&) = delete;
  PageBuffer& operator=(const PageBuffer&) = delete;
  ~PageBuffer() { Release(); }

  void* data() const { return data_; }
  std::size_t size() const { return size_; }

  // Below this, a block is ordinary heap memory (a huge page's 2 MB would be mostly waste).
  static constexpr std::size_t kHugeFrom = std::size_t{256} << 10;

 private:
  void Release();
  void* data_ = nullptr;
  std::size_t size_ = 0;
  void* map_ = nullptr;  // the mapping, when mapped (else data_ is from operator new)
  std::size_t map_size_ = 0;
};

}  // namespace meshpress
