// Whole-simulation facts: rolling without slip, determinism across runs and thread counts.
#include "core/sim/simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/sim/world.hpp"
#include "test_scenes.hpp"

namespace sievelab {
namespace {

// A solid sphere rolling without slip down an incline accelerates at a = 5/7 g sin(theta)
// (its moment of inertia is 2/5 m r^2). mu = 0.5 > 2/7 tan(20 deg) = 0.104, so it must not slip.
// Tolerance 1%: the tangential spring's compliance and the settling of the normal overlap
// perturb the mean acceleration over 0.3 s by far less.
TEST(Incline, RollsWithoutSlipAtFiveSevenths) {
  const double theta = 20 * M_PI / 180, g = 9.81, d = 0.01, r = 0.5 * d;
  Scene s = test::empty_scene();
  s.gravity.g_mps2 = g;
  s.contact.friction_wall = 0.5;
  s.contact.restitution_wall = 0.3;
  s.time.dt_s = 2e-6;
  PlaneWall plane;
  plane.normal = {-std::sin(theta), 0, std::cos(theta)};  // z = x tan(theta): downhill is -x
  s.plane.push_back(plane);
  // start resting on the plane at about its static overlap
  const Vec3 n(plane.normal[0], plane.normal[1], plane.normal[2]);
  const Vec3 c = (r - 2e-6) * n;
  s.particle.push_back(test::ball(c.x(), c.y(), c.z(), 0, 0, 0, d));
  Simulation sim(s, SimulationOptions{1, false});
  const Particles& p = sim.world().state.particles;
  const Vec3 downhill(-std::cos(theta), 0, -std::sin(theta));
  auto along = [&] { return Vec3(p.x[0], p.y[0], p.z[0]).dot(downhill); };
  sim.run_until(0.05);  // let the normal overlap settle
  const double s0 = along(), v0 = Vec3(p.vx[0], p.vy[0], p.vz[0]).dot(downhill), t0 = sim.time_s();
  sim.run_until(0.35);
  const double T = sim.time_s() - t0;
  const double a = 2 * (along() - s0 - v0 * T) / (T * T);
  EXPECT_NEAR(a / (5.0 / 7.0 * g * std::sin(theta)), 1.0, 0.01);
  // and it rolls: the contact point is at rest, omega r = v
  const double v = Vec3(p.vx[0], p.vy[0], p.vz[0]).dot(downhill);
  EXPECT_NEAR(std::abs(p.wy[0]) * r / v, 1.0, 0.01);
}

using test::small_bed;

std::uint64_t hash_after(const Scene& s, int threads, int steps) {
  Simulation sim(s, SimulationOptions{threads, false});
  sim.settle();
  for (int k = 0; k < steps; ++k) sim.step();
  return sim.state_hash();
}

// Bitwise determinism: the same scene and seed hash the same, run after run, and on 1 and 2
// threads (the force loop splits work but every item is computed and summed the same way).
// One test per mesh, so that they run side by side (CI's ThreadSanitizer build runs the woven
// one, whose step has everything the floor's has and the mesh besides).
void expect_deterministic(MeshKind kind) {
  const Scene s = small_bed(kind);
  const std::uint64_t one = hash_after(s, 1, 3000);
  EXPECT_EQ(one, hash_after(s, 1, 3000)) << to_string(kind);
  EXPECT_EQ(one, hash_after(s, 2, 3000)) << to_string(kind);
  Scene other = s;
  other.particles.seed = 8;
  EXPECT_NE(one, hash_after(other, 1, 3000)) << "the hash must see the state";
}
TEST(Determinism, SameHashRunAfterRunAndAcrossThreadsOnTheFloor) { expect_deterministic(MeshKind::floor); }
TEST(Determinism, SameHashRunAfterRunAndAcrossThreadsOnTheWovenMesh) { expect_deterministic(MeshKind::woven); }

// Settling ends with the bed at rest on the shutter, and time starts at 0 with R = 1.
TEST(Settle, BedComesToRestAndStartsAtZero) {
  Simulation sim(small_bed(MeshKind::woven), SimulationOptions{2, false});
  sim.settle();
  EXPECT_EQ(sim.time_s(), 0.0);
  EXPECT_EQ(sim.step_count(), 0u);
  const Sample s0 = sim.sample();
  EXPECT_EQ(s0.residue, 1.0);
  const Particles& p = sim.world().state.particles;
  double vmax = 0;
  for (std::size_t i = 0; i < p.size(); ++i) vmax = std::max(vmax, std::abs(p.vz[i]));
  EXPECT_LT(vmax, 0.011);
}

// Settling reports its progress before every step, and stops when asked: the bed stays
// unsettled, and settling again goes on from there to the same bits as one uninterrupted settle.
TEST(Settle, StopsWhenAskedAndGoesOnToTheSameBed) {
  const Scene s = small_bed(MeshKind::woven);
  Simulation whole(s, SimulationOptions{1, false});
  std::uint64_t calls = 0;
  SettleProgress last;
  EXPECT_TRUE(whole.settle([&](const SettleProgress& p) { ++calls, last = p; return true; }));
  EXPECT_EQ(calls, last.steps + 1);  // before every step, from step 0
  EXPECT_GE(last.fastest_mps, 0.0);
  EXPECT_LT(last.fastest_mps, 0.2) << "within one check of coming to rest (below 1 cm/s)";
  EXPECT_EQ(last.rest_speed_mps, kSettleRestSpeedMps);
  EXPECT_EQ(last.max_steps, static_cast<std::uint64_t>(kSettleMaxS / last.dt_s));
  EXPECT_LT(last.min_steps, last.steps);
  EXPECT_GE(last.steps, last.min_steps);

  Simulation stopped(s, SimulationOptions{1, false});
  EXPECT_FALSE(stopped.settle([](const SettleProgress& p) { return p.steps < 1000; }));
  EXPECT_FALSE(stopped.settled());
  EXPECT_EQ(stopped.world().state.settle_steps, 1000u);
  EXPECT_TRUE(stopped.settle());
  EXPECT_EQ(stopped.state_hash(), whole.state_hash());
}

// A bed that cannot fall onto the closed shutter within the settling limit (kSettleMaxS of
// simulated settling) is refused when it is built, naming gravity and particles.settle: at g = 0
// it would never come down, and a tiny g has a fall longer than the limit (at g = 1e-9 the
// settle loop once computed 1e8 s of steps before it checked any limit, and hung).
TEST(Settle, ABedThatCannotSettleIsRefusedUpFront) {
  for (double g : {0.0, 1e-9, 1e-3}) {
    Scene s = small_bed(MeshKind::woven);
    s.gravity.g_mps2 = g;
    try {
      Simulation sim(s, SimulationOptions{1, false});
      ADD_FAILURE() << "g = " << g << " was accepted";
    } catch (const SceneError& e) {
      EXPECT_EQ(e.key(), "gravity.g_mps2");
      EXPECT_NE(std::string(e.what()).find("particles.settle = false"), std::string::npos) << e.what();
    }
    s.particles.settle = false;  // the alternative the message names runs
    Simulation sim(s, SimulationOptions{1, false});
    EXPECT_TRUE(sim.settled());
  }
  Scene weak = small_bed(MeshKind::woven);
  weak.gravity.g_mps2 = 0.5;  // falls within the limit: accepted, and the step cap still holds
  Simulation sim(weak, SimulationOptions{1, false});
  EXPECT_FALSE(sim.settled());
}

// A settled bed restarted with another vibration (what the settled-bed cache does with a bed
// settled for other settings) steps on exactly as the bed settled for that vibration: settling
// never moves the mesh, and the forces of t = 0 (the mesh's velocity in the wall dashpots) are
// computed again. Refused for a bed that is not settled, or has stepped.
TEST(Settle, RestartedVibrationIsTheSameAsSettlingForIt) {
  Scene a = small_bed(MeshKind::woven);
  Scene b = a;
  b.vibration.frequency_hz = 35;
  b.vibration.amplitude_m = 1e-3;
  Simulation restarted(a, SimulationOptions{1, false});
  EXPECT_THROW(restarted.restart_vibration(35, 1e-3), std::logic_error);
  restarted.settle();
  restarted.restart_vibration(b.vibration.frequency_hz, b.vibration.amplitude_m);
  Simulation settled(b, SimulationOptions{1, false});
  settled.settle();
  EXPECT_EQ(restarted.state_hash(), settled.state_hash());
  EXPECT_EQ(restarted.energy().initial_j, settled.energy().initial_j);
  for (int k = 0; k < 2000; ++k) { restarted.step(); settled.step(); }
  EXPECT_EQ(restarted.state_hash(), settled.state_hash());
  EXPECT_EQ(restarted.mesh_z_m(), settled.mesh_z_m());
  EXPECT_NE(restarted.mesh_z_m(), 0.0);
  EXPECT_THROW(restarted.restart_vibration(28, 1.5e-3), std::logic_error);
}

// The stability guard stops the step at a position or velocity that is not finite and names
// the particle. Pass A's scan runs in lanes of eight and a tail: a bad value is caught wherever
// it lies (20 particles are two blocks of 10, each eight in lanes and two in the tail), NaN or
// an infinity, in a velocity component or a position. (The spin is not scanned: a NaN torque
// comes from a contact whose force is NaN too, and a free particle's spin moves nothing.)
TEST(StabilityGuard, NonFiniteStateStopsAndNamesTheParticle) {
  Scene s = test::empty_scene();
  for (int k = 0; k < 20; ++k) s.particle.push_back(test::ball(0.05 * (k % 5), 0.05 * (k / 5), 0.1, 0, 0, 0, 0.01));
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  for (int threads : {1, 2})
    for (std::size_t bad : {0u, 5u, 9u, 13u, 19u})
      for (int what = 0; what < 3; ++what) {
        Simulation sim(s, SimulationOptions{threads, false});
        for (int k = 0; k < 3; ++k) sim.step();  // finite: no stop
        Particles& p = sim.world().state.particles;
        ASSERT_EQ(p.size(), 20u);
        if (what == 0) p.vx[bad] = nan;
        if (what == 1) p.vz[bad] = -inf;
        if (what == 2) p.y[bad] = inf;
        const long id = p.id[bad];
        try {
          for (int k = 0; k < 3; ++k) sim.step();
          ADD_FAILURE() << "no stop: particle " << bad << ", case " << what << ", " << threads << " thread(s)";
        } catch (const StabilityError& e) {
          EXPECT_EQ(e.particle_id(), id) << "particle " << bad << ", case " << what;
          EXPECT_NE(std::string(e.what()).find("not a number"), std::string::npos) << e.what();
        }
      }
}

}  // namespace
}  // namespace sievelab
