#include "core/util/thread_pool.hpp"

namespace sievelab {

namespace {
inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}
// About 0.2 ms of spinning before a worker sleeps: long enough to bridge the serial parts of
// a step, short enough to leave the core to others (the window's thread) when the
// simulation pauses.
constexpr int kSpins = 4000;
constexpr std::uint64_t kTaskMask = 0xffff;
}  // namespace

ThreadPool::ThreadPool(int threads) {
  if (threads <= 0) threads = static_cast<int>(std::thread::hardware_concurrency());
  if (threads <= 0) threads = 1;
  for (int i = 1; i < threads; ++i) workers_.emplace_back([this] { worker_loop(); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_.store(true, std::memory_order_seq_cst);
    generation_.fetch_add(1, std::memory_order_seq_cst);
  }
  wake_.notify_all();
  for (auto& w : workers_) w.join();
}

void ThreadPool::work_on(std::uint32_t job) {
  std::uint64_t c = claim_.load(std::memory_order_acquire);
  for (;;) {
    if (static_cast<std::uint32_t>(c >> 32) != job) return;
    const std::uint64_t next = c & kTaskMask, tasks = (c >> 16) & kTaskMask;
    if (next >= tasks) return;
    // acquire: fn_ and ctx_ of this job were written before it was published
    if (!claim_.compare_exchange_weak(c, c + 1, std::memory_order_acq_rel, std::memory_order_acquire)) continue;
    fn_(ctx_, static_cast<int>(next));
    done_.fetch_add(1, std::memory_order_acq_rel);
    c = claim_.load(std::memory_order_acquire);
  }
}

void ThreadPool::dispatch(Trampoline fn, void* ctx, int tasks) {
  // the previous job is over (done_ reached its task count): nobody reads fn_ or ctx_ now
  fn_ = fn;
  ctx_ = ctx;
  const std::uint32_t job = ++job_;
  done_.store(0, std::memory_order_relaxed);
  claim_.store((static_cast<std::uint64_t>(job) << 32) | (static_cast<std::uint64_t>(tasks) << 16),
               std::memory_order_release);
  generation_.fetch_add(1, std::memory_order_seq_cst);
  // A worker counts itself a sleeper before its last look at generation_ (both seq_cst): either
  // it sees the new job, or we see it and wake it under the mutex.
  if (sleepers_.load(std::memory_order_seq_cst) > 0) {
    { std::lock_guard<std::mutex> lock(mutex_); }
    wake_.notify_all();
  }
  work_on(job);
  int spins = 0;
  while (done_.load(std::memory_order_acquire) != tasks) {
    if (++spins < kSpins) cpu_relax(); else std::this_thread::yield();
  }
}

void ThreadPool::worker_loop() {
  // generation starts at 0: a worker that starts late still sees every job (and the stop)
  unsigned seen = 0;
  for (;;) {
    int spins = 0;
    unsigned now;
    while ((now = generation_.load(std::memory_order_acquire)) == seen) {
      if (++spins < kSpins) {
        cpu_relax();
        continue;
      }
      std::unique_lock<std::mutex> lock(mutex_);
      sleepers_.fetch_add(1, std::memory_order_seq_cst);
      wake_.wait(lock, [&] { return generation_.load(std::memory_order_seq_cst) != seen; });
      sleepers_.fetch_sub(1, std::memory_order_seq_cst);
      spins = 0;
    }
    seen = now;
    if (stop_.load(std::memory_order_acquire)) return;
    work_on(static_cast<std::uint32_t>(claim_.load(std::memory_order_acquire) >> 32));
  }
}

}  // namespace sievelab
