// Commands arrive whole, in the order each producer pushed them, and wake an idle consumer.
#include "app/gui/command_queue.hpp"

#include <chrono>
#include <thread>

#include <gtest/gtest.h>

namespace sievelab {
namespace {

TEST(CommandQueue, KeepsOrderAndTakesAll) {
  CommandQueue queue;
  queue.push(SetVibration{30, 2e-3});
  queue.push(SetMeshKind{MeshKind::plate});
  queue.push(StepOnce{3});
  EXPECT_EQ(queue.size(), 3u);
  const auto batch = queue.take_all();
  ASSERT_EQ(batch.size(), 3u);
  EXPECT_DOUBLE_EQ(std::get<SetVibration>(batch[0]).frequency_hz, 30);
  EXPECT_EQ(std::get<SetMeshKind>(batch[1]).kind, MeshKind::plate);
  EXPECT_EQ(std::get<StepOnce>(batch[2]).steps, 3);
  EXPECT_TRUE(queue.take_all().empty());
  EXPECT_EQ(queue.pushed_count(), 3u);
}

TEST(CommandQueue, WhichCommandsRebuild) {
  EXPECT_FALSE(rebuilds_simulation(SetVibration{}));
  EXPECT_FALSE(rebuilds_simulation(StepOnce{}));
  EXPECT_FALSE(rebuilds_simulation(RunTo{}));
  EXPECT_FALSE(rebuilds_simulation(SetSpeedLimit{}));
  EXPECT_TRUE(rebuilds_simulation(SetMeshKind{}));
  EXPECT_TRUE(rebuilds_simulation(SetSeed{}));
  EXPECT_TRUE(rebuilds_simulation(SetSizePair{}));
  EXPECT_TRUE(rebuilds_simulation(Reset{}));
}

TEST(CommandQueue, ManyProducersLoseNothingAndKeepEachOnesOrder) {
  CommandQueue queue;
  constexpr int kPerProducer = 2000;
  std::vector<std::thread> producers;
  for (int p = 0; p < 3; ++p)
    producers.emplace_back([&, p] {
      for (int i = 0; i < kPerProducer; ++i) queue.push(SetSeed{static_cast<std::uint64_t>(p * 100000 + i)});
    });
  std::vector<int> next(3, 0);
  int taken = 0, out_of_order = 0;
  while (taken < 3 * kPerProducer) {
    for (const Command& c : queue.take_all()) {
      const auto seed = static_cast<int>(std::get<SetSeed>(c).seed);
      const int p = seed / 100000, i = seed % 100000;
      out_of_order += i != next[p];
      next[p] = i + 1;
      ++taken;
    }
  }
  for (std::thread& t : producers) t.join();
  EXPECT_EQ(out_of_order, 0);
  EXPECT_EQ(taken, 3 * kPerProducer);
}

TEST(CommandQueue, APushWakesAWaitingConsumerEarly) {
  CommandQueue queue;
  std::thread producer([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    queue.push(Reset{});
  });
  const auto start = std::chrono::steady_clock::now();
  queue.wait_for(std::chrono::seconds(20));
  const double waited_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  producer.join();
  EXPECT_LT(waited_s, 10.0);  // woken by the push, not by the 20 s timeout
  EXPECT_EQ(queue.size(), 1u);
}

}  // namespace
}  // namespace sievelab
