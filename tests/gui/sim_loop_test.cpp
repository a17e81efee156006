// The simulation loop of the window, driven tick by tick: a live vibration change from the
// command queue takes effect at the next step and keeps the mesh's motion continuous; pause,
// single steps, run-to, scene edits (rebuild), refused edits and the speed limit.
#include "app/gui/sim_loop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include <gtest/gtest.h>

#include "core/sim/world.hpp"
#include "tests/gui/gui_test_scenes.hpp"

namespace sievelab {
namespace {

struct LoopFixture {
  explicit LoopFixture(const Scene& scene, bool paused = false, int threads = 1)
      : loop(scene, options(threads), queue, frames, control) {
    control.paused.store(paused);
  }
  static LoopOptions options(int threads = 1) {
    LoopOptions o;
    o.simulation.threads = threads;
    return o;
  }
  const Simulation& sim() const { return *loop.simulation(); }
  CommandQueue queue;
  SnapshotExchange frames;
  LoopControl control;
  SimulationLoop loop;
};

// The frequency a sinusoid z = A sin(phi), vz = 2 pi F A cos(phi) has, from one (z, vz):
// F = |vz| / (2 pi sqrt(A^2 - z^2)). Exact while F and A are constant (no ramp).
double frequency_from_state(double z_m, double vz_mps, double amplitude_m) {
  return std::abs(vz_mps) / (2 * M_PI * std::sqrt(amplitude_m * amplitude_m - z_m * z_m));
}

// The bounds a continuous motion keeps between two steps of dt: |dz| <= max|vz| dt and
// |dvz| <= max|az| dt, with az = d/dt[A' sin + 2 pi F A cos] bounded by (2 pi F)^2 A plus the
// ramp's 2 pi |F'| A + 2 pi F |A'| + |A''| terms (vibration.hpp: smoothstep over ramp_s, whose
// slope is at most 1.5 / ramp_s and curvature 6 / ramp_s^2). 5% slack for the ramp's terms
// being evaluated at their maxima, not where they are.
struct ContinuityBound {
  double dz_m, dvz_mps;
  ContinuityBound(double f0, double a0, double f1, double a1, double dt_s) {
    const double ramp_s = std::clamp(1.0 / f0, 0.005, 0.1);
    const double f = std::max(f0, f1), a = std::max(a0, a1);
    const double f_rate = 1.5 * std::abs(f1 - f0) / ramp_s, a_rate = 1.5 * std::abs(a1 - a0) / ramp_s;
    const double a_curv = 6 * std::abs(a1 - a0) / (ramp_s * ramp_s);
    dz_m = 1.05 * (2 * M_PI * f * a + a_rate) * dt_s;
    dvz_mps = 1.05 * ((2 * M_PI * f) * (2 * M_PI * f) * a + 2 * M_PI * f_rate * a + 4 * M_PI * f * a_rate + a_curv) * dt_s;
  }
};

TEST(SimLoop, FrequencyChangeFromTheQueueTakesEffectAtTheNextStepAndKeepsTheMeshContinuous) {
  const Scene scene = gui_test::one_ball_on_floor();
  LoopFixture f(scene);
  ASSERT_TRUE(f.loop.start());
  Simulation twin(scene, LoopFixture::options().simulation);  // the same run without the change
  twin.settle();
  for (int i = 0; i < 500; ++i) {
    ASSERT_TRUE(f.loop.tick().stepped);
    twin.step();
  }
  const double a = scene.vibration.amplitude_m, dt = f.sim().time_step().dt_s;
  ASSERT_EQ(f.sim().mesh_z_m(), twin.mesh_z_m());
  EXPECT_NEAR(frequency_from_state(f.sim().mesh_z_m(), f.sim().mesh_vz_mps(), a), 28.0, 1e-6);

  const double f1 = 48;
  f.queue.push(SetVibration{f1, a});
  // Queued, not yet applied: the mesh is where the twin's is.
  EXPECT_EQ(f.sim().mesh_vz_mps(), twin.mesh_vz_mps());
  double z_prev = f.sim().mesh_z_m(), vz_prev = f.sim().mesh_vz_mps();
  ASSERT_TRUE(f.loop.tick().stepped);
  twin.step();
  // The very next step already moves faster than the unchanged run: the ramp has begun.
  // (It begins smoothly, so the first step's difference is small: ~1e-8 m/s, far above the
  // 1e-16 m/s of rounding.)
  EXPECT_GT(std::abs(f.sim().mesh_vz_mps()) - std::abs(twin.mesh_vz_mps()), 1e-11);
  EXPECT_EQ(f.loop.status().scene.vibration.frequency_hz, f1);

  // Continuous through the ramp (one period of the old frequency, 36 ms) and after it.
  const ContinuityBound bound(28, a, f1, a, dt);
  double worst_dz = 0, worst_dvz = 0;
  for (int i = 0; i < 6000; ++i) {
    const double z = f.sim().mesh_z_m(), vz = f.sim().mesh_vz_mps();
    worst_dz = std::max(worst_dz, std::abs(z - z_prev));
    worst_dvz = std::max(worst_dvz, std::abs(vz - vz_prev));
    z_prev = z;
    vz_prev = vz;
    ASSERT_TRUE(f.loop.tick().stepped);
  }
  EXPECT_LE(worst_dz, bound.dz_m);
  EXPECT_LE(worst_dvz, bound.dvz_mps);
  // A phase recomputed from t at the new frequency would jump by up to 2A = 3 mm; the bound is
  // 5 um per step. And the jumps are not all tiny either: the mesh does move at ~48 Hz now.
  EXPECT_GT(worst_dz, 0.5 * 2 * M_PI * f1 * a * dt);
  // After the ramp the mesh moves at the new frequency, with the old amplitude.
  int checked = 0;
  for (int i = 0; i < 2000 && checked < 20; ++i) {
    ASSERT_TRUE(f.loop.tick().stepped);
    const double z = f.sim().mesh_z_m(), vz = f.sim().mesh_vz_mps();
    if (std::abs(z) > 0.7 * a) continue;  // the estimate loses digits near the turning points
    EXPECT_NEAR(frequency_from_state(z, vz, a), f1, 1e-6 * f1);
    ++checked;
  }
  EXPECT_EQ(checked, 20);
}

TEST(SimLoop, AmplitudeChangeKeepsTheMeshContinuousAndReachesTheNewAmplitude) {
  const Scene scene = gui_test::one_ball_on_floor();
  LoopFixture f(scene);
  ASSERT_TRUE(f.loop.start());
  for (int i = 0; i < 300; ++i) f.loop.tick();
  const double a0 = scene.vibration.amplitude_m, a1 = 4e-3, freq = scene.vibration.frequency_hz;
  const double dt = f.sim().time_step().dt_s;
  f.queue.push(SetVibration{freq, a1});
  const ContinuityBound bound(freq, a0, freq, a1, dt);
  double z_prev = f.sim().mesh_z_m(), vz_prev = f.sim().mesh_vz_mps(), worst_dz = 0, worst_dvz = 0;
  for (int i = 0; i < 5000; ++i) {
    ASSERT_TRUE(f.loop.tick().stepped);
    const double z = f.sim().mesh_z_m(), vz = f.sim().mesh_vz_mps();
    worst_dz = std::max(worst_dz, std::abs(z - z_prev));
    worst_dvz = std::max(worst_dvz, std::abs(vz - vz_prev));
    z_prev = z;
    vz_prev = vz;
  }
  EXPECT_LE(worst_dz, bound.dz_m);
  EXPECT_LE(worst_dvz, bound.dvz_mps);
  // after the ramp: z^2 + (vz / 2 pi F)^2 = A1^2
  const double z = f.sim().mesh_z_m(), vz = f.sim().mesh_vz_mps();
  EXPECT_NEAR(std::hypot(z, vz / (2 * M_PI * freq)), a1, 1e-9);
}

// While the window draws a frame (LoopControl::frame_drawing) the loop's steps run on its own
// thread alone, and on the whole pool again once the frame is done.
TEST(SimLoop, StepsRunOnTheLoopThreadAloneWhileAFrameIsDrawn) {
  LoopFixture f(gui_test::one_ball_on_floor(), /*paused=*/false, /*threads=*/2);
  SimulationLoop& loop = f.loop;
  LoopControl& control = f.control;
  ASSERT_TRUE(loop.start());
  const ThreadPool& pool = *loop.simulation()->world().pool;
  ASSERT_EQ(pool.size(), 2);
  EXPECT_TRUE(loop.tick().stepped);
  EXPECT_FALSE(pool.solo());
  control.frame_drawing.store(true);
  EXPECT_TRUE(loop.tick().stepped);
  EXPECT_TRUE(pool.solo());
  control.frame_drawing.store(false);
  EXPECT_TRUE(loop.tick().stepped);
  EXPECT_FALSE(pool.solo());
}

// The step times that pace the frames (app/gui/frame_pacing.hpp), as the loop feeds them to
// its ThreadChoice (app/gui/thread_choice.hpp, tested on its own in thread_choice_test.cpp):
// one thread's from the steps during frames; the pool's only from its steps between frames
// past the first 100 after a frame; each a mean over whole windows of steps. The run's totals
// count both kinds.
TEST(SimLoop, ThePoolsStepTimeCountsOnlyOnceThePoolIsGoing) {
  LoopFixture f(gui_test::one_ball_on_floor(), /*paused=*/false, /*threads=*/2);
  SimulationLoop& loop = f.loop;
  LoopControl& control = f.control;
  constexpr int kWindow = WindowedMean::kSamples, kWarmup = static_cast<int>(ThreadChoice::kPoolWarmupSteps);
  ASSERT_TRUE(loop.start());
  control.frame_drawing.store(true);
  for (int i = 0; i < kWindow; ++i) ASSERT_TRUE(loop.tick().stepped);
  EXPECT_GT(loop.status().solo_step_wall_s, 0);
  EXPECT_EQ(loop.status().pooled_step_wall_s, 0);
  control.frame_drawing.store(false);
  for (int i = 0; i < kWarmup + kWindow - 1; ++i) ASSERT_TRUE(loop.tick().stepped);
  EXPECT_EQ(loop.status().pooled_step_wall_s, 0);  // the first 100 after the frame, and a window but one
  ASSERT_TRUE(loop.tick().stepped);
  EXPECT_GT(loop.status().pooled_step_wall_s, 0);
  EXPECT_EQ(loop.status().run_solo_steps, static_cast<std::uint64_t>(kWindow));
  EXPECT_EQ(loop.status().run_pooled_steps, static_cast<std::uint64_t>(kWarmup + kWindow));
  EXPECT_EQ(loop.status().run_steps, static_cast<std::uint64_t>(kWarmup + 2 * kWindow));
  EXPECT_GT(loop.status().run_solo_wall_s, 0);
  EXPECT_GT(loop.status().run_pooled_wall_s, 0);
}

TEST(SimLoop, PauseSingleStepsAndRunTo) {
  LoopFixture f(gui_test::one_ball_on_floor(), /*paused=*/true);
  ASSERT_TRUE(f.loop.start());
  EXPECT_FALSE(f.loop.tick().stepped);
  EXPECT_EQ(f.sim().step_count(), 0u);
  EXPECT_EQ(f.loop.status().phase, RunPhase::paused);

  f.queue.push(StepOnce{3});
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(f.loop.tick().stepped);
  EXPECT_FALSE(f.loop.tick().stepped);
  EXPECT_EQ(f.sim().step_count(), 3u);

  f.queue.push(RunTo{0.002});
  int ticks = 0;
  while (f.loop.tick().stepped && ticks < 10000) ++ticks;
  const double dt = f.sim().time_step().dt_s;
  EXPECT_NEAR(f.sim().time_s(), 0.002, 0.5 * dt);
  EXPECT_TRUE(f.control.paused.load());
  // The frame the window gets says so.
  ASSERT_TRUE(f.frames.acquire());
  EXPECT_EQ(f.frames.front().status.phase, RunPhase::paused);
  EXPECT_EQ(f.frames.front().snapshot.step, f.sim().step_count());
}

TEST(SimLoop, SceneEditRebuildsAndPublishesANewRun) {
  LoopFixture f(gui_test::one_ball_on_floor());
  ASSERT_TRUE(f.loop.start());
  for (int i = 0; i < 50; ++i) f.loop.tick();
  EXPECT_EQ(f.loop.status().run_id, 1u);
  f.queue.push(SetMeshKind{MeshKind::none});  // the ball falls freely: nothing to trip a guard
  f.queue.push(SetSeed{7});  // one batch: one rebuild
  ASSERT_TRUE(f.loop.tick().stepped);
  EXPECT_EQ(f.loop.status().run_id, 2u);
  EXPECT_EQ(f.sim().scene().mesh.kind, MeshKind::none);
  EXPECT_EQ(f.sim().scene().particles.seed, 7u);
  EXPECT_EQ(f.sim().step_count(), 1u);  // a new run from t = 0
  ASSERT_TRUE(f.frames.acquire());
  EXPECT_EQ(f.frames.front().status.run_id, 2u);
  EXPECT_EQ(f.frames.front().snapshot.mesh.kind, MeshKind::none);
}

TEST(SimLoop, RefusedEditKeepsTheRunAndSaysWhy) {
  LoopFixture f(gui_test::small_bed());
  ASSERT_TRUE(f.loop.start());
  f.loop.tick();
  const std::uint64_t steps = f.sim().step_count();
  f.queue.push(SetCounts{-5, 3});
  EXPECT_TRUE(f.loop.tick().stepped);
  EXPECT_EQ(f.loop.status().run_id, 1u);
  EXPECT_NE(f.loop.status().error.find("small_count"), std::string::npos) << f.loop.status().error;
  EXPECT_EQ(f.sim().step_count(), steps + 1);  // the old run went on
}

TEST(SimLoop, SpeedLimitHoldsTheRealTimeFactor) {
  LoopFixture f(gui_test::one_ball_on_floor());
  ASSERT_TRUE(f.loop.start());
  const double limit = 0.01;
  f.queue.push(SetSpeedLimit{limit});
  const auto start = std::chrono::steady_clock::now();
  double wall_s = 0;
  int throttled = 0;
  while ((wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()) < 0.3) {
    const SimulationLoop::Tick t = f.loop.tick();
    if (t.throttle_s > 0) {
      ++throttled;
      std::this_thread::sleep_for(std::chrono::duration<double>(std::min(t.throttle_s, 0.01)));
    }
  }
  const double dt = f.sim().time_step().dt_s;
  EXPECT_GT(throttled, 0);
  // never ahead of the limit by more than one step; not far behind it either (300 steps in
  // 0.3 s of a one-ball scene is little even on a loaded machine)
  EXPECT_LE(f.sim().time_s(), limit * wall_s + 2 * dt);
  EXPECT_GE(f.sim().time_s(), 0.3 * limit * 0.3);
}

// Settling runs inside one tick: the loop publishes its progress as it goes (the window shows
// the bed falling, the fastest particle against the rest speed) and stops it at its next step
// on the window's Cancel, so the simulation thread never hangs in it.
TEST(SimLoop, SettlingPublishesItsProgressAndStopsOnCancel) {
  Scene scene = gui_test::small_bed();
  scene.particles.settle = true;  // a fall of about 0.1 s (1e4 steps) before rest is checked
  LoopOptions options = LoopFixture::options();
  options.publish_interval_s = 0;  // every 16 steps: a small bed settles in a fraction of a second
  CommandQueue queue;
  SnapshotExchange frames;
  LoopControl control;
  SimulationLoop loop(scene, options, queue, frames, control);
  struct {
    CommandQueue& queue;
    SnapshotExchange& frames;
    LoopControl& control;
    SimulationLoop& loop;
  } f{queue, frames, control, loop};
  std::thread sim_thread([&] { f.loop.start(); });
  std::uint64_t settling_frames = 0, steps_seen = 0;
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (steps_seen < 400 && std::chrono::steady_clock::now() < give_up) {
    if (f.frames.acquire() && f.frames.front().status.phase == RunPhase::settling) {
      ++settling_frames;
      steps_seen = std::max<std::uint64_t>(steps_seen, f.frames.front().status.settle.steps);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  f.control.cancel_settle.store(true);
  sim_thread.join();
  EXPECT_GE(settling_frames, 1u) << "progress published while settling";
  EXPECT_GE(steps_seen, 400u);
  EXPECT_EQ(f.loop.status().phase, RunPhase::stopped);
  EXPECT_NE(f.loop.status().error.find("settling cancelled"), std::string::npos) << f.loop.status().error;
  ASSERT_NE(f.loop.simulation(), nullptr);
  EXPECT_FALSE(f.loop.simulation()->settled());
  // a Reset settles again and the run goes on by itself
  f.queue.push(Reset{});
  f.loop.tick();
  EXPECT_TRUE(f.loop.simulation()->settled());
}

// A rebuild (a mesh change) of a playing run plays on by itself once the new bed has settled.
TEST(SimLoop, APlayingRunPlaysOnAfterARebuild) {
  Scene scene = gui_test::small_bed();
  scene.particles.settle = true;
  LoopFixture f(scene, /*paused=*/false);
  ASSERT_TRUE(f.loop.start());
  for (int k = 0; k < 20; ++k) f.loop.tick();
  f.queue.push(SetMeshKind{MeshKind::plate});
  f.loop.tick();  // the rebuild, settling included
  const std::uint64_t run = f.loop.status().run_id;
  for (int k = 0; k < 20; ++k) f.loop.tick();
  EXPECT_EQ(f.loop.status().run_id, run);
  EXPECT_EQ(f.loop.status().phase, RunPhase::running);
  EXPECT_GE(f.sim().step_count(), 20u);
}

// The stage view's numbers: each publication carries the mean time per step of every stage
// over the steps since the one before, and how many steps that was; fewer than 50 steps wait
// for the next publication, the means before them stay.
TEST(SimLoop, APublicationCarriesThePerStageMeansOfItsSteps) {
  LoopFixture f(gui_test::small_bed(), /*paused=*/true);
  ASSERT_TRUE(f.loop.start());
  f.loop.publish();  // the settling steps' means (if any) go out here
  const auto step = [&](int n) {
    f.queue.push(StepOnce{n});
    for (int k = 0; k < n; ++k) ASSERT_TRUE(f.loop.tick().stepped);
    f.loop.publish();
  };
  step(60);
  const SimStatus& st = f.loop.status();
  EXPECT_EQ(st.stage_mean_steps, 60u);
  double sum_s = 0;
  for (double s : st.stage_mean_s) {
    EXPECT_GE(s, 0.0);
    sum_s += s;
  }
  EXPECT_GT(st.stage_mean_s[static_cast<int>(Stage::integration)], 0.0);
  EXPECT_GT(sum_s, 0.0);
  // the stages are laps inside Simulation::step: their mean is at most the step's (that one
  // smoothed over the same steps with more weight on the first, so only a loose bound)
  EXPECT_LT(sum_s, 10 * st.step_wall_s);
  const auto before = st.stage_mean_s;
  step(10);  // too few: carried over, the means shown stay
  EXPECT_EQ(f.loop.status().stage_mean_steps, 60u);
  EXPECT_EQ(f.loop.status().stage_mean_s, before);
  step(45);  // with the 10 before: a mean of 55
  EXPECT_EQ(f.loop.status().stage_mean_steps, 55u);
}

}  // namespace
}  // namespace sievelab
