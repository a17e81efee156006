// The plug history of each aperture (core/sim/diagnostics.hpp update_blocking): two spheres
// that cannot pass a still plate are put by hand into and out of aperture (-2, 0) between
// observations (no step is taken), and the dwell of the current plug, the longest plug and the
// count of distinct pluggers follow the script.
#include <gtest/gtest.h>

#include "core/sim/diagnostics.hpp"
#include "sieve_scenes.hpp"

namespace sievelab {
namespace {

struct Script {
  Simulation sim;
  MeshGeometry g;
  double d = 0;
  explicit Script(Scene s) : sim(s, SimulationOptions{1, false}), g(test::geometry_of(s)) {}

  // sphere `id` into aperture (-2, 0), its lowest point a third of the plate's thickness deep,
  // or well above the mesh
  void put(std::uint32_t id, bool in) {
    Particles& p = sim.world().state.particles;
    const std::size_t i = test::index_of(p, id);
    p.x[i] = -2 * g.pitch_m;
    p.y[i] = 0;
    p.z[i] = in ? g.top_z_m + p.radius[i] - (g.top_z_m - g.bottom_z_m) / 3 : g.top_z_m + p.radius[i] + 0.02 + 0.02 * id;
  }
  const ApertureState& observe(double t_s) {
    sim.world().state.t_s = t_s;
    update_blocking(sim.world());
    return *test::find_aperture(sim, -2, 0);
  }
};

Script make_script() {
  Scene s = test::still_mesh(MeshKind::plate);
  const MeshGeometry g = test::geometry_of(s);
  const double d = 1.1 * largest_passing_diameter_m(g);
  s.particle.push_back(test::ball(-2 * g.pitch_m, 0, g.top_z_m + 0.03, 0, 0, 0, d));
  s.particle.push_back(test::ball(-2 * g.pitch_m, 0, g.top_z_m + 0.06, 0, 0, 0, d));
  return Script(s);
}

TEST(PlugHistory, DwellLongestAndDistinctPlugsFollowAScriptedParticle) {
  Script sc = make_script();
  sc.put(0, false);
  sc.put(1, false);
  const ApertureState& a = sc.observe(0.0);
  ASSERT_NE(test::find_aperture(sc.sim, -2, 0), nullptr);
  EXPECT_FALSE(a.blocked);
  EXPECT_EQ(a.distinct_plugs, 0u);

  sc.put(0, true);
  sc.observe(0.1);
  EXPECT_TRUE(a.blocked);
  EXPECT_EQ(a.particle_id, 0u);
  EXPECT_DOUBLE_EQ(a.dwell_s, 0.0);
  EXPECT_EQ(a.distinct_plugs, 1u);
  sc.observe(0.3);
  EXPECT_NEAR(a.dwell_s, 0.2, 1e-12) << "same particle, continuously";
  EXPECT_NEAR(a.longest_dwell_s, 0.2, 1e-12);

  sc.put(0, false);  // it leaves: open, the longest plug stays on record
  sc.observe(0.4);
  EXPECT_FALSE(a.blocked);
  EXPECT_DOUBLE_EQ(a.dwell_s, 0.0);
  EXPECT_NEAR(a.longest_dwell_s, 0.2, 1e-12);

  sc.put(1, true);  // another particle
  sc.observe(0.5);
  sc.observe(0.6);
  EXPECT_EQ(a.particle_id, 1u);
  EXPECT_NEAR(a.dwell_s, 0.1, 1e-12);
  EXPECT_EQ(a.distinct_plugs, 2u);

  sc.put(1, false);  // the first comes back: a new plug, not a new plugger
  sc.put(0, true);
  sc.observe(0.7);
  EXPECT_EQ(a.particle_id, 0u);
  EXPECT_DOUBLE_EQ(a.dwell_s, 0.0);
  EXPECT_DOUBLE_EQ(a.blocked_since_s, 0.7);
  EXPECT_EQ(a.distinct_plugs, 2u);
  sc.observe(1.2);
  EXPECT_NEAR(a.longest_dwell_s, 0.5, 1e-12);
  EXPECT_EQ(sc.sim.world().state.plug_starts, 3u);
}

}  // namespace
}  // namespace sievelab
