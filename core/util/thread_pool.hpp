// A fork-join pool for the step's parallel passes. Work is split into fixed contiguous parts,
// one per thread; every body writes only its own items, so results do not depend on the
// number of threads. The body is called through a plain function pointer and a context
// pointer (no std::function, nothing allocated per call). Workers spin briefly (a pass lasts
// microseconds; a wake-up would cost as much) and then sleep on a condition variable; a job
// wakes sleepers under the mutex, so no wake-up is lost however the threads are scheduled.
#pragma once
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <thread>
#include <type_traits>
#include <vector>

namespace sievelab {

class ThreadPool {
 public:
  explicit ThreadPool(int threads);  // threads <= 0: all cores
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return static_cast<int>(workers_.size()) + 1; }

  // Calls body(thread, threads) once on every thread (the caller is thread 0); returns when
  // all are done.
  template <class F>
  void run(F&& body) {
    if (workers_.empty()) {
      body(0, 1);
      return;
    }
    using Body = std::remove_reference_t<F>;
    dispatch([](void* ctx, int t, int n) { (*static_cast<Body*>(ctx))(t, n); },
             const_cast<void*>(static_cast<const void*>(&body)));
  }

  // Calls body(begin, end) over [0, n) split into size() contiguous chunks; the calling
  // thread takes the first chunk. Returns when all are done.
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
  using Trampoline = void (*)(void*, int, int);
  void dispatch(Trampoline fn, void* ctx);
  void worker_loop(int index);

  std::vector<std::thread> workers_;
  Trampoline fn_ = nullptr;
  void* ctx_ = nullptr;
  std::atomic<unsigned> generation_{0};
  alignas(64) std::atomic<int> pending_{0};
  std::atomic<bool> stop_{false};
  std::atomic<int> sleepers_{0};  // workers in (or entering) the condition-variable wait
  std::mutex mutex_;
  std::condition_variable wake_;
};

}  // namespace sievelab
