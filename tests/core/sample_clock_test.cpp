// Phase-locked sampling (core/sim/sample_clock.hpp): each sample falls on the requested
// vibration phase to within one step's phase advance 2 pi F dt, one per period when every_s
// is shorter than a period, also across a live change of F; the time grid is unchanged.
#include "core/sim/sample_clock.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "core/sim/vibration.hpp"

namespace sievelab {
namespace {

// (a - b) mod 2 pi in [0, 2 pi)
double ahead_rad(double a, double b) {
  const double d = std::fmod(a - b, 2 * M_PI);
  return d < 0 ? d + 2 * M_PI : d;
}

struct Samples {
  std::vector<double> t_s, phase_rad;
};

Samples sample(SampleClock clock, double f_hz, double dt_s, double end_s, double change_at_s = -1, double f_new_hz = 0) {
  Vibration v = Vibration::start(f_hz, 1e-3);
  Samples out;
  clock.sampled_at(0, v.phase_rad);
  for (long k = 1; k * dt_s < end_s; ++k) {
    if (change_at_s > 0 && std::abs(k * dt_s - change_at_s) < 0.5 * dt_s) v.retarget(f_new_hz, 1e-3);
    v.advance(dt_s);
    const double t = k * dt_s, phase = std::fmod(v.phase_rad, 2 * M_PI);
    if (!clock.due(t, phase)) continue;
    out.t_s.push_back(t);
    out.phase_rad.push_back(phase);
    clock.sampled_at(t, phase);
  }
  return out;
}

TEST(SampleClock, PhaseLockedSamplesHitThePhaseWithinOneStep) {
  const double f = 28, dt = 1e-5, target_deg = 90;
  const Samples r = sample(SampleClock(0.01, dt, true, target_deg), f, dt, 1.0);
  ASSERT_GE(r.t_s.size(), 27u);  // one per period over 1 s at 28 Hz
  EXPECT_LE(r.t_s.size(), 28u);
  for (std::size_t k = 0; k < r.t_s.size(); ++k) {
    EXPECT_LT(ahead_rad(r.phase_rad[k], target_deg * M_PI / 180), 2 * M_PI * f * dt) << k;
    if (k) {
      EXPECT_NEAR(r.t_s[k] - r.t_s[k - 1], 1 / f, dt) << k;
    }
  }
}

TEST(SampleClock, PhaseLockedAcrossAFrequencyChangeAndSlowerThanThePeriod) {
  const double dt = 2e-5;
  const Samples r = sample(SampleClock(0.01, dt, true, 200), 28, dt, 0.6, 0.3, 45);
  ASSERT_GE(r.t_s.size(), 21u);  // 0.3 s at 28 Hz and 0.3 s at 45 Hz, one turn of ramp
  for (std::size_t k = 0; k < r.t_s.size(); ++k) EXPECT_LT(ahead_rad(r.phase_rad[k], 200 * M_PI / 180), 2 * M_PI * 45 * dt);
  // every_s of several periods: the first such phase after each grid time
  const Samples slow = sample(SampleClock(0.1, dt, true, 0), 28, dt, 1.0);
  ASSERT_EQ(slow.t_s.size(), 9u);
  for (std::size_t k = 0; k < slow.t_s.size(); ++k) {
    EXPECT_GE(slow.t_s[k], 0.1 * (k + 1) - 0.5 * dt);
    EXPECT_LT(slow.t_s[k], 0.1 * (k + 1) + 1 / 28.0 + dt);
  }
}

TEST(SampleClock, TimeGridSamplesAtTheFirstStepAtOrPastEachMultiple) {
  const double dt = 3e-5;
  const Samples r = sample(SampleClock(0.01, dt, false, 0), 28, dt, 0.5);
  ASSERT_EQ(r.t_s.size(), 49u);
  for (std::size_t k = 0; k < r.t_s.size(); ++k) {
    EXPECT_GE(r.t_s[k], 0.01 * (k + 1) - 0.5 * dt);
    EXPECT_LT(r.t_s[k], 0.01 * (k + 1) + dt);
  }
}

}  // namespace
}  // namespace sievelab
