// The bed diagnostics against their definitions (DESIGN.md, "Definitions the outputs use"), on
// hand-made states whose answer is known by counting: residue, blocking fraction and map,
// relative velocity, small at the bottom. Gravity is off and nothing touches unless a test
// says so, so the state stays what the test made it.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/sim/diagnostics.hpp"
#include "sieve_scenes.hpp"

namespace sievelab {
namespace {

constexpr double kSmall_m = 7.0e-3, kLarge_m = 10.5e-3;  // the paper's sizes; w = 8.5 mm

Scene woven_scene() {
  Scene s = test::empty_scene();
  s.mesh.kind = MeshKind::woven;
  s.particles.large_diameter_m = kLarge_m;  // "one large diameter" of small-at-bottom
  return s;
}

using test::index_of;

// R(t) = small above the mesh / small at t = 0. A small sphere below the mesh's underside is
// counted at the next step and removed; a large one below it is a leak and leaves R alone.
TEST(SieveDiagnostics, ResidueCountsSmallParticlesThatPassed) {
  Scene s = woven_scene();
  const MeshGeometry g = test::geometry_of(s);
  const double below = g.bottom_z_m - 0.5 * kLarge_m - 1e-3;  // top under the underside
  for (int k = 0; k < 4; ++k) s.particle.push_back(test::ball(0.03 * (k - 2), 0.03, 0.05, 0, 0, 0, kSmall_m));
  s.particle.push_back(test::ball(0.0, -0.03, below, 0, 0, 0, kSmall_m));          // id 4: sieved
  s.particle.push_back(test::ball(0.03, -0.03, below, 0, 0, 0, kSmall_m));         // id 5: sieved
  s.particle.push_back(test::ball(-0.03, -0.03, 0.05, 0, 0, 0, kLarge_m));         // id 6: large, above
  s.particle.push_back(test::ball(0.06, -0.03, below, 0, 0, 0, kLarge_m));         // id 7: large, leaked
  Simulation sim(s, SimulationOptions{1, false});
  EXPECT_EQ(sim.world().state.small_initial, 6);
  EXPECT_EQ(sim.sample().residue, 1.0) << "nothing is counted before the first step";
  sim.step();
  EXPECT_EQ(sim.particle_count(), 5);
  EXPECT_EQ(sim.world().state.small_sieved, 2);
  EXPECT_EQ(sim.world().state.large_leaked, 1);
  EXPECT_DOUBLE_EQ(sim.sample().residue, 4.0 / 6.0);
}

// Mean vertical velocity of the large minus that of the small particles (on the mesh: the
// sieved ones have left), m/s.
TEST(SieveDiagnostics, RelativeVelocityIsLargeMinusSmallMeans) {
  Scene s = woven_scene();
  const double small_vz[] = {-0.1, 0.0, 0.4}, large_vz[] = {0.1, 0.3};
  int k = 0;
  for (double vz : small_vz) s.particle.push_back(test::ball(0.03 * k++, 0, 0.05, 0.2, 0, vz, kSmall_m));
  for (double vz : large_vz) s.particle.push_back(test::ball(0.03 * k++, 0, 0.05, 0, -0.5, vz, kLarge_m));
  Simulation sim(s, SimulationOptions{1, false});
  // (0.1 + 0.3) / 2 - (-0.1 + 0 + 0.4) / 3 = 0.2 - 0.1
  EXPECT_NEAR(sim.sample().rel_velocity_mps, 0.1, 1e-15);
}

// Small particles whose centre lies within one large diameter of the mesh's top, over all small
// ones on the mesh; the top moves with the mesh. Taken at the crest of the vibration.
TEST(SieveDiagnostics, SmallAtBottomFollowsTheMovingMeshTop) {
  Scene s = woven_scene();
  s.vibration.frequency_hz = 28;
  s.vibration.amplitude_m = 1.5e-3;
  const double heights[] = {0.3, 0.9, 1.1, 2.0, -0.1};  // centre above the top, in large diameters
  for (std::size_t k = 0; k < std::size(heights); ++k) s.particle.push_back(test::ball(0.03 * k, 0, 0.06, 0, 0, 0, kSmall_m));
  s.particle.push_back(test::ball(-0.03, 0, 0.06, 0, 0, 0, kLarge_m));  // large: not counted
  Simulation sim(s, SimulationOptions{1, false});
  sim.run_until(1.0 / (4 * 28.0));  // mesh at its crest, z = A
  ASSERT_NEAR(sim.mesh_z_m(), 1.5e-3, 1e-6);
  const double top = sim.mesh_z_m() + sim.world().model.mesh.top_z_m;
  Particles& p = sim.world().state.particles;
  ASSERT_EQ(p.size(), 6u);
  for (std::uint32_t id = 0; id < 5; ++id) p.z[index_of(p, id)] = top + heights[id] * kLarge_m;
  p.z[index_of(p, 5)] = top + 0.2 * kLarge_m;
  // 0.3, 0.9 and -0.1 (in the aperture, not yet sieved) are within; 1.1 and 2.0 are not
  EXPECT_DOUBLE_EQ(sim.sample().small_bottom_fraction, 3.0 / 5.0);
}

// Apertures whose square opening lies wholly inside the column's circle, counted here by
// brute force over the four corners.
int countable_by_corners(const MeshGeometry& g) {
  int n = 0;
  const double half = 0.5 * g.aperture_m;
  for (int j = -20; j <= 20; ++j) {
    for (int i = -20; i <= 20; ++i) {
      bool inside = true;
      for (double sx : {-1.0, 1.0})
        for (double sy : {-1.0, 1.0})
          inside = inside && std::hypot(i * g.pitch_m + sx * half, j * g.pitch_m + sy * half) <= g.column_radius_m;
      n += inside;
    }
  }
  return n;
}

// Highest centre height over (x, y) at which a sphere of radius r >= w/2 touches the mesh (bisection).
double seat_z_m(const MeshGeometry& g, double x, double y, double r) {
  MeshContact mc[kMaxMeshContacts];
  double lo = 0, hi = g.top_z_m + r;  // touching at lo (a sphere >= w on the mid-plane), clear at hi
  for (int it = 0; it < 80; ++it) {
    const double mid = 0.5 * (lo + hi);
    (mesh_contacts(g, Vec3(x, y, mid), r, mc) > 0 ? lo : hi) = mid;
  }
  return lo;
}

// B = blocked / countable apertures. Blocking: a large sphere (>= w) with its centre in the
// aperture's footprint and its lowest point below the rim height there by more than
// kBlockingDepthFraction of the mesh thickness. Hand-placed: three seated plugging spheres, one
// just past the threshold, one just short of it, one seated in an aperture that is not
// countable (cut by the column wall), a small one inside an aperture (it can pass: it does
// not block) and a large one hovering over an aperture.
TEST(SieveDiagnostics, BlockingFractionAndMapFollowTheDefinition) {
  Scene s = woven_scene();
  const MeshGeometry g = test::geometry_of(s);
  const int countable = countable_by_corners(g);
  ASSERT_EQ(countable, static_cast<int>(countable_apertures(g).size()));
  const double plug = 1.1 * g.aperture_m, rp = 0.5 * plug;
  const double threshold = aperture_top_z_m(g, {0, 0}) - kBlockingDepthFraction * (g.top_z_m - g.bottom_z_m);
  struct Placed {
    int i, j;
    double d, z;
    bool blocks;
  };
  const Placed placed[] = {
      {0, 0, plug, seat_z_m(g, 0, 0, rp), true},
      {3, -2, plug, seat_z_m(g, 3 * g.pitch_m, -2 * g.pitch_m, rp), true},
      {-5, 4, plug, seat_z_m(g, -5 * g.pitch_m, 4 * g.pitch_m, rp), true},
      {2, 2, plug, threshold + rp - 1e-6, true},    // lowest point 1 um below the threshold
      {-2, -2, plug, threshold + rp + 1e-6, false}, // 1 um above it
      {9, 1, plug, seat_z_m(g, 9 * g.pitch_m, g.pitch_m, rp), false},  // not countable
      {1, -4, kSmall_m, 0.0, false},  // small, in the aperture (on its way through)
      {-3, 0, kLarge_m, g.top_z_m + 0.5 * kLarge_m + 2e-3, false},  // hovering
  };
  int expected = 0;
  for (const Placed& q : placed) {
    s.particle.push_back(test::ball(q.i * g.pitch_m, q.j * g.pitch_m, q.z, 0, 0, 0, q.d));
    expected += q.blocks;
  }
  Simulation sim(s, SimulationOptions{1, false});
  const Sample out = sim.sample();
  EXPECT_EQ(out.blocked_apertures, expected);
  EXPECT_DOUBLE_EQ(out.blocked_fraction, static_cast<double>(expected) / countable);
  ASSERT_EQ(static_cast<int>(sim.apertures().size()), countable);
  for (std::uint32_t id = 0; id < std::size(placed); ++id) {
    const Placed& q = placed[id];
    const ApertureState* a = test::find_aperture(sim, q.i, q.j);
    if (q.i == 9) {
      EXPECT_EQ(a, nullptr) << "aperture (9, 1) is cut by the column wall";
      continue;
    }
    ASSERT_NE(a, nullptr) << q.i << "," << q.j;
    EXPECT_EQ(a->blocked, q.blocks) << "aperture " << q.i << "," << q.j;
    if (q.blocks) {
      EXPECT_EQ(a->particle_id, id);
    }
  }
}

}  // namespace
}  // namespace sievelab
