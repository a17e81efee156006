#include "core/util/thread_pool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <numeric>
#include <vector>

namespace sievelab {
namespace {

// Every index is visited exactly once, for any n and thread count, run after run.
TEST(ThreadPool, CoversEveryIndexOnce) {
  for (int threads : {1, 2, 3}) {
    ThreadPool pool(threads);
    for (std::size_t n : {0u, 1u, 5u, 1000u, 4097u}) {
      std::vector<int> hits(n, 0);
      for (int round = 0; round < 50; ++round)
        pool.parallel_for(n, [&](std::size_t b, std::size_t e) {
          for (std::size_t i = b; i < e; ++i) ++hits[i];
        });
      for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(hits[i], 50) << "n " << n << " i " << i;
    }
  }
}

// Every task is run exactly once, whichever thread claims it, for task counts below, at and
// above the thread count; a worker that wakes late finds the job over and takes nothing.
TEST(ThreadPool, RunsEveryTaskOnce) {
  for (int threads : {1, 2, 3}) {
    ThreadPool pool(threads);
    for (int tasks : {0, 1, 2, 3, 7, 64}) {
      std::vector<std::atomic<int>> hits(static_cast<std::size_t>(tasks));
      for (int round = 0; round < 200; ++round)
        pool.run_tasks(tasks, [&](int t) { hits[static_cast<std::size_t>(t)].fetch_add(1, std::memory_order_relaxed); });
      for (int t = 0; t < tasks; ++t) ASSERT_EQ(hits[static_cast<std::size_t>(t)].load(), 200) << "tasks " << tasks << " t " << t;
    }
  }
}

// A pool destroyed right after it is made (its workers may not have started yet) must not hang.
TEST(ThreadPool, DestroyedAtOnce) {
  for (int k = 0; k < 200; ++k) ThreadPool pool(2);
  SUCCEED();
}

}  // namespace
}  // namespace sievelab
