// time.dt_s = "auto" (core/contact/resolved_step.hpp): the pick meets the tolerances it claims,
// measured here independently (more phases, a finer reference, the exact restitution of the
// contact ODE), follows the material and the damping, stays under the stability cap, and a
// scene no candidate resolves is refused naming the key.
#include "core/contact/resolved_step.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/contact/restitution.hpp"
#include "core/contact/time_step.hpp"
#include "core/sim/simulation.hpp"
#include "test_scenes.hpp"

namespace sievelab {
namespace {

// Two explicit spheres of the paper's sizes over the floor, falling at speed_mps.
Scene two_spheres(double youngs_pa, double restitution, double speed_mps) {
  Scene s = test::empty_scene();
  s.mesh.kind = MeshKind::floor;
  s.material.youngs_modulus_pa = s.wall.youngs_modulus_pa = youngs_pa;
  s.contact.restitution_particle = s.contact.restitution_wall = restitution;
  s.particle.push_back(test::ball(-0.02, 0, 0.02, 0, 0, -speed_mps, 0.007));
  s.particle.push_back(test::ball(0.02, 0, 0.02, 0, 0, -speed_mps, 0.0105));
  s.time.dt_auto = true;
  return s;
}

ContactLaw law_of(const Scene& s, bool wall) {
  const MaterialSection& a = s.material;
  ContactLaw law;
  const double e2 = wall ? s.wall.youngs_modulus_pa : a.youngs_modulus_pa;
  const double nu2 = wall ? s.wall.poisson_ratio : a.poisson_ratio;
  law.e_star_pa = effective_youngs_modulus(a.youngs_modulus_pa, a.poisson_ratio, e2, nu2, false);
  law.g_star_pa = effective_shear_modulus(a.youngs_modulus_pa, a.poisson_ratio, e2, nu2, false);
  const double e = wall ? s.contact.restitution_wall : s.contact.restitution_particle;
  law.alpha = e < 1 ? alpha_of_restitution(e) : 0.0;
  law.friction = wall ? s.contact.friction_wall : s.contact.friction_particle;
  return law;
}

struct Errors {
  double restitution = 0, duration = 0, tangential = 0;
};

// The worst errors at dt over thirteen phases (the rule samples eight), against the exact restitution (restitution.hpp)
// and the same impact at t_Hertz / 8000 (eight times finer than the rule's reference).
Errors measured(const ImpactKind& k, double dt_s) {
  const double t_hertz = hertz_contact_duration_s(k.m_eff_kg, k.r_eff_m, k.law.e_star_pa, k.normal_speed_mps);
  const ImpactMeasure ref = integrate_impact(k, t_hertz / 8000, 0.5, 100000000);
  EXPECT_TRUE(ref.separated);
  const double e_exact = restitution_of_alpha(k.law.alpha);
  Errors e;
  for (int i = 0; i < 13; ++i) {
    const ImpactMeasure m = integrate_impact(k, dt_s, i / 13.0, 1000000);
    EXPECT_TRUE(m.separated);
    e.restitution = std::max(e.restitution, std::abs(m.restitution - e_exact));
    e.duration = std::max(e.duration, std::abs(m.duration_s / ref.duration_s - 1));
    e.tangential = std::max(e.tangential, std::abs(m.tangential - ref.tangential));
  }
  return e;
}

// Every kind of contact of two_spheres at its impact speed: the three pairs and each sphere
// on the floor, as the scene's own numbers give them.
void expect_within_tolerance(const Scene& s, const TimeStepReport& ts) {
  const double v = ts.impact_speed_mps;
  const double rho = s.material.density_kgpm3;
  const double r[2] = {0.0035, 0.00525};
  const double m[2] = {rho * 4.0 / 3.0 * M_PI * std::pow(r[0], 3), rho * 4.0 / 3.0 * M_PI * std::pow(r[1], 3)};
  std::vector<ImpactKind> kinds;
  for (int a = 0; a < 2; ++a) {
    for (int b = a; b < 2; ++b)
      kinds.push_back({law_of(s, false), r[a] * r[b] / (r[a] + r[b]), m[a] * m[b] / (m[a] + m[b]), v, v});
    kinds.push_back({law_of(s, true), r[a], m[a], v, v});
  }
  for (const ImpactKind& k : kinds) {
    const Errors e = measured(k, ts.dt_s);
    EXPECT_LE(e.restitution, kRestitutionTolerance) << "R* " << k.r_eff_m << " dt " << ts.dt_s;
    EXPECT_LE(e.duration, kDurationTolerance) << "R* " << k.r_eff_m << " dt " << ts.dt_s;
    EXPECT_LE(e.tangential, kTangentialTolerance) << "R* " << k.r_eff_m << " dt " << ts.dt_s;
  }
}

TimeStepReport pick(const Scene& s) { return Simulation(s, SimulationOptions{1, false}).time_step(); }

TEST(AutoTimeStep, MeetsItsTolerancesOnThePapersGlass) {
  const Scene s = two_spheres(6.68e7, 0.9, 1.5);
  const TimeStepReport ts = pick(s);
  expect_within_tolerance(s, ts);
  EXPECT_LE(ts.auto_step.restitution_error, kRestitutionTolerance);
  EXPECT_LE(ts.auto_step.duration_error, kDurationTolerance);
  EXPECT_FALSE(ts.auto_step.binding.empty());
}

TEST(AutoTimeStep, MeetsItsTolerancesOnRealGlass) {
  const Scene s = two_spheres(6.3e10, 0.9, 1.5);
  expect_within_tolerance(s, pick(s));
}

// e = 0.01: the dashpot dominates; an explicit step at t_Hertz / 20 returns e = 0.08
// (time_step.hpp). The pick resolves it, at a smaller dt than the lightly damped contact's.
TEST(AutoTimeStep, ResolvesAStronglyDampedContact) {
  const Scene damped = two_spheres(6.68e7, 0.01, 1.5);
  const TimeStepReport ts = pick(damped);
  expect_within_tolerance(damped, ts);
  EXPECT_LT(ts.dt_s, pick(two_spheres(6.68e7, 0.9, 1.5)).dt_s);
  EXPECT_NE(ts.auto_step.binding.find("at "), std::string::npos) << ts.auto_step.binding;  // a measured criterion
}

// Hertz: t_c ~ E^(-2/5): 6.3e10 / 6.68e7 = 943 times stiffer, 15.5 times shorter contacts.
TEST(AutoTimeStep, AStifferMaterialPicksASmallerStep) {
  const double soft = pick(two_spheres(6.68e7, 0.9, 1.5)).dt_s;
  const double stiff = pick(two_spheres(6.3e10, 0.9, 1.5)).dt_s;
  EXPECT_LT(stiff, soft / 8);
}

TEST(AutoTimeStep, NeverAboveTheStabilityCap) {
  for (double e_pa : {3e7, 6.68e7, 6.3e10})  // softer is refused at 5 m/s (overlap guard)
    for (double rest : {0.01, 0.5, 0.9, 1.0})
      for (double v : {0.2, 1.5, 5.0}) {
        const TimeStepReport ts = pick(two_spheres(e_pa, rest, v));
        EXPECT_LE(ts.dt_s, kRayleighFraction * ts.rayleigh_s) << e_pa << " Pa, e " << rest << ", " << v << " m/s";
        EXPECT_GT(ts.dt_s, 0);
      }
}

// e = 1e-5: the dashpot stops the contact so hard that even 1000 steps per Hertz contact
// leave its duration beyond the tolerance: refused before the first step, naming the key.
TEST(AutoTimeStep, RefusesImpactsNoCandidateResolves) {
  try {
    pick(two_spheres(6.68e7, 1e-5, 1.5));
    FAIL() << "a contact of e = 1e-5 was run with an unresolved dt";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.key().rfind("contact.restitution_", 0), 0u) << e.key();
    const std::string what = e.what();
    EXPECT_NE(what.find("\"auto\""), std::string::npos) << what;
    EXPECT_NE(what.find("set time.dt_s to a number"), std::string::npos) << what;
  }
}

// The probe is the step's scheme: it converges to Hertz's duration (Johnson eq. 11.24) and to
// the exact restitution of the Tsuji contact.
TEST(ImpactProbe, ConvergesToHertzAndToTheContactsRestitution) {
  const Scene s = two_spheres(6.68e7, 1.0, 1.0);
  ImpactKind k{law_of(s, false), 0.00175, 0.5 * 2550 * 4.0 / 3.0 * M_PI * std::pow(0.0035, 3), 1.0, 0.0};
  const double t_hertz = hertz_contact_duration_s(k.m_eff_kg, k.r_eff_m, k.law.e_star_pa, 1.0);
  const ImpactMeasure elastic = integrate_impact(k, t_hertz / 4000, 0.5, 100000);
  ASSERT_TRUE(elastic.separated);
  EXPECT_NEAR(elastic.duration_s / t_hertz, 1.0, 2e-3);  // 2.9432 is Johnson's constant to 4 digits
  EXPECT_NEAR(elastic.restitution, 1.0, 1e-5);
  EXPECT_NEAR(elastic.energy_residual, 0.0, 1e-5);
  k.law.alpha = alpha_of_restitution(0.3);
  const ImpactMeasure damped = integrate_impact(k, t_hertz / 4000, 0.5, 100000);
  ASSERT_TRUE(damped.separated);
  EXPECT_NEAR(damped.restitution, 0.3, 1e-3);
  EXPECT_NEAR(damped.energy_residual, 0.0, 1e-4);
}

}  // namespace
}  // namespace sievelab
