// SPDX-License-Identifier: GPL-3.0-or-later
// A parallel loop over independent items, for work whose result must not depend on the
// schedule (each item writes only its own output).
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace meshpress {

inline constexpr std::size_t kMaxThreads = 16;

// Threads for `requested` (0: one per core), at most kMaxThreads and at most `items`.
inline unsigned ThreadCount(int requested, std::size_t items) {
  unsigned t = requested > 0 ? static_cast<unsigned>(requested)
                             : std::max(1u, std::thread::hardware_concurrency());
  return static_cast<unsigned>(std::clamp<std::size_t>(std::min<std::size_t>(t, kMaxThreads), 1,
                                                       std::max<std::size_t>(items, 1)));
}

// Calls fn(i, worker) for every i in [0, n), on `threads` threads (the caller's one of them,
// worker 0), each taking the next i when it is free.
template <class Fn>
void ParallelFor(std::size_t n, unsigned threads, Fn&& fn) {
  std::atomic<std::size_t> next{0};
  auto work = [&](unsigned worker) {
    for (std::size_t i; (i = next.fetch_add(1, std::memory_order_relaxed)) < n;) fn(i, worker);
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work, t);
  work(0);
  for (std::thread& t : pool) t.join();
}

}  // namespace meshpress
