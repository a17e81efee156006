// The Table 2 candidates (core/sim/bed_bottom.hpp) on a bed put together by hand over a still
// plate: which small spheres are in the bottom zone or touch the mesh is set directly, and the
// cumulative fractions, the instantaneous small_bottom_fraction and the run means follow.
#include "core/sim/bed_bottom.hpp"

#include <gtest/gtest.h>

#include "core/sim/diagnostics.hpp"
#include "sieve_scenes.hpp"

namespace sievelab {
namespace {

TEST(BedBottom, CumulativeFractionsCountSievedAndNeverForget) {
  Scene s = test::still_mesh(MeshKind::plate);
  const MeshGeometry g = test::geometry_of(s);
  const double small = 0.5 * largest_passing_diameter_m(g), large = 1.5 * largest_passing_diameter_m(g);
  for (int k = 0; k < 4; ++k)  // small spheres 0..3 in a row, well above the mesh
    s.particle.push_back(test::ball(0.02 * k - 0.03, 0.03, g.top_z_m + 0.05, 0, 0, 0, small));
  s.particle.push_back(test::ball(0, -0.03, g.top_z_m + 0.05, 0, 0, 0, large));
  Simulation sim(s, SimulationOptions{1, false});
  World& w = sim.world();
  State& st = w.state;
  ASSERT_EQ(st.small_initial, 4);
  const double zone_m = w.model.large_diameter_m;
  ASSERT_GT(zone_m, small);
  st.small_initial = 5;  // a fifth small sphere has been sieved already
  st.small_sieved = 1;
  Particles& p = st.particles;
  const auto at = [&](std::uint32_t id, double above_top_m) { p.z[test::index_of(p, id)] = g.top_z_m + above_top_m; };
  const auto mesh_contact = [&](std::uint32_t id, bool on) {
    const std::size_t i = test::index_of(p, id);
    p.wall[i * kWallSlots].key = on ? (kKeyMeshBit | 5) : 0;
    p.wall_live[i] = on ? 1 : 0;
  };
  at(0, 0.5 * zone_m);  // in the lowest layer
  at(1, 3 * zone_m);
  at(2, 3 * zone_m);
  mesh_contact(2, true);  // touching the mesh (as a contact history slot says), centre high
  at(3, 5 * zone_m);
  const Sample first = take_sample(w);
  EXPECT_DOUBLE_EQ(first.small_reached_bottom_fraction, 2.0 / 5);  // sphere 0 and the sieved one
  EXPECT_DOUBLE_EQ(first.small_touched_mesh_fraction, 2.0 / 5);    // sphere 2 and the sieved one
  EXPECT_DOUBLE_EQ(first.small_bottom_fraction, 1.0 / 4);          // of the small spheres still here

  at(0, 4 * zone_m);  // 0 leaves the bottom, 3 arrives, 2 lets go of the mesh
  at(3, 0.2 * zone_m);
  mesh_contact(2, false);
  st.t_s = 0.1;
  const Sample second = take_sample(w);
  EXPECT_DOUBLE_EQ(second.small_reached_bottom_fraction, 3.0 / 5) << "flags stay set";
  EXPECT_DOUBLE_EQ(second.small_touched_mesh_fraction, 2.0 / 5);
  EXPECT_DOUBLE_EQ(second.small_bottom_fraction, 1.0 / 4);

  const BedBottomSummary sum = summarise_bed_bottom({first, second});
  EXPECT_DOUBLE_EQ(sum.small_reached_bottom_mean, 0.5 * (2.0 / 5 + 3.0 / 5));
  EXPECT_DOUBLE_EQ(sum.small_reached_bottom_final, 3.0 / 5);
  EXPECT_DOUBLE_EQ(sum.small_touched_mesh_final, 2.0 / 5);
  EXPECT_DOUBLE_EQ(sum.small_bottom_mean, 0.25);
}

// Time means are trapezoidal in t: unequal spacing (the last sample of a run) weighs right.
TEST(BedBottom, RunMeansWeighSamplesByTime) {
  std::vector<Sample> curve(3);
  curve[0].t_s = 0, curve[1].t_s = 1, curve[2].t_s = 1.5;
  curve[0].small_bottom_fraction = 0, curve[1].small_bottom_fraction = 1, curve[2].small_bottom_fraction = 1;
  const BedBottomSummary sum = summarise_bed_bottom(curve);
  EXPECT_DOUBLE_EQ(sum.small_bottom_mean, (0.5 * 1 + 1 * 0.5) / 1.5);
}

}  // namespace
}  // namespace sievelab
