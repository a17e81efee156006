// The critical time step of a Hertzian DEM scene.
//
// Rayleigh step (Li, Xu & Thornton, Powder Technol. 160 (2005) 219; as used by LIGGGHTS'
// check/timestep/gran): the time a Rayleigh surface wave takes to cross the smallest particle,
//   T_R = pi r sqrt(rho / G) / (0.1631 nu + 0.8766),  G = E / (2 (1 + nu)).
// Hertz contact duration of an elastic impact at speed v (Johnson, Contact Mechanics 1985, eq. 11.24):
//   t_c = 2.868 (m*^2 / (R* E*^2 v))^(1/5).
// Dashpot step: the Tsuji dashpot's rate c/m* = alpha sqrt(K/m*) delta_max^(1/4) at the peak
// overlap of that impact (contact_law.hpp) must be resolved too: omega t_c = 3.29 for Hertz, so
// c dt/m* = 3.29 alpha dt/t_c, and a strongly damped contact (e = 0.01: alpha = 10.7) is at the
// edge of the explicit scheme's stability at t_c/20 (measured: e comes out 0.079, not 0.01; at
// t_c/10 the contact creates energy). dt <= kDashpotFraction m*/c keeps e within 10% and the
// energy balance within 1% of the impact energy (t_c/100 for e = 0.01); it never binds for e > 0.15.
// The step is called safe when dt <= critical = min(kRayleighFraction T_R, t_c / kStepsPerContact,
// dashpot step): the first keeps the explicit scheme inside the stability region of the stiffest
// contact, the second resolves the shortest impact with enough steps for the restitution to come
// out right, the third resolves its damping.
#pragma once

namespace sievelab {

inline constexpr double kRayleighFraction = 0.2;
inline constexpr double kStepsPerContact = 20.0;
inline constexpr double kDashpotFraction = 0.35;

double rayleigh_time_step_s(double radius_m, double density_kgpm3, double youngs_modulus_pa,
                            double poisson_ratio);

double hertz_contact_duration_s(double m_eff_kg, double r_eff_m, double e_star_pa,
                                double impact_speed_mps);

// kDashpotFraction m*/c at the peak overlap of the elastic impact at that speed; infinite for alpha = 0.
double dashpot_time_step_s(double alpha, double m_eff_kg, double r_eff_m, double e_star_pa, double impact_speed_mps);

// Peak overlap and peak force of the same elastic impact (Johnson eq. 11.22).
double hertz_peak_overlap_m(double m_eff_kg, double r_eff_m, double e_star_pa, double impact_speed_mps);
double hertz_peak_force_n(double m_eff_kg, double r_eff_m, double e_star_pa, double impact_speed_mps);

// The contacts of the smallest particle that bound the step: with one of its own size, and with
// the sharpest wall feature it can meet (wall_r_eff_m: its radius with a wire's or a bead's).
struct SmallestContacts {
  double radius_m = 0;
  double mass_kg = 0;
  double wall_r_eff_m = 0;
  double particle_e_star_pa = 0, particle_alpha = 0;
  double wall_e_star_pa = 0, wall_alpha = 0;
};
struct CriticalTimeStep {
  double hertz_contact_s = 0;  // the shorter Hertz contact duration (pair, wall)
  double dashpot_s = 0;        // the shorter dashpot step (pair, wall)
  double critical_s = 0;       // min(kRayleighFraction rayleigh_s, hertz_contact_s / kStepsPerContact, dashpot_s)
};
// The one formula of the critical step: the pair contact is two smallest particles (m/2, r/2).
CriticalTimeStep critical_time_step(double rayleigh_s, const SmallestContacts& c, double impact_speed_mps);

// The largest round dt (1, 1.2, 1.5, 2, 2.5, 3, 4, 5, 6 or 8 times a power of ten) at or below
// x_s: at least 0.75 of it (1-2-5 alone could lose 2.5x, i.e. 2.5x the run time).
double round_time_step_at_or_below(double x_s);

// The round dt at or below half the critical step: the safe fixed dt that refusals suggest.
// (time.dt_s = "auto" measures its dt instead: resolved_step.hpp.)
double auto_time_step_s(double critical_s);

}  // namespace sievelab
