#pragma once
// Counts C++ heap allocations, for the tests that promise a warmed-up loop allocates nothing.
// Including this header replaces the global operator new and delete, so include it in exactly one
// source file of a test executable of its own.

#include <atomic>
#include <cstdlib>
#include <new>

namespace skitter::testing {
inline std::atomic<long> g_allocations{0};
// Allocations made so far by this process through operator new.
inline long allocation_count() {
  return g_allocations.load(std::memory_order_relaxed);
}
}  // namespace skitter::testing

// None of these is inlined: where g++ inlines one side (e.g. -O2 -fsanitize=thread, or -O3) it
// sees malloc's result reach operator delete, or operator new's reach std::free, and warns
// -Wmismatched-new-delete.
[[gnu::noinline]] void* operator new(std::size_t size) {
  skitter::testing::g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
[[gnu::noinline]] void operator delete(void* p) noexcept {
  std::free(p);
}
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
