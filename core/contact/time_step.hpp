// The critical time step of a Hertzian DEM scene.
//
// Rayleigh step (Li, Xu & Thornton, Powder Technol. 160 (2005) 219; as used by LIGGGHTS'
// check/timestep/gran): the time a Rayleigh surface wave takes to cross the smallest particle,
//   T_R = pi r sqrt(rho / G) / (0.1631 nu + 0.8766),  G = E / (2 (1 + nu)).
// Hertz contact duration of an elastic impact at speed v (Johnson, Contact Mechanics 1985, eq. 11.24):
//   t_c = 2.868 (m*^2 / (R* E*^2 v))^(1/5).
// The step is called safe when dt <= critical = min(kRayleighFraction T_R, t_c / kStepsPerContact):
// the first keeps the explicit scheme inside the stability region of the stiffest contact, the
// second resolves the shortest impact with enough steps for the restitution to come out right.
#pragma once

namespace sievelab {

inline constexpr double kRayleighFraction = 0.2;
inline constexpr double kStepsPerContact = 20.0;

double rayleigh_time_step_s(double radius_m, double density_kgpm3, double youngs_modulus_pa,
                            double poisson_ratio);

double hertz_contact_duration_s(double m_eff_kg, double r_eff_m, double e_star_pa,
                                double impact_speed_mps);

// Peak overlap and peak force of the same elastic impact (Johnson eq. 11.22).
double hertz_peak_overlap_m(double m_eff_kg, double r_eff_m, double e_star_pa, double impact_speed_mps);
double hertz_peak_force_n(double m_eff_kg, double r_eff_m, double e_star_pa, double impact_speed_mps);

// A "nice" dt (1, 2 or 5 times a power of ten) at or below half the critical step.
double auto_time_step_s(double critical_s);

}  // namespace sievelab
