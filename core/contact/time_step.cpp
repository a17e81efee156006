#include "core/contact/time_step.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>

namespace sievelab {

double rayleigh_time_step_s(double radius_m, double density_kgpm3, double youngs_modulus_pa,
                            double poisson_ratio) {
  const double shear_pa = youngs_modulus_pa / (2 * (1 + poisson_ratio));
  return M_PI * radius_m * std::sqrt(density_kgpm3 / shear_pa) / (0.1631 * poisson_ratio + 0.8766);
}

double hertz_contact_duration_s(double m_eff_kg, double r_eff_m, double e_star_pa,
                                double impact_speed_mps) {
  // t_c = 2.94 (5/4 m*/(K))^(2/5) v^(-1/5) with K = 4/3 E* sqrt(R*), i.e. 2.868 (m*^2/(R* E*^2 v))^(1/5)
  const double k = (4.0 / 3.0) * e_star_pa * std::sqrt(r_eff_m);
  return 2.9432 * std::pow(1.25 * m_eff_kg / k, 0.4) * std::pow(impact_speed_mps, -0.2);
}

double hertz_peak_overlap_m(double m_eff_kg, double r_eff_m, double e_star_pa, double impact_speed_mps) {
  const double k = (4.0 / 3.0) * e_star_pa * std::sqrt(r_eff_m);
  return std::pow(1.25 * m_eff_kg * impact_speed_mps * impact_speed_mps / k, 0.4);
}

double hertz_peak_force_n(double m_eff_kg, double r_eff_m, double e_star_pa, double impact_speed_mps) {
  const double k = (4.0 / 3.0) * e_star_pa * std::sqrt(r_eff_m);
  const double d = hertz_peak_overlap_m(m_eff_kg, r_eff_m, e_star_pa, impact_speed_mps);
  return k * d * std::sqrt(d);
}

double dashpot_time_step_s(double alpha, double m_eff_kg, double r_eff_m, double e_star_pa, double impact_speed_mps) {
  if (!(alpha > 0)) return INFINITY;
  const double k = (4.0 / 3.0) * e_star_pa * std::sqrt(r_eff_m);
  const double d = hertz_peak_overlap_m(m_eff_kg, r_eff_m, e_star_pa, impact_speed_mps);
  const double rate = alpha * std::sqrt(k / m_eff_kg) * std::sqrt(std::sqrt(d));  // c / m*, 1/s
  return kDashpotFraction / rate;
}

CriticalTimeStep critical_time_step(double rayleigh_s, const SmallestContacts& c, double v_mps) {
  const double r = c.radius_m, m = c.mass_kg;
  CriticalTimeStep out;
  const double t_pair = hertz_contact_duration_s(0.5 * m, 0.5 * r, c.particle_e_star_pa, v_mps);
  const double t_wall = hertz_contact_duration_s(m, c.wall_r_eff_m, c.wall_e_star_pa, v_mps);
  out.hertz_contact_s = std::min(t_pair, t_wall);
  out.dashpot_s = std::min(dashpot_time_step_s(c.particle_alpha, 0.5 * m, 0.5 * r, c.particle_e_star_pa, v_mps),
                           dashpot_time_step_s(c.wall_alpha, m, c.wall_r_eff_m, c.wall_e_star_pa, v_mps));
  out.critical_s = std::min({kRayleighFraction * rayleigh_s, out.hertz_contact_s / kStepsPerContact, out.dashpot_s});
  return out;
}

double round_time_step_at_or_below(double x_s) {
  const double decade = std::pow(10.0, std::floor(std::log10(x_s)));
  for (double m : {8.0, 6.0, 5.0, 4.0, 3.0, 2.5, 2.0, 1.5, 1.2, 1.0})
    if (m * decade <= x_s) return m * decade;
  return decade;
}

double auto_time_step_s(double critical_s) { return round_time_step_at_or_below(0.5 * critical_s); }

}  // namespace sievelab
