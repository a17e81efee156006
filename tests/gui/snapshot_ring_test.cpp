// The replay ring: a snapshot scrubbed back to is the one recorded, bit for bit, the memory
// stays within its budget by dropping the oldest, and a new run starts an empty ring.
#include "app/gui/snapshot_ring.hpp"

#include <gtest/gtest.h>

#include "app/gui/sim_loop.hpp"
#include "tests/gui/gui_test_scenes.hpp"

namespace sievelab {
namespace {

// Snapshots of a real run (20 spheres falling onto the woven mesh), one per 40 steps.
std::vector<Snapshot> recorded_run(int count) {
  CommandQueue commands;
  SnapshotExchange frames;
  LoopControl control;
  LoopOptions options;
  options.simulation.threads = 1;
  SimulationLoop loop(gui_test::small_bed(), options, commands, frames, control);
  EXPECT_TRUE(loop.start());
  std::vector<Snapshot> out;
  for (int k = 0; k < count; ++k) {
    for (int s = 0; s < 40; ++s) loop.tick();
    out.push_back(loop.simulation()->snapshot());
  }
  return out;
}

TEST(SnapshotRing, AScrubbedSnapshotEqualsTheOneRecorded) {
  const std::vector<Snapshot> run = recorded_run(30);
  SnapshotRing ring(SnapshotRing::kDefaultBudgetBytes, 0.0);
  for (const Snapshot& s : run) ASSERT_TRUE(ring.record(s, 1));
  ASSERT_EQ(ring.size(), run.size());
  for (std::size_t k : {std::size_t{0}, std::size_t{7}, run.size() - 1}) {
    const std::size_t i = ring.index_near(run[k].t_s);
    EXPECT_EQ(i, k);
    EXPECT_TRUE(same_replay_state(ring.at(i), run[k])) << "snapshot " << k << " at t = " << run[k].t_s;
  }
  // the states differ along the run (the spheres fall), so the equality above means something
  EXPECT_FALSE(same_replay_state(ring.at(0), run[1]));
  // what the ring leaves out: the curve, held by the plots
  EXPECT_TRUE(ring.at(5).curve.empty());
}

TEST(SnapshotRing, StaysWithinItsBudgetByDroppingTheOldest) {
  const std::vector<Snapshot> run = recorded_run(12);
  SnapshotRing probe;
  probe.record(run[0], 1);
  const std::size_t one = probe.bytes();
  ASSERT_GT(one, 20 * 3 * sizeof(float));
  SnapshotRing ring(5 * one + one / 2, 0.0);  // room for five
  for (const Snapshot& s : run) ring.record(s, 1);
  EXPECT_EQ(ring.size(), 5u);
  EXPECT_LE(ring.bytes(), ring.budget_bytes());
  EXPECT_DOUBLE_EQ(ring.oldest_t_s(), run[run.size() - 5].t_s);
  EXPECT_DOUBLE_EQ(ring.newest_t_s(), run.back().t_s);
}

TEST(SnapshotRing, KeepsOnePerIntervalAndStartsAfreshForANewRun) {
  const std::vector<Snapshot> run = recorded_run(10);  // 0.4 ms apart (40 steps of 10 us)
  SnapshotRing ring(SnapshotRing::kDefaultBudgetBytes, 1e-3);
  int kept = 0;
  for (const Snapshot& s : run) kept += ring.record(s, 1);
  EXPECT_EQ(kept, 4);  // t = 0.4, 1.6, 2.8, 4.0 ms: each at least 1 ms after the last kept
  EXPECT_TRUE(ring.record(run[0], 2));  // run 2 begins: the ring holds only it
  EXPECT_EQ(ring.size(), 1u);
}

}  // namespace
}  // namespace sievelab
