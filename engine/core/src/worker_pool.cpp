#include "skitter/core/worker_pool.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

#include "skitter/core/error.hpp"

namespace skitter::core {
namespace {

// How long an idle thread (a worker waiting for a job, or the caller waiting for the workers)
// spins before it blocks: long enough to cover the serial work between the passes of one fixed
// step, short enough that a pool idle between frames costs next to no CPU. For the first
// kPauseTime it only executes pause instructions; after that it yields each round, so that on a
// machine with fewer cores than threads a spinning thread hands its core to one that has work.
constexpr std::chrono::microseconds kSpinTime{50};
constexpr std::chrono::microseconds kPauseTime{5};
// Spin rounds between two reads of the clock.
constexpr int kRoundsPerClockRead = 16;

// Tells the core this is a spin-wait loop (less power, and the other hyper-thread runs faster).
inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#elif defined(__aarch64__)
  asm volatile("yield");
#endif
}

// Spins until done() is true or kSpinTime has passed; returns done().
template <typename Done>
bool spin_until(Done done) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  bool pausing = true;
  for (;;) {
    for (int i = 0; i < kRoundsPerClockRead; ++i) {
      if (done()) return true;
      if (pausing) {
        cpu_relax();
      } else {
        std::this_thread::yield();
      }
    }
    const Clock::duration spun = Clock::now() - start;
    if (spun >= kSpinTime) return done();
    pausing = spun < kPauseTime;
  }
}

// The claim word of a job: which job (the low bits of its number), how many ranges it has and the
// next range nobody has taken, so a worker that arrives after its job has been finished sees so
// without reading the job itself.
constexpr int kIndexBits = 9;
static_assert(WorkerPool::kMaxThreads < (1 << kIndexBits));
constexpr std::uint64_t kIndexMask = (std::uint64_t{1} << kIndexBits) - 1;
constexpr std::size_t kNoRange = static_cast<std::size_t>(-1);

constexpr std::uint64_t claim_word(std::uint64_t job, std::size_t ranges, std::size_t next) {
  return job << (2 * kIndexBits) | static_cast<std::uint64_t>(ranges) << kIndexBits | next;
}

int resolve_thread_count(int threads) {
  if (threads < 0 || threads > WorkerPool::kMaxThreads) {
    throw Error("skitter::core::WorkerPool: thread count " + std::to_string(threads) +
                " is not in [0, " + std::to_string(WorkerPool::kMaxThreads) + "]");
  }
  if (threads > 0) return threads;
  const unsigned hardware = std::thread::hardware_concurrency();
  return static_cast<int>(std::clamp(hardware, 1u, static_cast<unsigned>(WorkerPool::kMaxThreads)));
}

// One worker's mailbox. Each worker waits on its own job number, so a pass with fewer ranges
// than threads wakes only the workers it needs, and the others never read the job.
struct alignas(64) Slot {
  // The last job posted to this worker; it runs a job when this differs from the last it ran.
  std::atomic<std::uint64_t> job{0};
  // Set (under mutex) while the worker is blocked or about to block on wake.
  std::atomic<bool> sleeping{false};
  std::mutex mutex;
  std::condition_variable wake;
  std::thread thread;
};

}  // namespace

// A job of n ranges wakes workers 1 to n - 1 and the caller runs range 0. The other ranges are
// taken from the claim word, by the workers and, once it has finished range 0, by the caller: a
// worker that is slow to wake (asleep, or not given a core) does not hold the pass up, its range
// is run by whoever is free. The split itself never changes.
//
// Synchronisation: the caller writes the job (call, context, count), resets pending and publishes
// the claim word (a release store), then posts the job number to each needed worker's slot. A
// thread reads the job only after it has claimed a range (an acquire compare-exchange) and
// decrements pending after the range (a release). The caller reads error, and may write the next
// job, only once pending is 0 (an acquire load): by then every range has been claimed and run, and
// a worker arriving late fails to claim (the claim word names another job or has no range left)
// without touching the job, so the plain fields are never accessed concurrently. Sleeping uses the
// flag-then-check pattern on both sides with sequentially consistent operations: a poster stores
// the job then reads sleeping, a sleeper stores sleeping then reads the job, so at least one of
// them sees the other's store and no wake-up is lost.
struct WorkerPool::Shared {
  explicit Shared(int thread_count) : threads(thread_count), slots(new Slot[threads - 1]) {
    try {
      for (int w = 1; w < threads; ++w) {
        slots[w - 1].thread = std::thread([this, w] { worker_main(w); });
      }
    } catch (...) {
      stop_and_join();
      throw;
    }
  }

  ~Shared() { stop_and_join(); }

  Shared(const Shared&) = delete;
  Shared& operator=(const Shared&) = delete;

  void stop_and_join() noexcept {
    stopping.store(true, std::memory_order_seq_cst);
    for (int w = 1; w < threads; ++w) {
      Slot& slot = slots[w - 1];
      // Taking the mutex orders the store above before a sleeper's check, or after its wait
      // started: either way it wakes.
      { const std::lock_guard<std::mutex> lock(slot.mutex); }
      slot.wake.notify_one();
    }
    for (int w = 1; w < threads; ++w) {
      if (slots[w - 1].thread.joinable()) slots[w - 1].thread.join();
    }
  }

  void worker_main(int index) {
    Slot& slot = slots[index - 1];
    std::uint64_t last = 0;
    for (;;) {
      const std::uint64_t job = wait_for_job(slot, last);
      if (job == last) return;  // stopping
      last = job;
      run_claimed_ranges(job);
    }
  }

  // The next range of the job numbered job that nobody has taken, or kNoRange.
  std::size_t claim_range(std::uint64_t job) {
    const std::uint64_t tag = claim_word(job, 0, 0) >> (2 * kIndexBits);
    std::uint64_t word = claim.load(std::memory_order_acquire);
    for (;;) {
      if (word >> (2 * kIndexBits) != tag) return kNoRange;
      const std::size_t next = static_cast<std::size_t>(word & kIndexMask);
      if (next >= static_cast<std::size_t>((word >> kIndexBits) & kIndexMask)) return kNoRange;
      if (claim.compare_exchange_weak(word, word + 1, std::memory_order_acq_rel,
                                      std::memory_order_acquire)) {
        return next;
      }
    }
  }

  void run_claimed_ranges(std::uint64_t job) {
    for (std::size_t range = claim_range(job); range != kNoRange; range = claim_range(job)) {
      run_range(range);
      finish_range();
    }
  }

  // The next job number for this slot, or last when the pool is stopping.
  std::uint64_t wait_for_job(Slot& slot, std::uint64_t last) {
    std::uint64_t job = last;
    const auto posted = [&] {
      job = slot.job.load(std::memory_order_acquire);
      return job != last || stopping.load(std::memory_order_relaxed);
    };
    if (spin_until(posted)) return job;
    std::unique_lock<std::mutex> lock(slot.mutex);
    slot.sleeping.store(true, std::memory_order_seq_cst);
    for (;;) {
      job = slot.job.load(std::memory_order_seq_cst);
      if (job != last || stopping.load(std::memory_order_seq_cst)) break;
      slot.wake.wait(lock);
    }
    slot.sleeping.store(false, std::memory_order_relaxed);
    return job;
  }

  void post(Slot& slot, std::uint64_t job) {
    slot.job.store(job, std::memory_order_seq_cst);
    if (slot.sleeping.load(std::memory_order_seq_cst)) {
      { const std::lock_guard<std::mutex> lock(slot.mutex); }
      slot.wake.notify_one();
    }
  }

  void run_range(std::size_t index) noexcept {
    const std::size_t base = count / ranges;
    const std::size_t extra = count % ranges;
    const std::size_t begin = index * base + std::min(index, extra);
    const std::size_t end = begin + base + (index < extra ? 1 : 0);
    try {
      call(context, begin, end);
    } catch (...) {
      if (!failed.exchange(true, std::memory_order_relaxed)) error = std::current_exception();
    }
  }

  void finish_range() {
    if (pending.fetch_sub(1, std::memory_order_seq_cst) == 1 &&
        caller_sleeping.load(std::memory_order_seq_cst)) {
      { const std::lock_guard<std::mutex> lock(done_mutex); }
      workers_done.notify_one();
    }
  }

  void wait_for_workers() {
    const auto finished = [&] { return pending.load(std::memory_order_acquire) == 0; };
    if (spin_until(finished)) return;
    std::unique_lock<std::mutex> lock(done_mutex);
    caller_sleeping.store(true, std::memory_order_seq_cst);
    while (pending.load(std::memory_order_seq_cst) != 0) workers_done.wait(lock);
    caller_sleeping.store(false, std::memory_order_relaxed);
  }

  const int threads;
  const std::unique_ptr<Slot[]> slots;  // slots[w - 1] is worker w's
  std::atomic<bool> stopping{false};
  std::atomic<bool> busy{false};  // a parallel_for is running
  std::uint64_t last_job = 0;     // the caller's only

  // Which ranges of which job are left; on its own cache line, as every thread writes it.
  alignas(64) std::atomic<std::uint64_t> claim{0};

  // The job: the caller writes it while no range runs.
  alignas(64) RangeFn call = nullptr;
  void* context = nullptr;
  std::size_t count = 0;
  std::size_t ranges = 1;
  // The first exception from a range, written by the range that sets failed first.
  std::exception_ptr error;
  std::atomic<bool> failed{false};

  // Ranges other than range 0 not yet finished; on its own cache line, away from the job.
  alignas(64) std::atomic<std::size_t> pending{0};
  std::atomic<bool> caller_sleeping{false};
  std::mutex done_mutex;
  std::condition_variable workers_done;
};

WorkerPool::WorkerPool(int threads)
    : shared_(std::make_unique<Shared>(resolve_thread_count(threads))) {}

WorkerPool::~WorkerPool() = default;

int WorkerPool::thread_count() const {
  return shared_->threads;
}

void WorkerPool::run(std::size_t count, std::size_t min_per_range, RangeFn call, void* context) {
  if (count == 0) return;
  Shared& s = *shared_;
  const std::size_t min_items = std::max<std::size_t>(min_per_range, 1);
  const std::size_t ranges =
      std::clamp<std::size_t>(count / min_items, 1, static_cast<std::size_t>(s.threads));

  if (s.busy.exchange(true, std::memory_order_acquire)) {
    throw std::logic_error(
        "skitter::core::WorkerPool::parallel_for: called while a pass is running on this pool");
  }
  struct Release {
    std::atomic<bool>& busy;
    ~Release() { busy.store(false, std::memory_order_release); }
  } release{s.busy};

  if (ranges == 1) {
    call(context, 0, count);
    return;
  }
  s.call = call;
  s.context = context;
  s.count = count;
  s.ranges = ranges;
  s.error = nullptr;
  s.failed.store(false, std::memory_order_relaxed);
  s.pending.store(ranges - 1, std::memory_order_relaxed);
  ++s.last_job;
  s.claim.store(claim_word(s.last_job, ranges, 1), std::memory_order_release);
  for (std::size_t w = 1; w < ranges; ++w) s.post(s.slots[w - 1], s.last_job);
  s.run_range(0);
  s.run_claimed_ranges(s.last_job);
  s.wait_for_workers();
  if (s.failed.load(std::memory_order_relaxed)) {
    std::exception_ptr error = std::move(s.error);
    s.error = nullptr;
    std::rethrow_exception(error);
  }
}

}  // namespace skitter::core
