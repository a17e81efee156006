// The blocking map (DESIGN.md: a blocked aperture holds in its footprint the centre of a particle
// that cannot pass it, whose lowest point lies below the mesh's top surface there), read through
// Simulation::sample() and apertures() after real settling: a plugging sphere (1.1x the passing
// size, the paper's Figs. 10-13) dropped into an aperture lodges there and is reported; the same
// sphere resting on a woven crossing, or on a plate's bar, is in a cell's footprint too but sits
// on top of the mesh and is not.
#include <gtest/gtest.h>

#include <cmath>

#include "core/sim/diagnostics.hpp"
#include "sieve_scenes.hpp"

namespace sievelab {
namespace {

using test::find_aperture;
using test::index_of;
using test::still_mesh;

// Sphere 0 is dropped over aperture (-2, 0); sphere 1 starts touching the mesh at `rest_xy`
// (a crossing or a bar), exactly on its symmetry axis so that it stays there. After 0.5 s both
// are at rest (e = 0.9: the contact oscillation and the few bounces are gone well before).
struct Outcome {
  int blocked = 0;
  const ApertureState* lodged = nullptr;   // aperture (-2, 0)
  const ApertureState* resting = nullptr;  // the cell whose footprint holds sphere 1's centre
  double resting_drift_m = 0;              // how far sphere 1 moved sideways
  double resting_bottom_above_top_m = 0;   // its lowest point - the mesh's top surface
  double lodged_bottom_below_top_m = 0;    // the mesh's top surface - sphere 0's lowest point
};

Outcome settle_pair(Simulation& sim, const MeshGeometry& g, double rest_x, double rest_y) {
  sim.run_until(0.5);
  Outcome out;
  const Sample s = sim.sample();
  out.blocked = s.blocked_apertures;
  out.lodged = find_aperture(sim, -2, 0);
  const ApertureIndex cell = aperture_of(g, rest_x, rest_y);
  out.resting = find_aperture(sim, cell.i, cell.j);
  const Particles& p = sim.world().state.particles;
  const std::size_t i0 = index_of(p, 0), i1 = index_of(p, 1);
  out.resting_drift_m = std::hypot(p.x[i1] - rest_x, p.y[i1] - rest_y);
  out.resting_bottom_above_top_m = p.z[i1] - p.radius[i1] - g.top_z_m;
  out.lodged_bottom_below_top_m = g.top_z_m - (p.z[i0] - p.radius[i0]);
  return out;
}

void expect_lodged_and_resting(MeshKind kind, double rest_x_pitches, double rest_y_pitches, double rest_z_m) {
  Scene s = still_mesh(kind);
  const MeshGeometry g = test::geometry_of(s);
  const double d = 1.1 * largest_passing_diameter_m(g);
  s.particle.push_back(test::ball(-2 * g.pitch_m, 0.0, g.top_z_m + 0.5 * d + 1e-3, 0, 0, 0, d));
  const double rx = rest_x_pitches * g.pitch_m, ry = rest_y_pitches * g.pitch_m;
  s.particle.push_back(test::ball(rx, ry, rest_z_m + 0.5 * d, 0, 0, 0, d));
  Simulation sim(s, SimulationOptions{1, false});
  const Outcome o = settle_pair(sim, g, rx, ry);
  const char* k = to_string(kind);
  ASSERT_LT(std::max(test::index_of(sim.world().state.particles, 0), test::index_of(sim.world().state.particles, 1)),
            sim.world().state.particles.size()) << k << ": a sphere was lost";
  ASSERT_NE(o.lodged, nullptr) << k << ": aperture (-2, 0) should be countable";
  ASSERT_NE(o.resting, nullptr) << k << ": the resting sphere's cell should be countable";
  // the set-up held: sphere 1 stayed where it was put, on top of the mesh
  EXPECT_LT(o.resting_drift_m, 1e-4) << k;
  EXPECT_GT(o.resting_bottom_above_top_m, -1e-4) << k;
  // sphere 0 went into the aperture, deeper than the blocking threshold
  EXPECT_GT(o.lodged_bottom_below_top_m, kBlockingDepthFraction * (g.top_z_m - g.bottom_z_m)) << k;
  EXPECT_TRUE(o.lodged->blocked) << k;
  EXPECT_EQ(o.lodged->particle_id, 0u) << k;
  EXPECT_DOUBLE_EQ(o.lodged->blocked_since_s, sim.time_s()) << k << ": first seen blocked at this sample";
  EXPECT_FALSE(o.resting->blocked) << k;
  EXPECT_EQ(o.blocked, 1) << k;
}

// Woven: the crossing of x-wire 0 and y-wire 0 at (P/2, P/2); the over-wire's crest there is the
// mesh's highest point, top_z = d_m. The sphere starts touching it.
TEST(SieveBlocking, WovenLodgedIsBlockedOnACrossingIsNot) {
  const MeshGeometry g = test::geometry_of(still_mesh(MeshKind::woven));
  expect_lodged_and_resting(MeshKind::woven, 0.5, 0.5, g.top_z_m);
}

// Plate: on the bar between holes (0, 0) and (1, 0), over its midline (x = P/2), on the flat top.
TEST(SieveBlocking, PlateLodgedIsBlockedOnABarIsNot) {
  const MeshGeometry g = test::geometry_of(still_mesh(MeshKind::plate));
  expect_lodged_and_resting(MeshKind::plate, 0.5, 0.0, g.top_z_m);
}

// Bead: on the node bead of the crossing at (P/2, P/2) (a sphere on a sphere, straight above it).
TEST(SieveBlocking, BeadLodgedIsBlockedOnANodeIsNot) {
  const MeshGeometry g = test::geometry_of(still_mesh(MeshKind::bead));
  expect_lodged_and_resting(MeshKind::bead, 0.5, 0.5, g.top_z_m);
}

// The map keeps "since when": a blocker that stays keeps its first time.
TEST(SieveBlocking, BlockedSinceIsTheFirstSampleThatSawIt) {
  Scene s = still_mesh(MeshKind::woven);
  const MeshGeometry g = test::geometry_of(s);
  const double d = 1.1 * g.aperture_m;
  s.particle.push_back(test::ball(0, 0, g.top_z_m + 0.5 * d + 1e-3, 0, 0, 0, d));
  Simulation sim(s, SimulationOptions{1, false});
  sim.run_until(0.3);
  sim.sample();
  const double first = sim.time_s();
  sim.run_until(0.4);
  sim.sample();
  const ApertureState* a = find_aperture(sim, 0, 0);
  ASSERT_NE(a, nullptr);
  EXPECT_TRUE(a->blocked);
  EXPECT_DOUBLE_EQ(a->blocked_since_s, first);
}

}  // namespace
}  // namespace sievelab
