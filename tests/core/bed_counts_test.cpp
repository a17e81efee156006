// particles.bed_volume_m3 (core/sim/bed.hpp bed_counts): the counts scaled by one factor so the
// spheres' volume is the one asked for, the number ratio kept; 0 leaves the counts as given.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/sim/bed.hpp"

namespace sievelab {
namespace {

double sphere_m3(double d) { return std::numbers::pi / 6 * d * d * d; }

TEST(BedCounts, ZeroVolumeKeepsTheCounts) {
  ParticlesSection p;
  const BedCounts c = bed_counts(p);
  EXPECT_EQ(c.small, 281);
  EXPECT_EQ(c.large, 563);
}

// The paper's Table 1 bed (281 x 7 mm + 563 x 10.5 mm) as the volume of a 0.7w/1.3w pair
// (5.95 / 11.05 mm): about 0.86 of its spheres, the volume within half a sphere of each size
// (the rounding), the ratio 2 within the rounding.
TEST(BedCounts, EqualVolumeScalesBothCounts) {
  const double table1_m3 = 281 * sphere_m3(7.0e-3) + 563 * sphere_m3(10.5e-3);
  ParticlesSection p;
  p.small_diameter_m = 5.95e-3;
  p.large_diameter_m = 11.05e-3;
  p.bed_volume_m3 = table1_m3;
  const BedCounts c = bed_counts(p);
  const double got_m3 = c.small * sphere_m3(p.small_diameter_m) + c.large * sphere_m3(p.large_diameter_m);
  EXPECT_NEAR(got_m3, table1_m3, 0.5 * (sphere_m3(p.small_diameter_m) + sphere_m3(p.large_diameter_m)));
  EXPECT_NEAR(static_cast<double>(c.large) / c.small, 563.0 / 281, 2.0 / c.small);
  EXPECT_LT(c.large, 563);
  const auto bed = generate_bed(p, 0.095, 0.0);
  EXPECT_EQ(static_cast<int>(bed.size()), c.small + c.large);
}

}  // namespace
}  // namespace sievelab
