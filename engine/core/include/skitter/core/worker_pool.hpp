#pragma once
/// @file
/// A small fixed pool of worker threads for data-parallel passes over entities. parallel_for splits
/// [0, count) into contiguous ranges that depend only on count, the thread count and the minimum
/// range size, one range per thread (the calling thread runs one too), and returns when every
/// range is done. Because each entity is updated by the same code whichever range it lands in, and
/// whichever thread runs that range, a pass gives bit-identical results for any thread count.

#include <cstddef>
#include <memory>
#include <type_traits>
#include <utility>

#include "skitter/core/error.hpp"

namespace skitter::core {

/// A fixed pool of worker threads running data-parallel passes.
///
/// Idle workers spin briefly on their own atomic before they block, so back-to-back passes (a
/// crowd step runs about ten per fixed step) wake them at the cost of a cache-line transfer, while
/// a pool left idle between frames sleeps and costs no CPU. A range that no worker has started by
/// the time the caller has finished its own is run by the caller, so a worker slow to wake (or
/// without a free core) does not hold a pass up.
class WorkerPool {
 public:
  /// threads == 0 means std::thread::hardware_concurrency() (at least 1, at most kMaxThreads).
  /// Starts threads - 1 worker threads; the thread calling parallel_for is the last one, so
  /// threads == 1 starts none and runs every pass inline. Throws core::Error for a
  /// negative count or more than kMaxThreads, std::system_error when a thread cannot be started.
  explicit WorkerPool(int threads = 0);
  /// Wakes and joins the workers. No parallel_for may be running.
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  static constexpr int kMaxThreads = 256;

  /// The threads a pass runs on, the caller included: at least 1.
  int thread_count() const;

  /// Calls fn(begin, end) on contiguous ranges covering [0, count) once each: as many ranges as
  /// threads, or fewer so that each holds at least min_per_range items (0 counts as 1); range
  /// sizes differ by at most one, larger ranges first. Range 0 runs on the calling thread, each
  /// other range on a worker or, if none has taken it yet, on the caller. Nothing is called for
  /// count == 0, and a single range runs inline without waking a worker. Returns when all ranges
  /// are done; the first exception thrown by fn is then rethrown here. Allocates nothing (unless fn
  /// throws). Not reentrant: fn must not call parallel_for on the same pool, nor may two threads
  /// call it at once; either throws std::logic_error.
  template <typename Fn>
  void parallel_for(std::size_t count, Fn&& fn, std::size_t min_per_range = 1) {
    using F = std::remove_reference_t<Fn>;
    run(
        count, min_per_range,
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
