// The energy ledger: what the particles hold (kinetic, potential, elastic in their contacts),
// what the moving walls and mesh put in, what damping and friction took out, and what sieved
// particles carried away. Exact bookkeeping makes the residual a measure of integration error.
//
// How each term is kept (so that the residual converges with dt; see README "Choosing dt"):
//   kinetic, potential   from the state at the end of the step (full-step velocities);
//   elastic              Hertz potential 2/5 K delta^(5/2) + Mindlin spring 1/2 kt xi^2, exact;
//   work in              F . v_wall dt with the force and wall velocity at the end of the step;
//   dissipated           per contact (core/contact/contact_law.hpp): dashpots by their power at
//                        the end-of-step velocity, the tangential spring by the trapezoid rule
//                        (exact in stick at constant kt), its stiffening with the overlap booked.
// What remains is second order in dt: the Hertz spring's quadrature, the other contacts' part
// of the end-of-step velocity; plus, while contacts are loaded at the moment of reading, a
// bounded first-order term (half a step of their power) that does not accumulate.
#pragma once
#include <cstddef>
#include <string>

#include "core/sim/simulation.hpp"

namespace sievelab {

class World;

double particle_energy_j(const World& w, std::size_t i);  // kinetic + potential of one particle
EnergyLedger energy_ledger(const World& w);
// t = 0: zero the tallies and note E0. The forces are evaluated again first (with the contact
// histories kept as they are), so that a shutter opened at t = 0 is neither in E0 (its contacts'
// elastic energy) nor in the first half kick (its push).
void reset_energy_ledger(World& w);

// Guard: energy that grew with no source. Trips (StabilityError) when the residual exceeds
// kEnergyGrowthLimit of the energy that has flowed through the system.
inline constexpr double kEnergyGrowthLimit = 0.5;
void check_energy(const World& w);

// What a finished run says about its energy balance.
//   reference: the energy the run has put through the particles, the larger of
//     work in                            (a driven bed: what the mesh and walls put in), and
//     dissipated + kinetic + elastic now (a falling, coasting or bouncing bed: what gravity
//                                         released and what they started with shows up here);
//   relative = residual / reference.
// A run whose |relative| passes kEnergyWarningFraction says so (a warning line and
// "energy_warning" in summary.json): at that size the integration itself puts in or takes out
// energy comparable to the effects one measures (the default scene at its dt keeps it near
// 1e-4; docs/choosing_dt.md for how it falls with dt).
inline constexpr double kEnergyWarningFraction = 0.02;
struct EnergyBalance {
  double residual_j = 0;
  double reference_j = 0;
  double relative = 0;       // residual / reference (0 when nothing has flowed)
  bool warning = false;      // |relative| > kEnergyWarningFraction
  std::string message;       // one line for the end of a run; names the threshold when it warns
};
EnergyBalance energy_balance(const EnergyLedger& ledger);  // reference uses |work in|

}  // namespace sievelab
