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
}  // namespace

ThreadPool::ThreadPool(int threads) {
  if (threads <= 0) threads = static_cast<int>(std::thread::hardware_concurrency());
  if (threads <= 0) threads = 1;
  for (int i = 1; i < threads; ++i) workers_.emplace_back([this, i] { worker_loop(i); });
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

void ThreadPool::dispatch(Trampoline fn, void* ctx) {
  fn_ = fn;
  ctx_ = ctx;
  pending_.store(static_cast<int>(workers_.size()), std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_seq_cst);
  // A worker counts itself a sleeper before its last look at generation_ (both seq_cst): either
  // it sees the new job, or we see it and wake it under the mutex.
  if (sleepers_.load(std::memory_order_seq_cst) > 0) {
    { std::lock_guard<std::mutex> lock(mutex_); }
    wake_.notify_all();
  }
  fn(ctx, 0, size());
  int spins = 0;
  while (pending_.load(std::memory_order_acquire) != 0) {
    if (++spins < kSpins) cpu_relax(); else std::this_thread::yield();
  }
  fn_ = nullptr;
  ctx_ = nullptr;
}

void ThreadPool::worker_loop(int index) {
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
    fn_(ctx_, index, size());
    pending_.fetch_sub(1, std::memory_order_acq_rel);
  }
}

}  // namespace sievelab
