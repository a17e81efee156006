// Materials at the ends of their ranges: real glass (stiff), rubber-soft spheres, no and full
// damping, no and high friction.
#include <gtest/gtest.h>

#include "stability_case.hpp"

namespace sievelab::stability {
namespace {

constexpr double kDuration = 0.2;  // between five and six periods at 28 Hz; the bed lands within the first

// Real glass, E = 6.3e10 Pa: the contacts are 15x shorter, so the default dt is refused with
// the dt that resolves them; at that dt the bed runs (20 particles, 0.05 s: the lowest ones
// land on the mesh and are shaken for a period, 1.7e5 steps).
TEST(Material, StiffGlassRefusesTheCoarseStepAndRunsAtTheSuggestedOne) {
  Scene s = small_bed();
  s.particles.small_count = s.particles.large_count = 10;
  s.material.youngs_modulus_pa = s.wall.youngs_modulus_pa = 6.3e10;
  const Outcome coarse = run_case(s, 0.05);
  ASSERT_TRUE(coarse.refused);
  EXPECT_NE(coarse.refusal.find("critical time step"), std::string::npos) << coarse.refusal;
  ASSERT_TRUE(follow_advice(s, coarse.refusal)) << coarse.refusal;
  EXPECT_LT(s.time.dt_s, 1e-6);
  expect_stable(run_case(s, 0.05), 100000);
}

// E = 1e6 Pa: a particle meeting a wire at the scene's impact speed would sink past the
// overlap guard. Refused on the modulus, naming one that keeps it within; that one runs.
TEST(Material, SoftSpheresAreRefusedWithAModulusThatWorks) {
  Scene s = small_bed();
  s.material.youngs_modulus_pa = s.wall.youngs_modulus_pa = 1e6;
  const Outcome soft = run_case(s, kDuration);
  ASSERT_TRUE(soft.refused);
  EXPECT_EQ(soft.refused_key, "material.youngs_modulus_pa") << soft.refusal;
  EXPECT_NE(soft.refusal.find("overlap guard"), std::string::npos) << soft.refusal;
  ASSERT_TRUE(follow_advice(s, soft.refusal)) << soft.refusal;
  EXPECT_GT(s.material.youngs_modulus_pa, 1e6);
  EXPECT_GT(s.wall.youngs_modulus_pa, 1e6);
  expect_stable(run_case(s, kDuration), 5000);
}

class Restitution : public ::testing::TestWithParam<double> {};
// e = 0.01: the dashpot is at its strongest (alpha = 10.7); the default dt does not resolve it
// (at t_c/20 e comes out 0.079 and the ledger loses 100% of the impact energy), so it is refused
// naming the dashpot and a dt that does. e = 1: no damping, the bed keeps what the mesh gives it.
TEST_P(Restitution, RunsStablyOrIsRefusedForTheDashpot) {
  Scene s = small_bed();
  s.contact.restitution_particle = s.contact.restitution_wall = GetParam();
  Outcome o = run_case(s, kDuration);
  if (GetParam() < 0.1) {
    ASSERT_TRUE(o.refused) << o.describe();
    EXPECT_NE(o.refusal.find("dashpot step"), std::string::npos) << o.refusal;
    ASSERT_TRUE(follow_advice(s, o.refusal)) << o.refusal;
    o = run_case(s, kDuration);
  }
  expect_stable(o, 5000);
}
INSTANTIATE_TEST_SUITE_P(Extremes, Restitution, ::testing::Values(0.01, 1.0),
                         [](const ::testing::TestParamInfo<double>& info) { return info.param < 0.1 ? "e0_01" : "e1"; });

class Friction : public ::testing::TestWithParam<double> {};
TEST_P(Friction, RunsStably) {
  Scene s = small_bed();
  s.contact.friction_particle = s.contact.friction_wall = GetParam();
  expect_stable(run_case(s, kDuration), 5000);
}
INSTANTIATE_TEST_SUITE_P(Extremes, Friction, ::testing::Values(0.0, 1.0),
                         [](const ::testing::TestParamInfo<double>& info) { return info.param == 0 ? "mu0" : "mu1"; });

}  // namespace
}  // namespace sievelab::stability
