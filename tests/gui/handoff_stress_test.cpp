// Stress of the window's hand-off, meant for a ThreadSanitizer build (ctest label "tsan"):
// two UI-like threads hammer the command queue (slider changes, mesh switches, resets, seeds,
// pauses, single steps, run-to, speed limits) while a real small Simulation runs on the
// simulation thread and the main thread, as the window does, takes every fresh frame.
// TSan fails the process on any data race; the test itself checks that every frame it takes
// is whole and in order, and that the last commands win.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <random>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "app/gui/sim_thread.hpp"
#include "tests/gui/gui_test_scenes.hpp"

namespace sievelab {
namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// What must hold of any frame the UI takes.
struct FrameChecker {
  std::uint64_t last_sequence = 0, last_run = 0, frames = 0, problems = 0;
  double last_t_s = -1;

  void check(const SimFrame& f) {
    ++frames;
    const Snapshot& s = f.snapshot;
    const std::size_t n = s.x_m.size();
    const bool whole = s.y_m.size() == n && s.z_m.size() == n && s.radius_m.size() == n && s.speed_mps.size() == n &&
                       s.size_class.size() == n && s.id.size() == n;
    const int bed = f.status.scene.particles.small_count + f.status.scene.particles.large_count;
    bool ok = whole && f.sequence > last_sequence && f.status.run_id >= last_run && static_cast<int>(n) <= bed;
    if (f.status.run_id == last_run) ok = ok && s.t_s >= last_t_s;  // time runs forward within a run
    for (std::size_t i = 1; i < s.curve.size(); ++i) ok = ok && s.curve[i].t_s >= s.curve[i - 1].t_s;
    if (!s.curve.empty()) ok = ok && s.curve.back().t_s <= s.t_s + 1e-12;
    if (f.status.phase != RunPhase::failed) ok = ok && s.mesh.kind == f.status.scene.mesh.kind;
    if (!ok && problems++ < 5)
      std::fprintf(stderr, "bad frame: sequence %llu run %llu t %.6f n %zu\n", static_cast<unsigned long long>(f.sequence),
                   static_cast<unsigned long long>(f.status.run_id), s.t_s, n);
    last_sequence = f.sequence;
    last_run = f.status.run_id;
    last_t_s = s.t_s;
  }
};

TEST(HandoffStress, CommandsHammeredWhileTheSimulationRuns) {
  const double hammer_s = 3.0;
  LoopOptions options;
  options.simulation.threads = 2;  // the core's own thread pool runs under TSan too
  options.publish_interval_s = 0;  // publish after every step: the most hand-offs
  SimulationThread sim(gui_test::small_bed(), options);
  sim.start();

  std::atomic<bool> hammering{true};
  std::atomic<std::uint64_t> pushed{0};
  const auto hammer = [&](unsigned seed) {
    std::mt19937 rng(seed);
    const MeshKind kinds[] = {MeshKind::woven, MeshKind::plate, MeshKind::bead, MeshKind::floor};
    std::uniform_real_distribution<double> freq(5, 60), amp(0.1e-3, 5e-3), u(0, 1);
    while (hammering.load()) {
      const double r = u(rng);
      if (r < 0.55) sim.push(SetVibration{freq(rng), amp(rng)});       // a slider dragged
      else if (r < 0.62) sim.push(SetMeshKind{kinds[rng() % 4]});
      else if (r < 0.66) sim.push(Reset{});
      else if (r < 0.70) sim.push(SetSeed{rng() % 1000});
      else if (r < 0.74) sim.push(StepOnce{1 + static_cast<int>(rng() % 5)});
      else if (r < 0.78) sim.push(RunTo{u(rng) * 0.01});
      else if (r < 0.82) sim.push(SetSpeedLimit{u(rng) < 0.5 ? 0.0 : 0.5});
      else if (r < 0.86) sim.push(SetCounts{5 + static_cast<int>(rng() % 10), 3 + static_cast<int>(rng() % 6)});
      else {
        sim.set_paused(u(rng) < 0.3);
        continue;
      }
      pushed.fetch_add(1);
      std::this_thread::sleep_for(std::chrono::microseconds(200 + rng() % 800));
    }
  };
  std::thread ui_a(hammer, 1u), ui_b(hammer, 2u);

  FrameChecker checker;
  const auto start = Clock::now();
  while (since(start) < hammer_s) {
    if (sim.acquire()) checker.check(sim.latest());
    else std::this_thread::yield();
  }
  hammering.store(false);
  ui_a.join();
  ui_b.join();

  // The last word: unpaused, unlimited, a plate mesh at 33 Hz / 2.2 mm.
  sim.set_paused(false);
  sim.push(SetSpeedLimit{0});
  sim.push(SetMeshKind{MeshKind::plate});
  sim.push(SetVibration{33, 2.2e-3});
  const std::uint64_t total = pushed.load() + 3;
  bool settled_on_last = false;
  const auto wait_start = Clock::now();
  while (!settled_on_last && since(wait_start) < 120) {
    if (!sim.acquire()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      continue;
    }
    const SimFrame& f = sim.latest();
    checker.check(f);
    // A run-to of the hammering may have paused the run after the unpause above; once the last
    // commands are in (their rebuild cancels any run-to), unpause again.
    if (f.status.commands_applied == total && f.status.phase == RunPhase::paused) sim.set_paused(false);
    settled_on_last = f.status.commands_applied == total && f.status.scene.mesh.kind == MeshKind::plate &&
                      f.status.scene.vibration.frequency_hz == 33 && f.status.scene.vibration.amplitude_m == 2.2e-3 &&
                      f.status.phase == RunPhase::running && f.snapshot.step > 10;
  }
  sim.stop();
  std::printf("hand-off stress: %llu commands, %llu frames taken, %llu published\n",
              static_cast<unsigned long long>(total), static_cast<unsigned long long>(checker.frames),
              static_cast<unsigned long long>(sim.published_count()));
  EXPECT_TRUE(settled_on_last) << "the last commands did not all take effect";
  EXPECT_EQ(checker.problems, 0u);
  EXPECT_GT(checker.frames, 20u);
  EXPECT_GT(total, 500u);
}

}  // namespace
}  // namespace sievelab
