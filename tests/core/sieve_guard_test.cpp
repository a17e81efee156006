// The energy ledger and its guard in the simplest sieve-like scenes: one sphere bouncing on a
// floor or on a vibrating woven mesh. Regression tests of two defects found with them (both
// fixed in core since):
//
// 1. check_energy counted the mesh's work on the particles, work_in, with its sign in the
//    energy "that flowed". A sphere that lands while the mesh moves down gives energy to the
//    mesh (work_in < 0); once that exceeded the bed's other energies (here at t = 0.02 s:
//    work_in = -1.1e-4 J against a bed scale of 8e-5 J) the scale went negative and a residual
//    of 2.9e-7 J (0.2 % of the energy that moved) stopped the run as "energy grew with no
//    source" (fixed in d3659c9: |work_in|).
// 2. With friction the ledger did not close as dt -> 0: an oblique bounce on a still floor
//    (mu = 0.5, e = 0.9) left +5.7 %, +3.5 %, +3.0 % of the dissipated energy at dt = 1e-5,
//    2.5e-6, 6.25e-7 s, while the frictionless bounce closed to 0.16 %, 0.04 %, 0.01 %: the
//    Mindlin stiffness k_t ~ sqrt(delta) changes under a kept history and the energy
//    1/2 (k_t,new - k_t,old) |xi|^2 was not booked (fixed in dfc7057: trapezoid rule with the
//    stiffening booked).
#include <gtest/gtest.h>

#include <cmath>

#include "sieve_scenes.hpp"

namespace sievelab {
namespace {

TEST(SieveGuard, SphereLandingOnAVibratingWovenMeshIsNotStopped) {
  Scene s = test::still_mesh(MeshKind::woven);
  s.vibration.frequency_hz = 28;  // the paper's default vibration (Table 1, Fig. 10)
  s.vibration.amplitude_m = 1.5e-3;
  const MeshGeometry g = test::geometry_of(s);
  const double d = 10.5e-3;
  // over x-wire 0 (y = P/2), 5 mm above the mesh top, falling at 0.3 m/s
  s.particle.push_back(test::ball(1e-3, 0.5 * g.pitch_m, g.top_z_m + 0.5 * d + 5e-3, 0, 0, -0.3, d));
  Simulation sim(s, SimulationOptions{1, false});
  EXPECT_NO_THROW(sim.run_until(0.5));
}

// A sphere placed below the mesh is sieved at once and carries its energy away: kinetic plus
// potential relative to z = 0, negative below the mesh. That carried energy is booked with the
// kinetic term; counted with its sign in the guard's "energy that flowed" it made the scale
// negative, and the first check (step 1000) stopped the run as "energy grew with no source"
// although nothing but the removal had happened. Every term of the scale counts by its size.
TEST(SieveGuard, ASphereSievedBelowTheMeshIsNotAFalseStop) {
  Scene s = test::still_mesh(MeshKind::woven);
  const MeshGeometry g = test::geometry_of(s);
  s.particle.push_back(test::ball(0, 0, g.bottom_z_m - 0.05, 0, 0, 0, 10.5e-3));
  Simulation sim(s, SimulationOptions{1, false});
  EXPECT_NO_THROW(sim.run_until(0.03));  // three checks of the energy guard
  EXPECT_EQ(sim.particle_count(), 0);
  EXPECT_LT(sim.energy().kinetic_j, 0) << "the energy carried away (booked as kinetic) is negative here";
}

// A 10.5 mm sphere dropped from 5 mm at 0.3 m/s down (and vx across), on the still floor, for
// 0.5 s at dt = 2.5e-6 s: several bounces, then rolling. The residual (now - initial) - work
// + dissipated must be below 0.5 % of the dissipated energy: the frictionless bounce closes to
// 0.04 % at this dt, and friction adds no error of its own to an exact bookkeeping.
double ledger_error(double friction, double vx_mps) {
  Scene s = test::still_mesh(MeshKind::floor);
  s.contact.friction_wall = friction;
  s.time.dt_s = 2.5e-6;
  s.particle.push_back(test::ball(0, 0, 5.25e-3 + 5e-3, vx_mps, 0, -0.3, 10.5e-3));
  Simulation sim(s, SimulationOptions{1, false});
  sim.run_until(0.5);
  const EnergyLedger l = sim.energy();
  EXPECT_GT(l.dissipated_j, 1e-4) << "the bounces should dissipate most of the 1.5e-4 J";
  return l.residual_j() / l.dissipated_j;
}

TEST(SieveGuard, FrictionlessBounceLedgerCloses) { EXPECT_LT(std::abs(ledger_error(0.0, 0.0)), 0.005); }

TEST(SieveGuard, ObliqueBounceWithFrictionLedgerCloses) { EXPECT_LT(std::abs(ledger_error(0.5, 0.3)), 0.005); }

}  // namespace
}  // namespace sievelab
