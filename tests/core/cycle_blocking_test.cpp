// Cycle-resolved blocking (core/sim/cycle_blocking.hpp): per-period statistics from a
// constructed sequence of blocking maps, the periods of a vibrating run across a change of F,
// and a resumed run that gives the same periods bit for bit.
#include "core/sim/cycle_blocking.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <unistd.h>

#include "core/sim/simulation.hpp"
#include "core/sim/world.hpp"
#include "sieve_scenes.hpp"

namespace sievelab {
namespace {

constexpr int N = kCycleSubsamples;

// The map at one observation: aperture k blocked when blocked(k) is.
template <class Blocked>
std::vector<ApertureState> map_of(int apertures, Blocked blocked) {
  std::vector<ApertureState> map(static_cast<std::size_t>(apertures));
  for (int k = 0; k < apertures; ++k) map[static_cast<std::size_t>(k)].blocked = blocked(k);
  return map;
}

// Periods of T = 1 s observed at t = turn + j / N. Aperture 0 is plugged through periods 0 and
// 1 (and at the observation that closes period 1); aperture 1 is plugged in period 0 until
// j = 16, when its plug leaves; 2 and 3 stay open.
TEST(CycleBlocking, PlugThroughTwoPeriodsIsPersistentOneThatLeavesMidPeriodIsNot) {
  CycleBlocking c;
  const double T = 1.0;
  for (int turn = 0; turn <= 2; ++turn) {
    for (int j = 0; j < N; ++j) {
      if (turn == 2 && j > 0) break;  // the observation at j = 0 of turn 2 closes period 1
      const double t = turn * T + j * T / N;
      const auto map = map_of(4, [&](int k) { return k == 0 || (k == 1 && turn == 0 && j < 16); });
      add_cycle_observation(c, map, turn, j, t, 2 * M_PI * j / N, 0);
    }
  }
  ASSERT_EQ(c.completed.size(), 2u);
  const CycleSample& p0 = c.completed[0];
  const CycleSample& p1 = c.completed[1];
  EXPECT_EQ(p0.cycle, 0);
  EXPECT_EQ(p1.cycle, 1);
  EXPECT_DOUBLE_EQ(p0.t_start_s, 0);
  EXPECT_DOUBLE_EQ(p0.t_end_s, T);
  EXPECT_NEAR(p0.frequency_hz, 1 / T, 1e-12);
  // aperture 0 stays through both; aperture 1 left mid-period: not persistent
  EXPECT_DOUBLE_EQ(p0.blocked_persistent, 0.25);
  EXPECT_DOUBLE_EQ(p1.blocked_persistent, 0.25);
  // time means by the trapezoidal rule: aperture 1 blocked for 15.5 of 32 intervals
  EXPECT_NEAR(p0.blocked_mean, 0.25 + 0.25 * 15.5 / N, 1e-12);
  EXPECT_NEAR(p1.blocked_mean, 0.25, 1e-12);
  EXPECT_DOUBLE_EQ(p0.blocked_max, 0.5);
  EXPECT_DOUBLE_EQ(p1.blocked_max, 0.25);
}

// A plug that stays through two whole periods and the next closing observation is persistent
// in both, one that is open at a single observation is not.
TEST(CycleBlocking, OneOpenObservationBreaksPersistence) {
  CycleBlocking c;
  for (int turn = 0; turn <= 2; ++turn)
    for (int j = 0; j < N && !(turn == 2 && j > 0); ++j) {
      const auto map = map_of(2, [&](int k) { return k == 0 || !(turn == 1 && j == 7); });
      add_cycle_observation(c, map, turn, j, turn + j / double(N), 2 * M_PI * j / N, 0);
    }
  ASSERT_EQ(c.completed.size(), 2u);
  EXPECT_DOUBLE_EQ(c.completed[0].blocked_persistent, 1.0);
  EXPECT_DOUBLE_EQ(c.completed[1].blocked_persistent, 0.5);
}

// Tracking that starts in mid-period reports no partial period.
TEST(CycleBlocking, StartInMidPeriodOpensAtTheNextTurn) {
  CycleBlocking c;
  const auto map = map_of(1, [](int) { return true; });
  for (int j = 10; j < N; ++j) add_cycle_observation(c, map, 5, j, 5 + j / double(N), 0, 0);
  EXPECT_FALSE(c.open);
  for (int j = 0; j < N; ++j) add_cycle_observation(c, map, 6, j, 6 + j / double(N), 0, 0);
  add_cycle_observation(c, map, 7, 0, 7, 0, 0);
  ASSERT_EQ(c.completed.size(), 1u);
  EXPECT_EQ(c.completed[0].cycle, 6);
  EXPECT_DOUBLE_EQ(c.completed[0].blocked_persistent, 1.0);
}

// One sphere resting on a still plate keeps the bed simple; the mesh vibrates at 28 Hz, then
// the slider's change to 40 Hz at t = 0.2 s ramps over one old period. Periods are turns of
// the phase: before the change they last 1/28 s, after the ramp 1/40 s (each to within a step
// at either end), the one with the ramp lies between, and none is skipped or cut.
TEST(CycleBlocking, FrequencyChangeStartsNewPeriodsOnTheTurnsOfThePhase) {
  Scene s = test::still_mesh(MeshKind::plate);
  s.vibration.frequency_hz = 28;
  s.vibration.amplitude_m = 0.5e-3;
  const MeshGeometry g = test::geometry_of(s);
  s.particle.push_back(test::ball(0.5 * g.pitch_m, 0, g.top_z_m + 4e-3, 0, 0, 0, 8e-3));
  Simulation sim(s, SimulationOptions{1, false});
  sim.settle();
  sim.track_cycles();
  sim.run_until(0.2);
  sim.set_vibration(40, 0.5e-3);
  sim.run_until(0.5);
  const double dt = sim.time_step().dt_s;
  const std::vector<CycleSample>& cycles = sim.cycles();
  ASSERT_GT(cycles.size(), 15u);
  const double ramp_end_s = 0.2 + 1.0 / 28;
  int before = 0, after = 0;
  for (std::size_t k = 0; k < cycles.size(); ++k) {
    const CycleSample& c = cycles[k];
    EXPECT_EQ(c.cycle, static_cast<int>(k));
    if (k > 0) {
      EXPECT_EQ(c.t_start_s, cycles[k - 1].t_end_s) << "periods follow each other";
    }
    const double span = c.t_end_s - c.t_start_s;
    if (c.t_end_s <= 0.2) {
      EXPECT_NEAR(span, 1.0 / 28, 2 * dt) << k;
      EXPECT_NEAR(c.t_start_s, k / 28.0, dt) << k;
      ++before;
    } else if (c.t_start_s >= ramp_end_s) {
      EXPECT_NEAR(span, 1.0 / 40, 2 * dt) << k;
      EXPECT_NEAR(c.frequency_hz, 40, 0.1) << k;
      ++after;
    } else {
      EXPECT_GT(span, 1.0 / 40 - 2 * dt) << k;
      EXPECT_LT(span, 1.0 / 28 + 2 * dt) << k;
    }
  }
  EXPECT_EQ(before, 5);  // 0.2 s * 28 Hz = 5.6 turns
  EXPECT_GE(after, 10);
}

// A woven bed with friction (tests/core/state_file_test.cpp): cycles and plug history of a run
// saved at t1 and resumed equal, bit for bit, those of the run that never stopped.
TEST(CycleBlocking, ResumedRunGivesTheSamePeriodsAndPlugHistory) {
  Scene s;
  s.name = "cycles";
  s.column.diameter_m = 0.08;
  s.particles.small_count = 60;
  s.particles.large_count = 120;
  s.particles.seed = 7;
  const std::string text = "cycles test scene\n";
  Simulation run(s, SimulationOptions{1, false});
  run.settle();
  run.track_cycles();
  run.run_until(0.12);
  run.sample();
  const std::string saved = run.save_state_bytes(text);
  run.run_until(0.25);
  run.sample();
  Simulation resumed(s, SimulationOptions{1, false});
  resumed.load_state_bytes(saved, text);
  EXPECT_TRUE(resumed.tracking_cycles());
  resumed.run_until(0.25);
  resumed.sample();
  ASSERT_GT(run.cycles().size(), 5u);
  ASSERT_EQ(resumed.cycles().size(), run.cycles().size());
  for (std::size_t k = 0; k < run.cycles().size(); ++k) {
    const CycleSample &a = run.cycles()[k], &b = resumed.cycles()[k];
    EXPECT_EQ(a.t_start_s, b.t_start_s);
    EXPECT_EQ(a.t_end_s, b.t_end_s);
    EXPECT_EQ(a.blocked_mean, b.blocked_mean) << k;
    EXPECT_EQ(a.blocked_max, b.blocked_max) << k;
    EXPECT_EQ(a.blocked_persistent, b.blocked_persistent) << k;
    EXPECT_EQ(a.plugs_started, b.plugs_started) << k;
  }
  ASSERT_EQ(resumed.apertures().size(), run.apertures().size());
  for (std::size_t k = 0; k < run.apertures().size(); ++k) {
    EXPECT_EQ(resumed.apertures()[k].longest_dwell_s, run.apertures()[k].longest_dwell_s);
    EXPECT_EQ(resumed.apertures()[k].distinct_plugs, run.apertures()[k].distinct_plugs);
  }
  EXPECT_EQ(resumed.curve().back().small_touched_mesh_fraction, run.curve().back().small_touched_mesh_fraction);
}

}  // namespace
}  // namespace sievelab
