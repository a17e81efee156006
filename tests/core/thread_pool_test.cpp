#include "core/util/thread_pool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <numeric>
#include <thread>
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

// Solo: every task runs on the caller's thread, none on a worker, until solo is off again;
// then the workers take tasks again (a sleeping worker is woken by the next job).
TEST(ThreadPool, SoloRunsEveryTaskOnTheCaller) {
  ThreadPool pool(2);
  const std::thread::id caller = std::this_thread::get_id();
  std::atomic<int> on_worker{0};
  pool.set_solo(true);
  for (int round = 0; round < 200; ++round)
    pool.run_tasks(8, [&](int) {
      if (std::this_thread::get_id() != caller) on_worker.fetch_add(1, std::memory_order_relaxed);
    });
  EXPECT_EQ(on_worker.load(), 0);
  pool.set_solo(false);
  std::atomic<int> hits{0};
  // a worker that has gone to sleep takes part again once woken: within some hundreds of jobs
  // of 64 tasks each (each task long enough, 20 us, for a woken worker to claim some)
  for (int round = 0; round < 500 && on_worker.load() == 0; ++round)
    pool.run_tasks(64, [&](int) {
      hits.fetch_add(1, std::memory_order_relaxed);
      if (std::this_thread::get_id() != caller) on_worker.fetch_add(1, std::memory_order_relaxed);
      std::this_thread::sleep_for(std::chrono::microseconds(20));
    });
  EXPECT_GT(on_worker.load(), 0);
  EXPECT_EQ(hits.load() % 64, 0);
}

// A pool destroyed right after it is made (its workers may not have started yet) must not hang.
TEST(ThreadPool, DestroyedAtOnce) {
  for (int k = 0; k < 200; ++k) ThreadPool pool(2);
  SUCCEED();
}

}  // namespace
}  // namespace sievelab
