// The energy ledger (core/sim/energy.hpp, the bookkeeping in core/contact/contact_law.hpp):
// single contacts whose energy is known in closed form, and whole runs whose residual must
// shrink with dt.
#include "core/sim/energy.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/contact/contact_law.hpp"
#include "core/contact/restitution.hpp"
#include "core/sim/world.hpp"
#include "test_scenes.hpp"

namespace sievelab {
namespace {

ContactLaw glass_law(double restitution, double friction) {
  ContactLaw law;
  law.e_star_pa = effective_youngs_modulus(6.68e7, 0.3, 6.68e7, 0.3, false);
  law.g_star_pa = effective_shear_modulus(6.68e7, 0.3, 6.68e7, 0.3, false);
  law.alpha = alpha_of_restitution(restitution);
  law.friction = friction;
  return law;
}

constexpr double kOverlap = 2e-5, kReff = 2.5e-3, kMeff = 2e-4, kDt = 1e-6;
const Vec3 kNormal(0, 0, 1);

// A tangential spring that sticks, at constant overlap and without damping, is conservative:
// carried out and back to xi = 0 it has lost nothing. Booking -F_t . vt dt against the change of
// 1/2 kt xi^2 instead would have counted 1/2 kt |dxi|^2 per step, 1/2 kt (v dt)^2 N ~ 3e-13 J here
// against a peak spring energy of ~2e-10 J; the bound 1e-16 J is rounding.
TEST(ContactEnergy, StickingSpringLosesNothingOverACycle) {
  const ContactLaw law = glass_law(1.0, 10.0);
  ASSERT_EQ(law.alpha, 0.0);
  Vec3 xi(0, 0, 0);
  double dissipated = 0, peak_elastic_t = 0;
  const int n = 2000;  // one period of vt = v0 sin(2 pi k / n): xi goes out and back to 0
  for (int k = 0; k < n; ++k) {
    const Vec3 v_rel(1e-3 * std::sin(2 * M_PI * (k + 0.5) / n), 0, 0);
    const ContactForce c = hertz_mindlin(law, kOverlap, kReff, kMeff, kNormal, v_rel, xi, kDt);
    ASSERT_LT(c.tangential.norm(), law.friction * c.force.z()) << "must stick";
    dissipated += c.dissipated_j;
    peak_elastic_t = std::max(peak_elastic_t, c.elastic_j - 0.4 * c.force.z() * kOverlap);
  }
  EXPECT_LT(xi.norm(), 1e-15);
  EXPECT_GT(peak_elastic_t, 1e-11);
  EXPECT_NEAR(dissipated, 0.0, 1e-16);
}

// Sliding at constant speed: friction takes mu F_n per metre slid; what the spring holds at the
// end (1/2 kt xi^2 with kt xi = mu F_n) is what is missing from the work done. Exact up to
// rounding (1e-12 relative).
TEST(ContactEnergy, SlidingDissipatesFrictionWork) {
  const ContactLaw law = glass_law(1.0, 0.5);
  Vec3 xi(0, 0, 0);
  const double v = 0.05;
  const int n = 4000;
  double dissipated = 0, work_on_contact = 0;
  ContactForce c;
  for (int k = 0; k < n; ++k) {
    c = hertz_mindlin(law, kOverlap, kReff, kMeff, kNormal, Vec3(v, 0, 0), xi, kDt);
    dissipated += c.dissipated_j;
    work_on_contact += -c.tangential.x() * v * kDt;  // the motion works against F_t
  }
  const double fn = c.force.z();
  ASSERT_NEAR(-c.tangential.x(), law.friction * fn, 1e-12 * fn) << "must slide at the end";
  const double kt = 8 * law.g_star_pa * std::sqrt(kReff * kOverlap);
  const double spring_j = 0.5 * kt * xi.squaredNorm();
  EXPECT_NEAR(spring_j, 0.5 * std::pow(law.friction * fn, 2) / kt, 1e-12 * spring_j);
  // work_on_contact takes each step's force at its end; the trapezoid takes the mean of its two
  // ends, which sums to the same less half a step of the last force
  EXPECT_NEAR(dissipated + spring_j + 0.5 * law.friction * fn * v * kDt, work_on_contact, 1e-9 * work_on_contact);
  EXPECT_GT(dissipated, 0.9 * law.friction * fn * v * n * kDt);
}

// A sphere dropped through gravity onto a floor and bouncing (e = 0.5, mu = 0.5, spinning so
// that it slides and then rolls): the ledger closes, and its residual is second order in dt.
// Measured: 7e-5 of the energy put through at dt = 4e-6 s (t_c / 150), 6e-6 at 1e-6 s; the
// first-order bookkeeping (dashpot power at the half-step velocity) gave 3.8e-3 and 1e-3.
double drop_residual(double dt_s) {
  Scene s = test::empty_scene();
  s.gravity.g_mps2 = 9.81;
  s.mesh.kind = MeshKind::floor;
  s.contact.restitution_wall = 0.5;
  s.time.dt_s = dt_s;
  ExplicitParticle p = test::ball(0, 0, 0.01, 0.2, 0, -0.5, 0.01);
  p.angular_velocity_rps = {0, 80, 0};
  s.particle.push_back(p);
  Simulation sim(s, SimulationOptions{1, false});
  sim.run_until(0.15);  // three bounces, then sliding into rolling
  const EnergyBalance b = energy_balance(sim.energy());
  EXPECT_GT(sim.energy().dissipated_j, 0.5 * b.reference_j) << "most of the energy must have gone";
  return b.relative;
}

TEST(Ledger, DropClosesAndConvergesWithDt) {
  const double coarse = drop_residual(4e-6), fine = drop_residual(1e-6);
  EXPECT_LT(std::abs(coarse), 3e-4);
  // dt / 4: second order gives / 16, first order / 4; ask for better than / 6
  EXPECT_LT(std::abs(fine), std::abs(coarse) / 6.0) << coarse << " -> " << fine;
}

// A settled bed: at t = 0 the shutter opens. E0 must not hold the elastic energy of the shutter
// contacts (they are gone) nor the first half kick the shutter's push: else the first step shows
// a residual of about that energy. Bound: 10% of it.
TEST(Ledger, ShutterOpeningIsNotAnEnergyJump) {
  Scene s;
  s.column.diameter_m = 0.04;
  s.particles.small_count = 8;
  s.particles.large_count = 8;
  Simulation sim(s, SimulationOptions{1, false});
  sim.settle();
  const World& w = sim.world();
  const Particles& p = w.state.particles;
  double shutter_j = 0;  // what the contacts with the (now open) shutter held
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double overlap = w.model.shutter_z_m + p.radius[i] - p.z[i];
    if (overlap > 0)
      shutter_j += 0.4 * (4.0 / 3.0) * w.model.wall_law.e_star_pa * std::sqrt(p.radius[i]) * std::pow(overlap, 2.5);
  }
  ASSERT_GT(shutter_j, 0) << "the bed must rest on the shutter";
  sim.step();
  // 3.5% with the shutter gone from E0 and the first kick, 105% with it
  EXPECT_LT(std::abs(sim.energy().residual_j()), 0.1 * shutter_j);
}

TEST(EnergyBalance, ReferenceIsWhatWasPutThrough) {
  EnergyLedger driven;  // a vibrated bed: the mesh's work
  driven.work_in_j = 1.0;
  driven.dissipated_j = 0.9;
  driven.kinetic_j = 0.05;
  driven.initial_j = 0.0;
  driven.potential_j = 0.045;  // residual -0.005
  EnergyBalance b = energy_balance(driven);
  EXPECT_DOUBLE_EQ(b.reference_j, 1.0);
  EXPECT_NEAR(b.relative, -0.005, 1e-12);
  EXPECT_FALSE(b.warning);
  EXPECT_EQ(b.message.find("threshold"), std::string::npos);

  EnergyLedger falling;  // no mesh work: what gravity released shows up as dissipated + kinetic
  falling.dissipated_j = 0.3;
  falling.kinetic_j = 0.1;
  falling.initial_j = 1.0;
  falling.potential_j = 0.63;  // residual 0.03
  b = energy_balance(falling);
  EXPECT_DOUBLE_EQ(b.reference_j, 0.4);
  EXPECT_NEAR(b.relative, 0.075, 1e-12);
  EXPECT_TRUE(b.warning);
  EXPECT_NE(b.message.find("threshold"), std::string::npos) << b.message;
  EXPECT_NE(b.message.find("time.dt_s"), std::string::npos) << b.message;

  EnergyLedger blown;
  blown.kinetic_j = NAN;
  EXPECT_TRUE(energy_balance(blown).warning);
}

}  // namespace
}  // namespace sievelab
