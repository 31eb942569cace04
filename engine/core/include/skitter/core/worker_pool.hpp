#pragma once
/// @file
/// A small fixed pool of worker threads for data-parallel passes over entities. parallel_for splits
/// [0, count) into contiguous ranges that depend only on count and the thread count, one range per
/// thread (the calling thread runs one too), and returns when every range is done. Because each
/// entity is updated by the same code whichever range it lands in, a pass gives bit-identical
/// results for any thread count.

#include <cstddef>
#include <memory>
#include <type_traits>
#include <utility>

namespace skitter::core {

/// A fixed pool of worker threads running data-parallel passes.
class WorkerPool {
 public:
  /// threads <= 0 means std::thread::hardware_concurrency() (at least 1). Starts threads - 1
  /// worker threads; the thread calling parallel_for is the last one. Throws std::invalid_argument
  /// for more than kMaxThreads.
  explicit WorkerPool(int threads = 0);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  static constexpr int kMaxThreads = 256;

  int thread_count() const;

  /// Calls fn(begin, end) on contiguous ranges covering [0, count): as many ranges as threads, or
  /// fewer so that each holds at least min_per_range items. Returns when all are done. The first
  /// exception thrown by fn is rethrown here after every range has finished. Not reentrant: fn
  /// must not call parallel_for on the same pool. Allocates nothing.
  template <typename Fn>
  void parallel_for(std::size_t count, Fn&& fn, std::size_t min_per_range = 1) {
    using F = std::remove_reference_t<Fn>;
    run(count, min_per_range,
        [](void* f, std::size_t begin, std::size_t end) { (*static_cast<F*>(f))(begin, end); },
        const_cast<void*>(static_cast<const void*>(&fn)));
  }

 private:
  using RangeFn = void (*)(void*, std::size_t, std::size_t);
  void run(std::size_t count, std::size_t min_per_range, RangeFn call, void* context);

  struct Shared;
  std::unique_ptr<Shared> shared_;
};

/// pool->parallel_for(count, fn, min_per_range), or fn(0, count) on this thread when pool is null.
template <typename Fn>
void parallel_for(WorkerPool* pool, std::size_t count, Fn&& fn, std::size_t min_per_range = 1) {
  if (pool == nullptr) {
    if (count > 0) fn(std::size_t{0}, count);
    return;
  }
  pool->parallel_for(count, std::forward<Fn>(fn), min_per_range);
}

}  // namespace skitter::core
