// SPDX-License-Identifier: GPL-3.0-or-later
// Working memory that a thread keeps from call to call while it is small: one rule for every
// scratch of the library.
#pragma once

#include <cstddef>
#include <exception>
#include <utility>
#include <vector>

namespace meshpress {

// A thread keeps a scratch for its next call while the scratch holds at most this many bytes;
// a bigger one is freed when the call ends. Small meshes would otherwise spend a good part of
// their time allocating it anew (docs/benchmarks.md, optimizer), and a big mesh's scratch
// would stay allocated after its call.
inline constexpr std::size_t kKeptScratchBytes = std::size_t{1} << 18;

// The bytes the vectors hold (their capacity): what a scratch's Bytes() counts.
template <class... Vector>
std::size_t CapacityBytes(const Vector&... v) {
  return (std::size_t{0} + ... + (v.capacity() * sizeof(typename Vector::value_type)));
}

// The calling thread's scratch of type T (default-constructible, with `std::size_t Bytes()
// const`) for this object's lifetime: the one the thread kept from its last call (a default T
// the first time), kept again at the end if its Bytes() are at most kKeptScratchBytes, else
// freed. Freed too when an exception ends the lifetime: a scratch with an invariant between
// calls (a table left all unmarked, say) may be half-updated then, so a kept scratch is
// always one that a call finished with. T's contents are whatever the last call left: the
// user clears or assigns what it reads.
template <class T>
class ThreadScratch {
 public:
  ThreadScratch() : scratch_(std::exchange(Kept(), T{})) {}
  ~ThreadScratch() {
    if (std::uncaught_exceptions() == exceptions_ && scratch_.Bytes() <= kKeptScratchBytes)
      Kept() = std::move(scratch_);
  }
  ThreadScratch(const ThreadScratch&) = delete;
  ThreadScratch& operator=(const ThreadScratch&) = delete;

  T& operator*() { return scratch_; }
  const T& operator*() const { return scratch_; }
  T* operator->() { return &scratch_; }
  const T* operator->() const { return &scratch_; }

 private:
  static T& Kept() {
    thread_local T kept;
    return kept;
  }
  T scratch_;
  int exceptions_ = std::uncaught_exceptions();  // unwinding at the end if it grew
};

// A scratch per worker of a ParallelFor (parallel.h) over `workers` threads: worker 0, the
// calling thread, has its ThreadScratch; the others have one each for this object's lifetime.
template <class T>
class WorkerScratch {
 public:
  explicit WorkerScratch(unsigned workers) : others_(workers > 1 ? workers - 1 : 0) {}
  T& operator[](unsigned worker) { return worker == 0 ? *caller_ : others_[worker - 1]; }

 private:
  ThreadScratch<T> caller_;
  std::vector<T> others_;
};

}  // namespace meshpress
