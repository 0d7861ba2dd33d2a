// SPDX-License-Identifier: GPL-3.0-or-later
// The scratch policy: a thread keeps its scratch from call to call while it is small, never
// after an exception, and each worker of a parallel loop has its own.
#include "src/base/scratch.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <stdexcept>
#include <thread>
#include <vector>

#include "src/base/parallel.h"

namespace meshpress {
namespace {

// A scratch type of its own per test, so that no test sees another's kept scratch.
template <int kTest>
struct Scratch {
  std::vector<std::uint64_t> values;
  std::vector<std::uint8_t> bytes;
  std::size_t Bytes() const { return CapacityBytes(values, bytes); }
};

TEST(Scratch, CapacityBytesCountsEveryVector) {
  std::vector<std::uint64_t> a;
  std::vector<std::uint8_t> b;
  a.reserve(10);
  b.reserve(3);
  EXPECT_EQ(CapacityBytes(a, b), a.capacity() * 8 + b.capacity());
  EXPECT_EQ(CapacityBytes(), 0u);
}

TEST(Scratch, SmallScratchIsKeptForTheNextCall) {
  const std::uint64_t* storage = nullptr;
  {
    ThreadScratch<Scratch<1>> s;
    EXPECT_EQ(s->values.capacity(), 0u);  // the first call: a default one
    s->values.assign(100, 7);
    storage = s->values.data();
  }
  ThreadScratch<Scratch<1>> s;
  EXPECT_EQ(s->values.data(), storage);  // the same storage, contents as left
  EXPECT_EQ(s->values.size(), 100u);
}

TEST(Scratch, BigScratchIsFreed) {
  {
    ThreadScratch<Scratch<2>> s;
    s->bytes.resize(kKeptScratchBytes);  // at the limit: kept
  }
  {
    ThreadScratch<Scratch<2>> s;
    EXPECT_GE(s->bytes.capacity(), kKeptScratchBytes);
    s->bytes.resize(kKeptScratchBytes + 1);  // over it: freed
  }
  ThreadScratch<Scratch<2>> s;
  EXPECT_EQ(s->bytes.capacity(), 0u);
}

TEST(Scratch, ScratchIsFreedWhenAnExceptionEndsItsUse) {
  {
    ThreadScratch<Scratch<3>> s;
    s->values.assign(10, 1);
  }
  try {
    ThreadScratch<Scratch<3>> s;
    EXPECT_EQ(s->values.size(), 10u);
    s->values[0] = 2;  // an invariant broken mid-call, say
    throw std::runtime_error("fails");
  } catch (const std::runtime_error&) {
  }
  ThreadScratch<Scratch<3>> s;
  EXPECT_EQ(s->values.capacity(), 0u);
}

TEST(Scratch, ScratchTakenDuringUnwindingIsKept) {
  // A scratch whose use starts and ends within one unwinding (in a destructor) is a call that
  // finished: it is kept.
  struct UsesScratch {
    ~UsesScratch() {
      ThreadScratch<Scratch<4>> s;
      s->values.assign(5, 1);
    }
  };
  try {
    UsesScratch u;
    throw std::runtime_error("fails");
  } catch (const std::runtime_error&) {
  }
  ThreadScratch<Scratch<4>> s;
  EXPECT_EQ(s->values.size(), 5u);
}

TEST(Scratch, EachThreadKeepsItsOwn) {
  {
    ThreadScratch<Scratch<5>> s;
    s->values.assign(3, 1);
  }
  std::thread([] {
    ThreadScratch<Scratch<5>> s;
    EXPECT_EQ(s->values.capacity(), 0u);
  }).join();
  ThreadScratch<Scratch<5>> s;
  EXPECT_EQ(s->values.size(), 3u);
}

TEST(Scratch, WorkerZeroHasTheCallersScratchAndTheOthersTheirOwn) {
  {
    ThreadScratch<Scratch<6>> s;
    s->values.assign(4, 1);
  }
  constexpr unsigned kWorkers = 3;
  std::vector<const Scratch<6>*> seen(kWorkers, nullptr);
  {
    WorkerScratch<Scratch<6>> scratch(kWorkers);
    EXPECT_EQ(scratch[0].values.size(), 4u);
    for (unsigned w = 0; w < kWorkers; ++w) seen[w] = &scratch[w];
    ParallelFor(30, kWorkers,
                [&](std::size_t, unsigned worker) { scratch[worker].values.push_back(worker); });
  }
  EXPECT_NE(seen[0], seen[1]);
  EXPECT_NE(seen[1], seen[2]);
  ThreadScratch<Scratch<6>> s;
  EXPECT_GE(s->values.size(), 4u);  // worker 0's, kept for the calling thread
  for (std::size_t i = 4; i < s->values.size(); ++i) EXPECT_EQ(s->values[i], 0u);
}

}  // namespace
}  // namespace meshpress
