// Beds at the edges: particles exactly the aperture's size, no small particles at all, ten
// times the particles in a wider column, and particles placed overlapping.
#include <gtest/gtest.h>

#include <cmath>

#include "stability_case.hpp"

namespace sievelab::stability {
namespace {

// Large spheres of exactly w = 8.5 mm: the widest sphere a woven aperture passes (at zero
// overlap, touching its four wires). They wedge into the openings (four wire contacts at once)
// and some pass. The run must say so up front, stay stable, and count every one that passes.
TEST(Bed, ParticlesOfExactlyTheApertureSize) {
  Scene s = small_bed();
  s.particles.large_diameter_m = s.mesh.aperture_m;
  const Outcome o = run_case(s, 0.5);
  bool warned = false;
  for (const std::string& w : o.warnings) warned |= w.find("counted as leaked") != std::string::npos;
  EXPECT_TRUE(warned) << "the run must say that large particles of the aperture's size can pass";
  expect_stable(o, 20000, /*leaks_allowed=*/true);
}

// No small particles: the residue has no denominator; every output must still be a number.
TEST(Bed, NoSmallParticles) {
  Scene s = small_bed();
  s.particles.small_count = 0;
  s.particles.large_count = 60;
  const Outcome o = run_case(s, 0.15);
  expect_stable(o, 10000);
  EXPECT_EQ(o.particles_end, 60);
}

// The default scene's 844 particles ten times over, in a column sqrt(10) times wider (the
// same bed height): 8440 particles, 0.03 s (the bed lands on the mesh within it).
TEST(Bed, TenTimesTheParticlesInAWiderColumn) {
  Scene s;
  s.particles.small_count = 2810;
  s.particles.large_count = 5630;
  s.column.diameter_m = 0.2 * std::sqrt(10.0);
  s.particles.settle = false;
  const Outcome o = run_case(s, 0.03, false, /*threads=*/2);
  expect_stable(o, 2000);
  EXPECT_EQ(o.particles_start, 8440);
}

// Explicit particles: a column of five large spheres resting on the mesh; the top one is
// placed into the one below it.
Scene stack(double overlap_fraction_of_radius) {
  Scene s = small_bed();
  const double d = s.particles.large_diameter_m, r = 0.5 * d;
  for (int k = 0; k < 5; ++k) {
    ExplicitParticle p;
    p.diameter_m = d;
    p.position_m = {0.002, 0.001, 0.003 + r + k * (d + 1e-4)};
    s.particle.push_back(p);
  }
  s.particle[4].position_m[2] = s.particle[3].position_m[2] + d - overlap_fraction_of_radius * r;
  return s;
}

// Beyond the overlap guard (30% of the radius): refused, naming both particles and how far
// apart their centres must be.
TEST(Bed, DeepInitialOverlapIsRefusedNamingThePair) {
  const Outcome o = run_case(stack(0.3), 0.1);
  ASSERT_TRUE(o.refused);
  EXPECT_EQ(o.refused_key, "particle[3].position_m") << o.refusal;
  EXPECT_NE(o.refusal.find("[[particle]] 3 and [[particle]] 4"), std::string::npos) << o.refusal;
  EXPECT_NE(o.refusal.find("10.5 mm apart"), std::string::npos) << o.refusal;
}

// Within the guard (5%): the overlap springs the top sphere off at ~1.7 m/s. The step must be
// short enough for that speed (refused with a dt otherwise); then the run is stable, the
// released energy counted in E0.
TEST(Bed, ShallowInitialOverlapRunsOrAsksForAShorterStep) {
  Scene s = stack(0.05);
  Outcome o = run_case(s, 0.2);
  if (o.refused) {
    EXPECT_NE(o.refusal.find("release"), std::string::npos) << o.refusal;
    ASSERT_TRUE(follow_advice(s, o.refusal)) << o.refusal;
    o = run_case(s, 0.2);
  }
  expect_stable(o, 10000);
}

}  // namespace
}  // namespace sievelab::stability
