// particle_rows() gives the particles by id whatever order the list rebuild keeps them in
// memory (it sorts them by cell for locality): particles.csv and the VTK dumps list the same
// particle in the same place at every sample.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>

#include "core/sim/simulation.hpp"
#include "core/sim/world.hpp"
#include "tests/core/test_scenes.hpp"

namespace sievelab {
namespace {

TEST(ParticleRows, OrderedByIdAfterTheRebuildSortsByCell) {
  Scene s = test::empty_scene();
  // ids 0..39 placed from +x to -x and top to bottom: the reverse of any cell order
  for (int i = 0; i < 40; ++i)
    s.particle.push_back(test::ball(0.2 - 0.025 * (i % 20), 0.0, 0.2 - 0.05 * (i / 20), 0, 0, 0, 0.01));
  Simulation sim(s, SimulationOptions{1, false});
  for (int k = 0; k < 10; ++k) sim.step();
  const auto& ids = sim.world().state.particles.id;
  // the premise: memory order is not id order here (else the test below could not fail)
  ASSERT_FALSE(std::is_sorted(ids.begin(), ids.end()));
  const auto rows = sim.particle_rows();
  ASSERT_EQ(rows.size(), 40u);
  for (std::size_t i = 0; i < rows.size(); ++i) EXPECT_EQ(rows[i].id, i);
  // and each row is that particle's own state: id i sits where it was placed (no forces here)
  for (const auto& r : rows) EXPECT_NEAR(r.x_m, 0.2 - 0.025 * (r.id % 20), 1e-12) << "id " << r.id;
}

}  // namespace
}  // namespace sievelab
