// The motion of mesh and column, z(t) = A sin(phi(t)), phi' = 2 pi F (DESIGN.md: z = A sin(2 pi F t)).
//
// A live change of F or A (the window's sliders) must not make the mesh jump in position or in
// velocity. The phase is therefore integrated, never recomputed from t, and F and A move from old
// to new values along a smoothstep s(u) = 3u^2 - 2u^3 over one period of the old frequency
// (bounded to [5 ms, 100 ms]). Then z = A(t) sin(phi) and v = A'(t) sin(phi) + 2 pi F(t) A(t) cos(phi)
// are continuous: A, F are continuous and A' is zero at both ends of the ramp.
#pragma once
#include <algorithm>
#include <cmath>

namespace sievelab {

struct Vibration {
  double phase_rad = 0;
  double t_s = 0;  // time since vibration started
  // ramp from (f0, a0) to (f1, a1) over [ramp_start_s, ramp_start_s + ramp_s]
  double f0_hz = 0, a0_m = 0, f1_hz = 0, a1_m = 0;
  double ramp_start_s = 0, ramp_s = 0;
  bool running = false;  // false: at rest at z = 0 (settling)

  static Vibration start(double frequency_hz, double amplitude_m) {
    Vibration v;
    v.f0_hz = v.f1_hz = frequency_hz;
    v.a0_m = v.a1_m = amplitude_m;
    v.running = true;
    return v;
  }

  double ramp_u() const {
    if (ramp_s <= 0) return 1;
    return std::clamp((t_s - ramp_start_s) / ramp_s, 0.0, 1.0);
  }
  static double smooth(double u) { return u * u * (3 - 2 * u); }
  double frequency_hz() const { return f0_hz + (f1_hz - f0_hz) * smooth(ramp_u()); }
  double amplitude_m() const { return a0_m + (a1_m - a0_m) * smooth(ramp_u()); }
  double amplitude_rate_mps() const {
    const double u = ramp_u();
    if (ramp_s <= 0 || u <= 0 || u >= 1) return 0;
    return (a1_m - a0_m) * 6 * u * (1 - u) / ramp_s;
  }

  double z_m() const { return running ? amplitude_m() * std::sin(phase_rad) : 0; }
  double vz_mps() const {
    if (!running) return 0;
    return amplitude_rate_mps() * std::sin(phase_rad) +
           2 * M_PI * frequency_hz() * amplitude_m() * std::cos(phase_rad);
  }

  // Advances by dt, the phase by the trapezoidal rule on F(t) (exact while F is constant).
  void advance(double dt_s) {
    if (!running) return;
    const double f_before = frequency_hz();
    t_s += dt_s;
    const double f_after = frequency_hz();
    phase_rad += M_PI * (f_before + f_after) * dt_s;
    if (phase_rad > 2 * M_PI * 1024) phase_rad = std::fmod(phase_rad, 2 * M_PI);
  }

  // New targets, reached smoothly from the present values starting now.
  void retarget(double frequency_hz_new, double amplitude_m_new) {
    const double f_now = frequency_hz(), a_now = amplitude_m();
    const double period = f_now > 0 ? 1.0 / f_now : 0.1;
    f0_hz = f_now;
    a0_m = a_now;
    f1_hz = frequency_hz_new;
    a1_m = amplitude_m_new;
    ramp_start_s = t_s;
    ramp_s = std::clamp(period, 0.005, 0.1);
  }
};

}  // namespace sievelab
