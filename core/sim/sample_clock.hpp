// When a run takes its samples (timeseries.csv, blocking.csv, particles.csv). On the time grid
// (default): at the first step at or past k * every_s, within half a step. Phase-locked
// (output.phase_locked): after each grid time, at the first step at or past the vibration phase
// phi = output.phase_deg (mod 360 deg), so that consecutive samples see the mesh at the same
// phase and compare cycle to cycle; the phase then lies within one step's phase advance
// 2 pi F dt of the requested one. With every_s below one period that is one sample per period.
#pragma once
#include <cmath>
#include <cstdint>

namespace sievelab {

class SampleClock {
 public:
  SampleClock(double every_s, double dt_s, bool phase_locked, double phase_deg)
      : every_s_(every_s), dt_s_(dt_s), locked_(phase_locked), target_rad_(phase_deg * M_PI / 180) {}

  // After a sample at t_s: the next grid time is the first multiple of every_s after it.
  // phase_rad is the vibration phase now (the crossing test needs the phase of the step before).
  void sampled_at(double t_s, double phase_rad) {
    next_ = static_cast<std::uint64_t>((t_s + 0.5 * dt_s_) / every_s_) + 1;
    last_offset_rad_ = offset(phase_rad);
  }

  // After each step: is a sample due now?
  bool due(double t_s, double phase_rad) {
    const bool grid = t_s >= static_cast<double>(next_) * every_s_ - 0.5 * dt_s_;
    if (!locked_) return grid;
    const double now = offset(phase_rad);
    const bool crossed = now < last_offset_rad_;  // phi - target wrapped: phi reached the target
    last_offset_rad_ = now;
    return grid && crossed;
  }

 private:
  // (phi - target) mod 2 pi in [0, 2 pi)
  double offset(double phase_rad) const {
    const double d = std::fmod(phase_rad - target_rad_, 2 * M_PI);
    return d < 0 ? d + 2 * M_PI : d;
  }
  double every_s_, dt_s_;
  bool locked_;
  double target_rad_;
  std::uint64_t next_ = 1;
  double last_offset_rad_ = 0;
};

}  // namespace sievelab
