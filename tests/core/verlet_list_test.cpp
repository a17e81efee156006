#include "core/neighbor/verlet_list.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/sim/simulation.hpp"
#include "core/sim/world.hpp"
#include "test_scenes.hpp"

namespace sievelab {
namespace {

// A leaning stack: the top sphere rests off-centre on the bottom one, held by friction,
// so the pair carries a tangential spring that must survive every rebuild.
Scene leaning_stack() {
  Scene s = test::empty_scene();
  s.gravity.g_mps2 = 9.81;
  s.time.dt_s = 5e-6;
  s.contact.friction_particle = 0.8;
  s.contact.friction_wall = 0.8;
  s.plane.push_back(PlaneWall{});
  const double d = 0.01;
  s.particle.push_back(test::ball(0, 0, 0.5 * d - 2e-6, 0, 0, 0, d));
  const double tilt = 0.15;  // rad off vertical
  s.particle.push_back(test::ball(d * std::sin(tilt), 0, 0.5 * d + d * std::cos(tilt) - 4e-6, 0, 0, 0, d));
  return s;
}

const double* pair_history(const World& w) {
  const VerletList& l = w.state.neighbours;
  for (std::size_t k = 0; k < l.pairs(); ++k) {
    const double* xi = &l.xi[3 * k];
    if (xi[0] != 0 || xi[1] != 0 || xi[2] != 0) return xi;
  }
  return nullptr;
}

TEST(VerletList, HistorySurvivesARebuild) {
  Simulation sim(leaning_stack(), SimulationOptions{1, false});
  sim.run_until(0.01);
  World& w = sim.world();
  const double* before = pair_history(w);
  ASSERT_NE(before, nullptr) << "the leaning pair should carry a tangential spring";
  const double xi[3] = {before[0], before[1], before[2]};
  // reverse the particles' order, then rebuild: the pair is found again by id
  std::vector<std::uint32_t> reversed = {1, 0};
  w.state.particles.reorder(reversed);
  w.state.neighbours.owner.assign(1, 1);  // the old pair, re-indexed to the new order
  w.state.neighbours.partner.assign(1, 0);
  rebuild_neighbours(w);
  const double* after = pair_history(w);
  ASSERT_NE(after, nullptr);
  for (int c = 0; c < 3; ++c) EXPECT_EQ(after[c], xi[c]);
}

// Rebuilding the list every step must not change the motion of the toppling stack (the pair
// sticks, then slides): positions agree to 1e-12 m (a rebuild may reorder sums, changing the
// last bits only). The same run with the pair history wiped every step — what a rebuild that
// lost it would do — differs by more than a micrometre, so the comparison can fail.
TEST(VerletList, RebuildingEveryStepChangesNothing) {
  Simulation a(leaning_stack(), SimulationOptions{1, false});
  Simulation b(leaning_stack(), SimulationOptions{1, false});
  Simulation c(leaning_stack(), SimulationOptions{1, false});
  for (int k = 0; k < 20000; ++k) {
    a.step();
    b.step();
    c.step();
    rebuild_neighbours(b.world());
    auto& xi = c.world().state.neighbours.xi;
    std::fill(xi.begin(), xi.end(), 0.0);
  }
  const auto ra = a.particle_rows(), rb = b.particle_rows(), rc = c.particle_rows();
  ASSERT_EQ(ra.size(), rb.size());
  double lost = 0;
  for (std::size_t i = 0; i < ra.size(); ++i) {
    EXPECT_NEAR(ra[i].x_m, rb[i].x_m, 1e-12);
    EXPECT_NEAR(ra[i].z_m, rb[i].z_m, 1e-12);
    lost = std::max(lost, std::abs(ra[i].x_m - rc[i].x_m));
  }
  EXPECT_GT(lost, 1e-6);
  EXPECT_GT(b.world().state.neighbours.builds, 20000u);
}

// Every pair within reach is listed once, with i < j, and nothing beyond reach.
TEST(VerletList, ListsExactlyThePairsWithinReach) {
  Scene s = test::empty_scene();
  for (int i = 0; i < 60; ++i)
    s.particle.push_back(test::ball(0.013 * (i % 5), 0.011 * ((i / 5) % 4), 0.012 * (i / 20), 0, 0, 0, 0.01));
  Simulation sim(s, SimulationOptions{1, false});
  const World& w = sim.world();
  const Particles& p = w.state.particles;
  const VerletList& l = w.state.neighbours;
  std::size_t expected = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j], dz = p.z[i] - p.z[j];
      const double reach = p.radius[i] + p.radius[j] + l.skin_m;
      expected += dx * dx + dy * dy + dz * dz < reach * reach;
    }
  EXPECT_EQ(l.pairs(), expected);
  for (std::size_t k = 0; k < l.pairs(); ++k) EXPECT_LT(l.owner[k], l.partner[k]);
}

}  // namespace
}  // namespace sievelab
