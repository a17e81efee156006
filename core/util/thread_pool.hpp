// A fork-join pool for the step's parallel loops. Work is split into fixed contiguous chunks,
// one per thread; every loop body writes only its own items, so results do not depend on the
// number of threads. Workers spin briefly and then sleep on an atomic (a step lasts tens of
// microseconds; a condition-variable wake-up would cost as much).
#pragma once
#include <atomic>
#include <cstddef>
#include <functional>
#include <thread>
#include <vector>

namespace sievelab {

class ThreadPool {
 public:
  explicit ThreadPool(int threads);  // threads <= 0: all cores
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return static_cast<int>(workers_.size()) + 1; }

  // Calls body(begin, end) over [0, n) split into size() contiguous chunks; the calling
  // thread takes the first chunk. Returns when all are done.
  void parallel_for(std::size_t n, const std::function<void(std::size_t, std::size_t)>& body);

 private:
  void worker_loop(int index);

  std::vector<std::thread> workers_;
  const std::function<void(std::size_t, std::size_t)>* body_ = nullptr;
  std::size_t n_ = 0;
  std::atomic<unsigned> generation_{0};
  std::atomic<int> pending_{0};
  std::atomic<bool> stop_{false};
};

}  // namespace sievelab
