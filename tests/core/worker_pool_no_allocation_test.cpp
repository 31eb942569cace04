// worker_pool.hpp promises that parallel_for allocates nothing. This executable replaces the
// global operator new to count allocations, so it is its own test binary.

#include <gtest/gtest.h>

#include <chrono>
#include <cstddef>
#include <thread>
#include <vector>

#include "allocation_counter.hpp"

#include "skitter/core/worker_pool.hpp"

namespace skitter::core {
namespace {

TEST(WorkerPoolNoAllocation, PassesAfterWarmUpAllocateNothing) {
  for (const int threads : {1, 2, 8}) {
    WorkerPool pool(threads);
    std::vector<float> values(10000, 0.0f);
    const auto pass = [&](std::size_t count, std::size_t min_per_range) {
      pool.parallel_for(
          count,
          [&](std::size_t begin, std::size_t end) {
            for (std::size_t i = begin; i < end; ++i) values[i] += 1.0f;
          },
          min_per_range);
    };
    for (int i = 0; i < 100; ++i) pass(values.size(), 1);  // warm up
    const long before = skitter::testing::allocation_count();
    for (int i = 0; i < 1000; ++i) {
      // Every range count from one to all threads, and the free function.
      pass(values.size() - static_cast<std::size_t>(i), static_cast<std::size_t>(1 + i % 5) * 2000);
      parallel_for(&pool, 100, [&](std::size_t begin, std::size_t end) {
        for (std::size_t j = begin; j < end; ++j) values[j] -= 1.0f;
      });
    }
    // After the workers have blocked, waking them allocates nothing either.
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    pass(values.size(), 1);
    EXPECT_EQ(skitter::testing::allocation_count() - before, 0) << threads << " threads";
  }
}

TEST(WorkerPoolNoAllocation, CounterSeesAllocations) {
  // Guards the test above against a counter that never counts.
  const long before = skitter::testing::allocation_count();
  // Through a volatile pointer, so the compiler cannot elide the new/delete pair.
  int* volatile p = new int(3);
  delete p;
  EXPECT_EQ(skitter::testing::allocation_count() - before, 1);
}

}  // namespace
}  // namespace skitter::core
