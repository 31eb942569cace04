#include "skitter/core/worker_pool.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace skitter::core {
namespace {

struct Range {
  std::size_t begin;
  std::size_t end;
  std::thread::id thread;
};

// Every fn(begin, end) call of one pass, sorted by begin.
std::vector<Range> ranges_of_pass(WorkerPool& pool, std::size_t count, std::size_t min_per_range) {
  std::mutex mutex;
  std::vector<Range> ranges;
  pool.parallel_for(
      count,
      [&](std::size_t begin, std::size_t end) {
        const std::lock_guard<std::mutex> lock(mutex);
        ranges.push_back(Range{begin, end, std::this_thread::get_id()});
      },
      min_per_range);
  std::sort(ranges.begin(), ranges.end(),
            [](const Range& a, const Range& b) { return a.begin < b.begin; });
  return ranges;
}

// The number of ranges the header promises: one per thread, fewer so that each holds at least
// min_per_range items, none for no items.
std::size_t expected_range_count(std::size_t count, int threads, std::size_t min_per_range) {
  if (count == 0) return 0;
  const std::size_t by_size = count / std::max<std::size_t>(min_per_range, 1);
  return std::clamp<std::size_t>(by_size, 1, static_cast<std::size_t>(threads));
}

TEST(WorkerPool, RangesCoverEveryIndexExactlyOnce) {
  for (const int threads : {1, 2, 3, 4, 8}) {
    WorkerPool pool(threads);
    ASSERT_EQ(pool.thread_count(), threads);
    for (const std::size_t count : {0u, 1u, 2u, 3u, 5u, 7u, 8u, 9u, 100u, 1000u, 1001u}) {
      for (const std::size_t min_per_range : {0u, 1u, 2u, 3u, 10u, 64u, 2000u}) {
        SCOPED_TRACE("threads " + std::to_string(threads) + ", count " + std::to_string(count) +
                     ", min_per_range " + std::to_string(min_per_range));
        const std::vector<Range> ranges = ranges_of_pass(pool, count, min_per_range);
        ASSERT_EQ(ranges.size(), expected_range_count(count, threads, min_per_range));
        std::size_t next = 0;
        std::size_t smallest = count;
        std::size_t largest = 0;
        for (std::size_t i = 0; i < ranges.size(); ++i) {
          const std::size_t size = ranges[i].end - ranges[i].begin;
          EXPECT_EQ(ranges[i].begin, next) << "range " << i;
          EXPECT_GT(ranges[i].end, ranges[i].begin) << "range " << i;
          // Larger ranges first: with contiguity and sizes at most one apart, this fixes the split.
          if (i > 0) {
            EXPECT_LE(size, ranges[i - 1].end - ranges[i - 1].begin) << "range " << i;
          }
          smallest = std::min(smallest, size);
          largest = std::max(largest, size);
          next = ranges[i].end;
        }
        EXPECT_EQ(next, count);
        if (!ranges.empty()) {
          EXPECT_LE(largest - smallest, 1u);
          if (count >= min_per_range) {
            EXPECT_GE(smallest, min_per_range);
          }
        }
      }
    }
  }
}

TEST(WorkerPool, SplitDependsOnlyOnCountThreadsAndMinimum) {
  WorkerPool a(4);
  WorkerPool b(4);
  for (const std::size_t count : {3u, 17u, 1000u}) {
    for (const std::size_t min_per_range : {1u, 5u}) {
      const std::vector<Range> first = ranges_of_pass(a, count, min_per_range);
      for (int repeat = 0; repeat < 3; ++repeat) {
        for (WorkerPool* pool : {&a, &b}) {
          const std::vector<Range> again = ranges_of_pass(*pool, count, min_per_range);
          ASSERT_EQ(again.size(), first.size());
          for (std::size_t i = 0; i < first.size(); ++i) {
            EXPECT_EQ(again[i].begin, first[i].begin);
            EXPECT_EQ(again[i].end, first[i].end);
          }
        }
      }
    }
  }
}

TEST(WorkerPool, CallerRunsFirstRangeAndWorkersTheOthers) {
  WorkerPool pool(8);
  // Each range waits until all eight have started, so no thread can run two of them: the caller
  // cannot take over a worker's range, and every worker must run one.
  std::atomic<int> started{0};
  std::atomic<bool> all_started{true};
  std::mutex mutex;
  std::vector<Range> ranges;
  pool.parallel_for(8, [&](std::size_t begin, std::size_t end) {
    ++started;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (started.load() < 8) {
      if (std::chrono::steady_clock::now() > deadline) {
        all_started = false;
        break;
      }
      std::this_thread::yield();
    }
    const std::lock_guard<std::mutex> lock(mutex);
    ranges.push_back(Range{begin, end, std::this_thread::get_id()});
  });
  ASSERT_TRUE(all_started.load());
  ASSERT_EQ(ranges.size(), 8u);
  std::set<std::thread::id> threads;
  for (const Range& r : ranges) {
    threads.insert(r.thread);
    if (r.begin == 0) {
      EXPECT_EQ(r.thread, std::this_thread::get_id());
    }
  }
  EXPECT_EQ(threads.size(), 8u);
}

TEST(WorkerPool, CallerAlwaysRunsRangeZero) {
  WorkerPool pool(4);
  for (int pass = 0; pass < 200; ++pass) {
    const std::vector<Range> ranges = ranges_of_pass(pool, 100, 1);
    ASSERT_EQ(ranges.size(), 4u);
    EXPECT_EQ(ranges[0].thread, std::this_thread::get_id());
  }
}

TEST(WorkerPool, OneThreadRunsInlineAsOneRange) {
  WorkerPool pool(1);
  EXPECT_EQ(pool.thread_count(), 1);
  const std::vector<Range> ranges = ranges_of_pass(pool, 1000, 1);
  ASSERT_EQ(ranges.size(), 1u);
  EXPECT_EQ(ranges[0].begin, 0u);
  EXPECT_EQ(ranges[0].end, 1000u);
  EXPECT_EQ(ranges[0].thread, std::this_thread::get_id());
}

TEST(WorkerPool, SingleRangeRunsOnCallerWithoutWakingWorkers) {
  WorkerPool pool(4);
  // 10 items, at least 8 per range: one range.
  const std::vector<Range> ranges = ranges_of_pass(pool, 10, 8);
  ASSERT_EQ(ranges.size(), 1u);
  EXPECT_EQ(ranges[0].thread, std::this_thread::get_id());
}

TEST(WorkerPool, FreeParallelForWithoutPoolRunsOneRangeInline) {
  const std::thread::id caller = std::this_thread::get_id();
  int calls = 0;
  parallel_for(nullptr, 42, [&](std::size_t begin, std::size_t end) {
    ++calls;
    EXPECT_EQ(begin, 0u);
    EXPECT_EQ(end, 42u);
    EXPECT_EQ(std::this_thread::get_id(), caller);
  });
  EXPECT_EQ(calls, 1);
  parallel_for(nullptr, 0, [&](std::size_t, std::size_t) { ++calls; });
  EXPECT_EQ(calls, 1);

  WorkerPool pool(3);
  std::atomic<std::size_t> items{0};
  parallel_for(&pool, 300, [&](std::size_t begin, std::size_t end) { items += end - begin; });
  EXPECT_EQ(items.load(), 300u);
}

// A per-item update with enough floating point work that any difference in evaluation (order,
// contraction, a missed or repeated item) would show in the bits.
float item_value(std::size_t i) {
  float x = static_cast<float>(i) * 0.001f;
  float v = 0.0f;
  for (int step = 0; step < 50; ++step) {
    v += (std::sin(x) - 0.3f * v) * 0.016f;
    x += v * 0.016f;
  }
  return x;
}

std::vector<std::uint32_t> pass_bits(WorkerPool* pool, std::size_t count) {
  std::vector<float> values(count, -1.0f);
  parallel_for(pool, count, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) values[i] = item_value(i);
  });
  std::vector<std::uint32_t> bits(count);
  std::memcpy(bits.data(), values.data(), count * sizeof(float));
  return bits;
}

TEST(WorkerPool, SameResultsFor1_2_8Threads) {
  const std::size_t count = 10007;
  const std::vector<std::uint32_t> inline_bits = pass_bits(nullptr, count);
  for (const int threads : {1, 2, 8}) {
    WorkerPool pool(threads);
    EXPECT_EQ(pass_bits(&pool, count), inline_bits) << threads << " threads";
  }
}

TEST(WorkerPool, RethrowsFirstExceptionAfterEveryRangeFinished) {
  for (const std::size_t throwing : {0u, 2u}) {  // the caller's range, a worker's
    SCOPED_TRACE("range " + std::to_string(throwing) + " throws");
    WorkerPool pool(4);
    std::atomic<int> finished[4] = {};
    try {
      pool.parallel_for(4, [&](std::size_t begin, std::size_t) {
        if (begin == throwing) throw std::runtime_error("range " + std::to_string(begin));
        // The others are still running when the exception is thrown.
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        finished[begin].store(1);
      });
      ADD_FAILURE() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), "range " + std::to_string(throwing));
    }
    for (std::size_t r = 0; r < 4; ++r) {
      if (r != throwing) {
        EXPECT_EQ(finished[r].load(), 1) << "range " << r;
      }
    }
    // The pool still works.
    std::atomic<std::size_t> items{0};
    pool.parallel_for(100, [&](std::size_t begin, std::size_t end) { items += end - begin; });
    EXPECT_EQ(items.load(), 100u);
  }
}

TEST(WorkerPool, RethrowsOneExceptionWhenEveryRangeThrows) {
  WorkerPool pool(8);
  for (int repeat = 0; repeat < 20; ++repeat) {
    EXPECT_THROW(
        pool.parallel_for(64, [](std::size_t begin,
                                 std::size_t) { throw std::out_of_range(std::to_string(begin)); }),
        std::out_of_range);
  }
  // An inline pass (one thread) throws straight through.
  WorkerPool one(1);
  EXPECT_THROW(one.parallel_for(5, [](std::size_t, std::size_t) { throw std::domain_error("x"); }),
               std::domain_error);
}

TEST(WorkerPool, NestedCallOnSamePoolThrowsLogicError) {
  WorkerPool pool(2);
  EXPECT_THROW(pool.parallel_for(
                   2, [&](std::size_t, std::size_t) { pool.parallel_for(2, [](auto, auto) {}); }),
               std::logic_error);
  WorkerPool one(1);
  EXPECT_THROW(one.parallel_for(
                   2, [&](std::size_t, std::size_t) { one.parallel_for(2, [](auto, auto) {}); }),
               std::logic_error);
  // A different pool may be used from inside a pass.
  WorkerPool inner(2);
  std::atomic<std::size_t> items{0};
  pool.parallel_for(2, [&](std::size_t begin, std::size_t end) {
    if (begin == 0) {
      inner.parallel_for(10, [&](std::size_t b, std::size_t e) { items += e - b; });
    }
    items += end - begin;
  });
  EXPECT_EQ(items.load(), 12u);
}

TEST(WorkerPool, ManyRepeatedPassesLoseNoWakeUp) {
  // Back-to-back passes (workers still spinning) and passes after a pause longer than the spin
  // (workers blocked), with varying range counts so that some workers sit passes out. A lost
  // wake-up hangs here; ctest's timeout for the threads tests turns that into a failure.
  for (const int threads : {2, 3, 8}) {
    SCOPED_TRACE(std::to_string(threads) + " threads");
    WorkerPool pool(threads);
    std::vector<std::uint32_t> hits(1000, 0);
    std::uint64_t expected = 0;
    for (int pass = 0; pass < 5000; ++pass) {
      const std::size_t count = static_cast<std::size_t>(1 + pass % 997);
      pool.parallel_for(
          count,
          [&](std::size_t begin, std::size_t end) {
            for (std::size_t i = begin; i < end; ++i) ++hits[i];
          },
          static_cast<std::size_t>(pass % 7));
      expected += count;
      if (pass % 500 == 499) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    std::uint64_t total = 0;
    for (const std::uint32_t h : hits) total += h;
    EXPECT_EQ(total, expected);
  }
}

TEST(WorkerPool, DestructionJoinsIdleBusyAndSleepingWorkers) {
  for (int i = 0; i < 50; ++i) {
    WorkerPool never_used(4);
  }
  for (int i = 0; i < 50; ++i) {
    WorkerPool just_used(4);
    just_used.parallel_for(4, [](std::size_t, std::size_t) {});
  }
  WorkerPool sleeping(4);
  sleeping.parallel_for(4, [](std::size_t, std::size_t) {});
  std::this_thread::sleep_for(std::chrono::milliseconds(5));  // past the spin: workers block
  auto owned = std::make_unique<WorkerPool>(3);
  owned->parallel_for(3, [](std::size_t, std::size_t) {});
  std::this_thread::sleep_for(std::chrono::milliseconds(5));
  owned.reset();
  SUCCEED();
}

TEST(WorkerPool, DefaultsToHardwareConcurrency) {
  const int hardware =
      std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, WorkerPool::kMaxThreads);
  EXPECT_EQ(WorkerPool().thread_count(), hardware);
  EXPECT_EQ(WorkerPool(0).thread_count(), hardware);
}

TEST(WorkerPool, InvalidThreadCountsThrow) {
  EXPECT_THROW(WorkerPool(-1), core::Error);
  EXPECT_THROW(WorkerPool(WorkerPool::kMaxThreads + 1), core::Error);
  EXPECT_THROW(WorkerPool(1 << 20), core::Error);
}

}  // namespace
}  // namespace skitter::core
