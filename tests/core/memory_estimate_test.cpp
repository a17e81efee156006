// The memory estimate a run checks before it allocates (core/sim/memory_estimate.hpp).
#include "core/sim/memory_estimate.hpp"

#include <gtest/gtest.h>

namespace sievelab {
namespace {

// The peak resident size of a settled woven bed of 84,400 particles on two threads was measured
// at 0.98 KiB per particle (bench, README "Speed"). The estimate must not be below it (a
// refusal must not let through a scene that then runs out), nor far above (it would refuse
// scenes that fit): within +30 %.
TEST(MemoryEstimate, BoundsTheMeasuredPeakPerParticleFromAbove) {
  Scene s;
  s.particles.small_count = 42200;
  s.particles.large_count = 42200;
  s.column.diameter_m = 0.6;
  const MemoryEstimate e = estimate_memory(s);
  EXPECT_EQ(e.particles, 84400u);
  const double per_particle = static_cast<double>(e.bytes) / 84400.0;
  EXPECT_GE(per_particle, 0.98 * 1024);
  EXPECT_LE(per_particle, 1.3 * 0.98 * 1024);
  EXPECT_NE(e.describe().find("84400 particles"), std::string::npos) << e.describe();
}

// Explicit particles count as they are; the blocking map's tables grow with the column's area
// over the pitch's (a wide column with a fine mesh is a large table even with few particles).
TEST(MemoryEstimate, CountsExplicitParticlesAndTheMeshTables) {
  Scene s;
  s.particle.resize(3);
  EXPECT_EQ(estimate_memory(s).particles, 3u);
  Scene wide = s;
  wide.column.diameter_m = 10 * s.column.diameter_m;
  EXPECT_GT(estimate_memory(wide).lookup_cells, 50 * estimate_memory(s).lookup_cells);  // 100x less the rim
}

}  // namespace
}  // namespace sievelab
