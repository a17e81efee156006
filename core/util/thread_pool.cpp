#include "core/util/thread_pool.hpp"

namespace sievelab {

namespace {
// About 0.2 ms of spinning before a worker sleeps: long enough to bridge the serial parts of
// a step, short enough to leave the core to others (the window's thread) when the
// simulation pauses.
constexpr int kSpins = kSpinsBeforeYield;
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

void ThreadPool::work_on(int me, std::uint64_t job_word) {
  const std::uint32_t job = static_cast<std::uint32_t>(job_word >> 32);
  const int tasks = static_cast<int>(job_word & 0xffffffffu), threads = size();
  // its own share first, then the others' in turn
  for (int r = 0; r < threads; ++r) {
    const int owner = (me + r) % threads;
    const int begin = tasks * owner / threads, end = tasks * (owner + 1) / threads;
    for (int t = begin; t < end; ++t) {
      std::uint32_t free = 0;
      if (flag_[t].load(std::memory_order_relaxed) != 0 ||
          !flag_[t].compare_exchange_strong(free, job, std::memory_order_acq_rel, std::memory_order_relaxed))
        continue;
      // acquire (from the clearing store): fn_ and ctx_ are the current job's, and stay so
      // until this task is counted done
      fn_(ctx_, t);
      done_.fetch_add(1, std::memory_order_acq_rel);
    }
  }
}

void ThreadPool::dispatch(Trampoline fn, void* ctx, int tasks) {
  // the previous job is over (done_ reached its task count): nobody reads fn_ or ctx_ now
  fn_ = fn;
  ctx_ = ctx;
  const std::uint32_t job = ++job_ == 0 ? ++job_ : job_;  // (never 0: 0 marks a free task)
  done_.store(0, std::memory_order_relaxed);
  for (int t = 0; t < tasks; ++t) flag_[t].store(0, std::memory_order_release);
  const std::uint64_t word = (static_cast<std::uint64_t>(job) << 32) | static_cast<std::uint32_t>(tasks);
  job_word_.store(word, std::memory_order_release);
  generation_.fetch_add(1, std::memory_order_seq_cst);
  // A worker counts itself a sleeper before its last look at generation_ (both seq_cst): either
  // it sees the new job, or we see it and wake it under the mutex.
  if (sleepers_.load(std::memory_order_seq_cst) > 0) {
    { std::lock_guard<std::mutex> lock(mutex_); }
    wake_.notify_all();
  }
  work_on(0, word);
  spin_until([&] { return done_.load(std::memory_order_acquire) == tasks; });
}

void ThreadPool::worker_loop(int me) {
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
    work_on(me, job_word_.load(std::memory_order_acquire));
  }
}

}  // namespace sievelab
