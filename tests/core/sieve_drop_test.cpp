// The sieve as a sieve, in the full simulation (DESIGN.md, "Checks that hold the physics"):
// a sphere smaller than the passing size dropped over an aperture centre goes through every
// mesh kind and is counted as sieved (residue 0, particle removed); one larger comes to rest
// on it, above the mesh's underside, not counted. On the floor both rest and nothing passes.
// Unlike mesh_drop_test (a point mass on the bare contact kernels), this runs everything the
// step does: Hertz-Mindlin with friction and rotation, Tsuji damping, the sieve stage.
#include <gtest/gtest.h>

#include <cmath>

#include "sieve_scenes.hpp"

namespace sievelab {
namespace {

double speed(const Particles& p, std::size_t i) { return std::sqrt(p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i]); }

// One sphere of size_factor x the passing diameter, released at rest 1 mm above the mesh top
// over the centre of aperture (1, -1).
struct Drop {
  MeshGeometry g;
  double d;
  Simulation sim;
};
Drop drop_over_aperture(MeshKind kind, double size_factor) {
  Scene s = test::still_mesh(kind);
  const MeshGeometry g = test::geometry_of(s);
  const double d = size_factor * largest_passing_diameter_m(g);
  s.particle.push_back(test::ball(g.pitch_m, -g.pitch_m, g.top_z_m + 0.5 * d + 1e-3, 0, 0, 0, d));
  return {g, d, Simulation(s, SimulationOptions{1, false})};
}

TEST(SieveDrop, SmallerSpherePassesAndIsCountedAsSieved) {
  for (MeshKind kind : {MeshKind::woven, MeshKind::plate, MeshKind::bead}) {
    Drop drop = drop_over_aperture(kind, 0.8);
    Simulation& sim = drop.sim;
    ASSERT_EQ(sim.world().state.small_initial, 1) << to_string(kind);
    EXPECT_EQ(sim.sample().residue, 1.0);
    // Free fall from 1 mm + the mesh thickness + its own diameter takes < 60 ms; give it 0.2 s.
    sim.run_until(0.2);
    EXPECT_EQ(sim.particle_count(), 0) << to_string(kind) << ": the particle should have left the simulation";
    EXPECT_EQ(sim.world().state.small_sieved, 1) << to_string(kind);
    EXPECT_EQ(sim.world().state.large_leaked, 0) << to_string(kind);
    EXPECT_EQ(sim.sample().residue, 0.0) << to_string(kind);
  }
}

// Comes to rest: the bounces (e = 0.9) die out within ~0.3 s (sum of flight times
// 2 v0 / (g (1 - e)) for v0 = 0.14 m/s), the contact oscillation much faster; after 1 s the
// speed is < 1e-3 m/s (0.7% of the impact speed). It rests on the aperture it was dropped on.
TEST(SieveDrop, LargerSphereComesToRestOnTheMesh) {
  for (MeshKind kind : {MeshKind::woven, MeshKind::plate, MeshKind::bead}) {
    Drop drop = drop_over_aperture(kind, 1.15);
    Simulation& sim = drop.sim;
    const MeshGeometry& g = drop.g;
    ASSERT_EQ(sim.world().state.small_initial, 0) << to_string(kind) << ": 1.15x the passing size is large";
    sim.run_until(1.0);
    ASSERT_EQ(sim.particle_count(), 1) << to_string(kind);
    const Particles& p = sim.world().state.particles;
    EXPECT_LT(speed(p, 0), 1e-3) << to_string(kind);
    EXPECT_GT(p.z[0], g.bottom_z_m) << to_string(kind);
    // seated in the aperture: its centre is within 0.1 mm of the aperture axis and below the
    // height at which it would first touch (1 mm above the mesh top when released)
    EXPECT_NEAR(p.x[0], g.pitch_m, 1e-4) << to_string(kind);
    EXPECT_NEAR(p.y[0], -g.pitch_m, 1e-4) << to_string(kind);
    EXPECT_LT(p.z[0], g.top_z_m + 0.5 * drop.d) << to_string(kind);
    EXPECT_EQ(sim.world().state.large_leaked, 0) << to_string(kind);
    EXPECT_EQ(sim.world().state.small_sieved, 0) << to_string(kind);
  }
}

// The floor: nothing passes. Both the paper's sizes come to rest on it, at their static
// Hertz overlap (a few microns), and neither is counted as sieved or leaked.
TEST(SieveDrop, FloorHoldsEverySize) {
  Scene s = test::still_mesh(MeshKind::floor);
  const MeshGeometry g = test::geometry_of(s);
  EXPECT_EQ(largest_passing_diameter_m(g), 0.0);
  s.particle.push_back(test::ball(0.0, 0.0, 0.5 * 7.0e-3 + 1e-3, 0, 0, 0, 7.0e-3));
  s.particle.push_back(test::ball(0.03, 0.0, 0.5 * 10.5e-3 + 1e-3, 0, 0, 0, 10.5e-3));
  Simulation sim(s, SimulationOptions{1, false});
  sim.run_until(1.0);
  ASSERT_EQ(sim.particle_count(), 2);
  const Particles& p = sim.world().state.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_LT(speed(p, i), 1e-3) << "particle " << p.id[i];
    // resting on the floor's top (z = 0): centre one radius up, less an overlap below 0.1 mm
    EXPECT_NEAR(p.z[i], p.radius[i], 1e-4) << "particle " << p.id[i];
  }
  EXPECT_EQ(sim.world().state.large_leaked, 0);
  EXPECT_EQ(sim.world().state.small_sieved, 0);
}

}  // namespace
}  // namespace sievelab
