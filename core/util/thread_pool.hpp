// A fork-join pool for the step's parallel passes. Work is split into fixed tasks (the step's
// blocks); every task writes only its own items, so results depend neither on the number of
// threads nor on which thread runs which task. Each thread first takes the tasks of its own
// share (the same tasks every pass and every step, so a block's data stays in that core's
// cache), then any task of the others' shares that nobody has claimed yet: a worker that the OS
// has descheduled (a busy machine) delays nothing it has not claimed, the caller takes its share
// and waits only for tasks that are running. The body is called through a plain function pointer
// and a context pointer (no std::function, nothing allocated per call). Workers spin briefly (a
// pass lasts microseconds; a wake-up would cost as much) and then sleep on a condition variable;
// a job wakes sleepers under the mutex, so no wake-up is lost however the threads are scheduled.
#pragma once
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <thread>
#include <type_traits>
#include <vector>

namespace sievelab {

// The spinning thread's hint to the core (x86 pause): it leaves the other hardware thread and
// the memory system the cycles a tight loop on a flag would take.
inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

// Spins about 0.2 ms on the pause hint, then yields (for a descheduled partner on a busy
// machine), until ready() holds: the pool's wait for a job's end and the step's waits on flags.
inline constexpr int kSpinsBeforeYield = 4000;
template <class Ready>
inline void spin_until(Ready&& ready) {
  for (int spins = 0; !ready();) {
    if (++spins < kSpinsBeforeYield) cpu_relax(); else std::this_thread::yield();
  }
}

class ThreadPool {
 public:
  explicit ThreadPool(int threads);  // threads <= 0: all cores
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return static_cast<int>(workers_.size()) + 1; }

  // Solo: the caller runs every task itself and the workers, left without jobs, go to sleep
  // after their spin, leaving their cores to other programs (the window's renderer while it
  // draws a frame). Results do not change: they never depend on which thread runs a task. Set
  // by the thread that runs the jobs, between two of them.
  void set_solo(bool on) { solo_ = on; }
  bool solo() const { return solo_; }

  // Calls body(task) once for every task in [0, tasks), on whichever thread claims it (see the
  // file's head); returns when all are done.
  template <class F>
  void run_tasks(int tasks, F&& body) {
    if (workers_.empty() || solo_ || tasks <= 1 || tasks > kMaxTasks) {
      for (int t = 0; t < tasks; ++t) body(t);
      return;
    }
    using Body = std::remove_reference_t<F>;
    dispatch([](void* ctx, int t) { (*static_cast<Body*>(ctx))(t); }, const_cast<void*>(static_cast<const void*>(&body)),
             tasks);
  }

  // Calls body(part, size()) once for every part in [0, size()) (any thread may run any part);
  // returns when all are done.
  template <class F>
  void run(F&& body) {
    const int parts = size();
    run_tasks(parts, [&](int t) { body(t, parts); });
  }

  // Calls body(begin, end) over [0, n) split into size() contiguous chunks. Returns when all
  // are done.
  template <class F>
  void parallel_for(std::size_t n, F&& body) {
    const std::size_t parts = static_cast<std::size_t>(size());
    if (parts == 1 || n < 2 * parts) {
      if (n > 0) body(std::size_t{0}, n);
      return;
    }
    run([&](int t, int threads) {
      const std::size_t b = n * static_cast<std::size_t>(t) / static_cast<std::size_t>(threads);
      const std::size_t e = n * static_cast<std::size_t>(t + 1) / static_cast<std::size_t>(threads);
      if (b < e) body(b, e);
    });
  }

 private:
  static constexpr int kMaxTasks = 256;
  using Trampoline = void (*)(void*, int);
  void dispatch(Trampoline fn, void* ctx, int tasks);
  // thread `me` claims and runs tasks of the job in job_word (its share first) until none is left
  void work_on(int me, std::uint64_t job_word);
  void worker_loop(int me);

  std::vector<std::thread> workers_;
  bool solo_ = false;
  Trampoline fn_ = nullptr;  // of the current job: written before the job's flags are cleared
  void* ctx_ = nullptr;
  std::uint32_t job_ = 0;    // the caller's job number (the caller alone writes it)
  alignas(64) std::atomic<std::uint64_t> job_word_{0};  // (job << 32) | tasks
  // per task: 0 free, else the job number of whoever claimed it. The caller clears the flags of a
  // new job (release, after fn_ and ctx_) only once the last job is done, so a claim, even by a
  // worker still thinking of the last job, takes a task of the current job exactly once.
  alignas(64) std::atomic<std::uint32_t> flag_[kMaxTasks] = {};
  alignas(64) std::atomic<int> done_{0};  // tasks finished of the current job
  alignas(64) std::atomic<unsigned> generation_{0};
  std::atomic<bool> stop_{false};
  std::atomic<int> sleepers_{0};  // workers in (or entering) the condition-variable wait
  std::mutex mutex_;
  std::condition_variable wake_;
};

}  // namespace sievelab
