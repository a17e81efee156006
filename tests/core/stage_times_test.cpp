// The step's opt-in stage clock (core/sim/stage_times.hpp): with it on, every stage gets a
// time, the steps are counted and the stages add up to no more than the wall time around the
// steps (they are laps of one monotonic clock inside it); off, it stays zero; and it never
// moves a bit of the state.
#include <gtest/gtest.h>

#include <chrono>

#include "core/sim/simulation.hpp"
#include "core/sim/stage_times.hpp"
#include "core/sim/world.hpp"
#include "test_scenes.hpp"

namespace sievelab {
namespace {

constexpr int kSteps = 200;

TEST(StageTimes, EveryStageIsTimedAndTheyFitInTheWallTime) {
  Simulation sim(test::small_bed(MeshKind::woven), SimulationOptions{1, false});
  sim.track_cycles();  // settles; the cycle-blocking observations are part of the diagnostics
  sim.time_stages(true);
  const auto before = std::chrono::steady_clock::now();
  for (int k = 0; k < kSteps; ++k) sim.step();
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - before).count();
  const StageTimes& t = sim.stage_times();
  EXPECT_EQ(t.steps, static_cast<std::uint64_t>(kSteps));
  for (int s = 0; s < kStageCount; ++s) EXPECT_GE(t.seconds[s], 0.0) << stage_name(static_cast<Stage>(s));
  // the passes over the particles take measurable time in 200 steps of 180 spheres
  EXPECT_GT(t[Stage::integration], 0.0);
  EXPECT_GT(t[Stage::contacts_and_kick], 0.0);
  EXPECT_GT(t.total_s(), 0.0);
  EXPECT_LE(t.total_s(), wall_s);

  sim.reset_stage_times();
  EXPECT_EQ(sim.stage_times().steps, 0u);
  EXPECT_EQ(sim.stage_times().total_s(), 0.0);
}

// On two threads passes B and C run as one job: pass B's time is the slowest block's B inside
// it, credited to pair_contacts, the rest of the job to contacts_and_kick.
TEST(StageTimes, OnTwoThreadsPassBKeepsATimeOfItsOwn) {
  Simulation sim(test::small_bed(MeshKind::woven), SimulationOptions{2, false});
  sim.track_cycles();
  sim.time_stages(true);
  const auto before = std::chrono::steady_clock::now();
  for (int k = 0; k < kSteps; ++k) sim.step();
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - before).count();
  const StageTimes& t = sim.stage_times();
  ASSERT_GT(sim.world().state.neighbours.cross_pairs(), 0u);
  EXPECT_GT(t[Stage::pair_contacts], 0.0);
  EXPECT_GT(t[Stage::contacts_and_kick], 0.0);
  EXPECT_LE(t.total_s(), wall_s);
}

// credit: part of the time since the last lap to one stage, the rest to the next lap; the
// stages still add up to the clock's whole time.
TEST(StageClock, CreditedTimeComesOutOfTheNextLap) {
  StageTimes times;
  const auto before = std::chrono::steady_clock::now();
  StageClock clock(&times);
  while (std::chrono::steady_clock::now() - before < std::chrono::milliseconds(4)) {}
  clock.credit(Stage::pair_contacts, 1e-3);
  clock.lap(Stage::contacts_and_kick);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - before).count();
  EXPECT_DOUBLE_EQ(times[Stage::pair_contacts], 1e-3);
  EXPECT_GT(times[Stage::contacts_and_kick], 2.9e-3);
  EXPECT_LE(times.total_s(), wall_s);
}

TEST(StageTimes, OffByDefaultTheyStayZero) {
  Simulation sim(test::small_bed(MeshKind::woven), SimulationOptions{1, false});
  sim.track_cycles();
  for (int k = 0; k < kSteps; ++k) sim.step();
  const StageTimes& t = sim.stage_times();
  EXPECT_EQ(t.steps, 0u);
  for (int s = 0; s < kStageCount; ++s) EXPECT_EQ(t.seconds[s], 0.0) << stage_name(static_cast<Stage>(s));
}

std::uint64_t hash_after_steps(int threads, bool timed) {
  Simulation sim(test::small_bed(MeshKind::woven), SimulationOptions{threads, false});
  sim.time_stages(timed);  // on from the first settling step
  sim.settle();
  for (int k = 0; k < kSteps; ++k) sim.step();
  return sim.state_hash();
}

TEST(StageTimes, TimingLeavesTheStateHashUnchanged) {
  const std::uint64_t untimed = hash_after_steps(1, false);
  EXPECT_EQ(hash_after_steps(1, true), untimed) << "1 thread";
  EXPECT_EQ(hash_after_steps(2, true), untimed) << "2 threads";
}

}  // namespace
}  // namespace sievelab
