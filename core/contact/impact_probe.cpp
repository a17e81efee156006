#include "core/contact/impact_probe.hpp"

#include <cmath>

namespace sievelab {

namespace {

// The time (from the step's start) at which a linear gap between x0 and x1 over dt crosses zero.
double crossing_s(double x0, double x1, double dt_s) { return x0 == x1 ? 0.0 : dt_s * x0 / (x0 - x1); }

}  // namespace

ImpactMeasure integrate_impact(const ImpactKind& kind, double dt_s, double phase, long max_steps) {
  const double m = kind.m_eff_kg, h = 0.5 * dt_s;
  const double m_slide = m / 3.5;  // the contact points' inertia across the normal (see the header)
  const double w_in = -kind.normal_speed_mps, u_in = kind.tangential_speed_mps;
  double gap = phase * kind.normal_speed_mps * dt_s;  // > 0: apart
  double w = w_in, u = u_in, fn = 0, ft = 0, dissipated = 0;
  Vec3 xi = Vec3::Zero();
  const Vec3 n(0, 0, 1);  // from the other body to this one
  ImpactMeasure out;
  const double kinetic_in = 0.5 * m * w * w + 0.5 * m_slide * u * u;
  double t_s = 0, onset_s = -1, end_s = -1;  // t_s: the step's start
  while (out.steps <= max_steps) {
    w += h * fn / m;
    u += h * ft / m_slide;
    const double gap_old = gap;
    gap += dt_s * w;
    if (gap < 0) {  // touching: the step's test is distance < r_i + r_j
      if (onset_s < 0) onset_s = t_s + crossing_s(gap_old, gap, dt_s);
      const ContactForce c = hertz_mindlin(kind.law, -gap, kind.r_eff_m, m, n, Vec3(u, 0, w), xi, dt_s);
      fn = c.force.z();
      ft = c.force.x();
      dissipated += c.dissipated_j;
      ++out.steps;
      if (fn == 0 && w > 0) {  // coasting apart: see the header
        end_s = t_s + dt_s + (-gap) / w;
        dissipated += c.elastic_j;
        gap = 0;
        break;
      }
    } else if (onset_s >= 0) {  // the contact ended in this step
      end_s = t_s + crossing_s(gap_old, gap, dt_s);
      fn = ft = 0;
      break;
    }
    w += h * fn / m;
    u += h * ft / m_slide;
    t_s += dt_s;
    if (!std::isfinite(gap + w + u)) return out;
  }
  if (!(gap >= 0 && onset_s >= 0)) return out;  // still touching after max_steps
  out.separated = true;
  out.duration_s = end_s - onset_s;
  out.restitution = -w / w_in;
  out.tangential = u_in != 0 ? u / u_in : 0.0;
  const double kinetic_out = 0.5 * m * w * w + 0.5 * m_slide * u * u;
  out.energy_residual = (kinetic_out + dissipated - kinetic_in) / kinetic_in;
  return out;
}

}  // namespace sievelab
