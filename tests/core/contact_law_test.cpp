// Single contacts against Hertz theory (Johnson, Contact Mechanics 1985, §11.4):
// contact duration t_c = 2.9432 (5 m*/(4K))^(2/5) v^(-1/5), peak overlap (5 m* v^2/(4K))^(2/5),
// peak force K d_max^(3/2), K = 4/3 E* sqrt(R*). Tolerance 1%: with dt = t_c/2000 the
// discretisation error of duration and peaks is ~ dt / t_c = 5e-4, well inside it.
#include <gtest/gtest.h>

#include <cmath>

#include "core/contact/time_step.hpp"
#include "core/sim/simulation.hpp"
#include "core/sim/world.hpp"
#include "test_scenes.hpp"

namespace sievelab {
namespace {

struct ImpactResult {
  double duration_s = 0, peak_overlap_m = 0, peak_force_n = 0, v_in = 0, v_out = 0;
  double ke_in = 0, ke_out = 0;
};

double kinetic(const Particles& p) {
  double e = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    e += 0.5 * p.mass[i] * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i]) +
         0.5 / p.inv_inertia[i] * (p.wx[i] * p.wx[i] + p.wy[i] * p.wy[i] + p.wz[i] * p.wz[i]);
  return e;
}

// Two equal spheres head-on along x (pair = true), or one sphere onto the floor plane z = 0.
ImpactResult impact(bool pair, double e, double v, double d, double dt_s, double wall_e_pa = 6.68e7) {
  Scene s = test::empty_scene();
  s.contact.restitution_particle = e;
  s.contact.restitution_wall = e;
  s.wall.youngs_modulus_pa = wall_e_pa;
  s.time.dt_s = dt_s;
  const double gap = 1e-6;
  if (pair) {
    s.particle.push_back(test::ball(-0.5 * d - gap, 0, 0.1, 0.5 * v, 0, 0, d));
    s.particle.push_back(test::ball(0.5 * d + gap, 0, 0.1, -0.5 * v, 0, 0, d));
  } else {
    s.particle.push_back(test::ball(0, 0, 0.5 * d + gap, 0, 0, -v, d));
    s.plane.push_back(PlaneWall{});
  }
  Simulation sim(s, SimulationOptions{1, true});
  const Particles& p = sim.world().state.particles;
  ImpactResult r;
  r.ke_in = kinetic(p);
  r.v_in = v;
  long in_contact = 0;
  bool touched = false;
  for (int k = 0; k < 10000000; ++k) {
    sim.step();
    double overlap, force;
    if (pair) {
      const double dist = std::abs(p.x[1] - p.x[0]);
      overlap = d - dist;
      force = std::abs(p.fx[0]);
    } else {
      overlap = 0.5 * d - p.z[0];
      force = std::abs(p.fz[0]);
    }
    if (overlap > 0) {
      ++in_contact;
      touched = true;
      r.peak_overlap_m = std::max(r.peak_overlap_m, overlap);
      r.peak_force_n = std::max(r.peak_force_n, force);
    } else if (touched) {
      break;
    }
  }
  r.duration_s = in_contact * dt_s;
  r.v_out = pair ? std::abs(p.vx[1] - p.vx[0]) : std::abs(p.vz[0]);
  r.ke_out = kinetic(p);
  return r;
}

constexpr double kE = 6.68e7, kNu = 0.3, kRho = 2550, kD = 0.01, kV = 1.0;

double mass(double d) { return kRho * M_PI / 6 * d * d * d; }

TEST(HertzImpact, TwoSpheresHeadOnMatchTheory) {
  const double e_star = kE / (2 * (1 - kNu * kNu));
  const double m_eff = 0.5 * mass(kD), r_eff = 0.25 * kD;
  const double tc = hertz_contact_duration_s(m_eff, r_eff, e_star, kV);
  const ImpactResult r = impact(true, 1.0, kV, kD, tc / 2000);
  EXPECT_NEAR(r.duration_s / tc, 1.0, 0.01);
  EXPECT_NEAR(r.peak_overlap_m / hertz_peak_overlap_m(m_eff, r_eff, e_star, kV), 1.0, 0.01);
  EXPECT_NEAR(r.peak_force_n / hertz_peak_force_n(m_eff, r_eff, e_star, kV), 1.0, 0.01);
}

TEST(HertzImpact, SphereOnWallMatchesTheory) {
  const double e_star = 1.0 / (2 * (1 - kNu * kNu) / kE);  // same material on both sides
  const double m_eff = mass(kD), r_eff = 0.5 * kD;
  const double tc = hertz_contact_duration_s(m_eff, r_eff, e_star, kV);
  const ImpactResult r = impact(false, 1.0, kV, kD, tc / 2000);
  EXPECT_NEAR(r.duration_s / tc, 1.0, 0.01);
  EXPECT_NEAR(r.peak_overlap_m / hertz_peak_overlap_m(m_eff, r_eff, e_star, kV), 1.0, 0.01);
  EXPECT_NEAR(r.peak_force_n / hertz_peak_force_n(m_eff, r_eff, e_star, kV), 1.0, 0.01);
}

// Velocity Verlet's energy error through a contact is O((dt/t_c)^2) ~ 2.5e-7 at 2000 steps per
// contact: the 1e-6 asked for is met with a margin of four.
TEST(HertzImpact, ElasticCollisionConservesKineticEnergy) {
  const double e_star = kE / (2 * (1 - kNu * kNu));
  const double tc = hertz_contact_duration_s(0.5 * mass(kD), 0.25 * kD, e_star, kV);
  const ImpactResult r = impact(true, 1.0, kV, kD, tc / 2000);
  EXPECT_NEAR(r.ke_out / r.ke_in, 1.0, 1e-6);
}

class Restitution : public ::testing::TestWithParam<std::tuple<bool, double>> {};

// The damping is derived so that the requested e comes out exactly for the continuous
// contact; at 2000 steps per contact the measured e is within 1% (asked: 1%).
TEST_P(Restitution, RecoveredWithinOnePercent) {
  const auto [pair, e] = GetParam();
  const double e_star = kE / (2 * (1 - kNu * kNu));
  const double tc = hertz_contact_duration_s(0.5 * mass(kD), 0.25 * kD, e_star, kV);
  const ImpactResult r = impact(pair, e, kV, kD, tc / 2000);
  EXPECT_NEAR(r.v_out / r.v_in, e, 0.01 * e) << (pair ? "particle-particle" : "particle-wall");
}

INSTANTIATE_TEST_SUITE_P(ParticleAndWall, Restitution,
                         ::testing::Combine(::testing::Bool(), ::testing::Values(0.1, 0.5, 0.9)));

// Hertz with Tsuji damping gives a speed-independent e: at 0.1 and 3 m/s alike.
TEST(RestitutionSpeed, IndependentOfImpactSpeed) {
  for (double v : {0.1, 3.0}) {
    const double e_star = kE / (2 * (1 - kNu * kNu));
    const double tc = hertz_contact_duration_s(0.5 * mass(kD), 0.25 * kD, e_star, v);
    const ImpactResult r = impact(true, 0.5, v, kD, tc / 2000);
    EXPECT_NEAR(r.v_out / r.v_in, 0.5, 0.005) << "v = " << v;
  }
}

}  // namespace
}  // namespace sievelab
