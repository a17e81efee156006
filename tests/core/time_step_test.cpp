#include "core/contact/time_step.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/sim/simulation.hpp"
#include "test_scenes.hpp"

namespace sievelab {
namespace {

// Rayleigh step by hand for the paper's small glass sphere (r = 3.5 mm, rho = 2550,
// E = 6.68e7, nu = 0.3): G = E/2.6 = 2.5692e7 Pa, sqrt(rho/G) = 9.9626e-3 s/m,
// T_R = pi 3.5e-3 9.9626e-3 / (0.1631 0.3 + 0.8766) = 1.18358e-4 s.
TEST(RayleighStep, MatchesTheFormulaByHand) {
  EXPECT_NEAR(rayleigh_time_step_s(3.5e-3, 2550, 6.68e7, 0.3), 1.18358e-4, 1e-9);
  // it scales as r and as E^(-1/2)
  EXPECT_NEAR(rayleigh_time_step_s(7e-3, 2550, 6.68e7, 0.3) / rayleigh_time_step_s(3.5e-3, 2550, 6.68e7, 0.3), 2.0, 1e-12);
  EXPECT_NEAR(rayleigh_time_step_s(3.5e-3, 2550, 4 * 6.68e7, 0.3) / rayleigh_time_step_s(3.5e-3, 2550, 6.68e7, 0.3), 0.5, 1e-12);
}

TEST(HertzDuration, JohnsonConstant) {
  // 2.868 (m^2 / (R E^2 v))^(1/5), Johnson eq. 11.24, same thing written with K
  const double m = 1e-3, r = 2e-3, e = 5e7, v = 0.7;
  EXPECT_NEAR(hertz_contact_duration_s(m, r, e, v) / (2.8682 * std::pow(m * m / (r * e * e * v), 0.2)), 1.0, 1e-3);
}

TEST(AutoStep, NiceAndSafe) {
  for (double crit : {1.7e-5, 3.3e-6, 9.9e-7}) {
    const double dt = auto_time_step_s(crit);
    EXPECT_LE(dt, 0.5 * crit);
    EXPECT_GE(dt, 0.2 * crit);  // not needlessly small: 1-2-5 steps lose at most 2.5x
  }
}

Scene drop_scene(double dt_s) {
  Scene s = test::empty_scene();
  s.gravity.g_mps2 = 9.81;
  s.mesh.kind = MeshKind::floor;
  s.particle.push_back(test::ball(0, 0, 0.05, 0, 0, -1, 0.007));
  s.time.dt_s = dt_s;
  return s;
}

TEST(CriticalStep, RefusedAboveUnlessAllowed) {
  const double critical = Simulation(drop_scene(1e-7), {}).time_step().critical_s;
  ASSERT_GT(critical, 0);
  try {
    Simulation sim(drop_scene(3 * critical), {});
    FAIL() << "a dt of three critical steps ran";
  } catch (const StabilityError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("critical time step"), std::string::npos) << what;
    EXPECT_NE(what.find("safe choice is time.dt_s"), std::string::npos) << what;
    EXPECT_EQ(e.step(), 0u);
  }
  // allowed, it runs, and says so
  Simulation sim(drop_scene(3 * critical), SimulationOptions{1, true});
  ASSERT_FALSE(sim.warnings().empty());
  EXPECT_NE(sim.warnings()[0].find("unstable"), std::string::npos);
}

TEST(CriticalStep, AutoPicksASafeStep) {
  Scene s = drop_scene(1);
  s.time.dt_auto = true;
  Simulation sim(s, {});
  EXPECT_TRUE(sim.time_step().dt_auto);
  EXPECT_LE(sim.time_step().dt_s, kRayleighFraction * sim.time_step().rayleigh_s);  // its cap (resolved_step.hpp)
  // stiff glass makes the step shorter: E up 1000x, Hertz time down by 1000^(2/5) ~ 16x
  Scene stiff = s;
  stiff.material.youngs_modulus_pa = stiff.wall.youngs_modulus_pa = 6.68e10;
  EXPECT_LT(Simulation(stiff, {}).time_step().critical_s, sim.time_step().critical_s / 10);
}

}  // namespace
}  // namespace sievelab
