// The simulation side of the window: owns the Simulation, applies the queued commands between
// steps, steps, samples the diagnostics on the scene's output.every_s grid and publishes a
// SimFrame (an immutable Snapshot plus the run's status) through the triple buffer.
//
// SimulationLoop is synchronous (tests drive it tick by tick); SimulationThread (sim_thread.hpp)
// runs it on a thread of its own. Nothing here knows about GL or ImGui.
#pragma once
#include <array>
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "app/gui/command_queue.hpp"
#include "app/gui/snapshot_exchange.hpp"
#include "app/gui/thread_choice.hpp"
#include "core/sim/simulation.hpp"

namespace sievelab {

enum class RunPhase : std::uint8_t {
  building,  // constructing the bed
  settling,  // falling onto the closed shutter (Simulation::settle)
  running,
  paused,
  stopped,   // a stability guard stopped the run: reset or change the scene
  failed,    // no simulation: the first scene was refused
};
const char* to_string(RunPhase phase);

// What the window shows besides the snapshot. Plain data, copied at each publication.
struct SimStatus {
  std::uint64_t run_id = 0;              // +1 at every rebuild (reset, scene edit)
  RunPhase phase = RunPhase::building;
  Scene scene;                           // of the run in progress, with the live vibration targets
  TimeStepReport time_step;
  double max_real_time_factor = 0;       // the speed limit; 0: none
  double run_to_s = -1;                  // an active "run to t" target, < 0 when none
  // Rates over the last ~0.5 s of stepping (pauses excluded, speed-limit sleeps included).
  double steps_per_second = 0;
  double real_time_factor = 0;           // simulated seconds per wall second
  // Totals of this run's stepping (no settling, no pauses): the run's average rates.
  double run_wall_s = 0;
  double run_sim_s = 0;
  std::uint64_t run_steps = 0;
  double settle_wall_s = 0;              // how long this run's settling took (so far, while settling)
  double vibration_changed_t_s = 0;      // simulated time of the last live change of F or A
  // The energy ledger at the publication (core/sim/simulation.hpp EnergyLedger): the residual
  // is what an exact integration would keep at 0, judged against the bed's energy scale
  // (kinetic + |potential| + elastic + work in).
  double energy_residual_j = 0, energy_scale_j = 0;
  // Wall time per call of what the loop calls, smoothed over ~50 calls: Simulation::step, the
  // diagnostics sample, and the snapshot copy of a publication.
  double step_wall_s = 0, sample_wall_s = 0, snapshot_wall_s = 0;
  // With more than one thread: the mean step on the loop's thread alone (while the window draws a
  // frame, LoopControl::frame_drawing) and on all of them; 0 until measured. What the window's
  // frames cost the stepping follows from the two (app/gui/frame_pacing.hpp).
  double solo_step_wall_s = 0, pooled_step_wall_s = 0;
  // The pool measured slower is due to be measured again: the window leaves time between its
  // frames for that, as while the pool is not measured (app/gui/thread_choice.hpp).
  bool pool_remeasure = false;
  // This run's steps of each kind and the wall time inside them (the loop's own work between
  // steps is the rest of run_wall_s).
  std::uint64_t run_solo_steps = 0, run_pooled_steps = 0;
  double run_solo_wall_s = 0, run_pooled_wall_s = 0;
  // The step's stages (core/sim/stage_times.hpp): the mean wall time per step of each over the
  // steps since the publication before (stage_mean_steps of them, at least 50: fewer are
  // carried over to the next publication, and the means before them are kept meanwhile).
  std::array<double, kStageCount> stage_mean_s{};
  std::uint64_t stage_mean_steps = 0;
  SettleProgress settle;                 // while settling: how far it has come (core/sim/simulation.hpp)
  std::vector<std::string> warnings;     // the simulation's
  std::string error;                     // the last refused command or the stability stop; "" if none
  std::uint64_t commands_applied = 0;    // over the loop's life
};

struct SimFrame {
  Snapshot snapshot;
  SimStatus status;
  std::uint64_t sequence = 0;  // 1 for the first publication; 0: nothing published yet
};

using SnapshotExchange = TripleBuffer<SimFrame>;

// Pause and exit: atomics shared by the UI and the simulation thread.
// cancel_settle: the window's Cancel while the bed settles (settling runs inside one tick, so a
// command would wait for it); it and exit stop settling at its next step.
struct LoopControl {
  std::atomic<bool> paused{false};
  std::atomic<bool> exit{false};
  std::atomic<bool> cancel_settle{false};
  // Set by the UI while it makes a frame: the steps meanwhile run on the simulation thread
  // alone (Simulation::set_solo_stepping), so that the renderer has the other cores; a software
  // GL renderer (llvmpipe) rasterises on threads of its own. The step's passes end at barriers
  // over two blocks, and a worker that a frame pushes off its core in mid-pass holds the
  // barrier up for as long: beside a busy llvmpipe, two threads step slower than one. Taking
  // turns instead, the stepping has every core between frames and one during them (and one
  // between frames too where the pool is measured slower: app/gui/thread_choice.hpp).
  std::atomic<bool> frame_drawing{false};
};

struct LoopOptions {
  SimulationOptions simulation;
  double publish_interval_s = 1.0 / 60;  // at most this often while running (a copy costs ~0.1 ms)
  std::string bed_cache_dir;             // app/cache/bed_cache.hpp (empty: every bed settles)
};

class SimulationLoop {
 public:
  SimulationLoop(Scene scene, LoopOptions options, CommandQueue& commands, SnapshotExchange& frames,
                 LoopControl& control);
  ~SimulationLoop();

  // Builds and settles the first run, then publishes. False (phase failed, error set and
  // published) when the scene is refused.
  bool start();

  struct Tick {
    bool stepped = false;
    double throttle_s = 0;  // > 0: ahead of the speed limit by this much; sleep, then tick again
  };
  // Applies the queued commands, then takes one step when the run goes on (not paused, or a
  // single step or a run-to is pending) and the speed limit allows it.
  Tick tick();

  // Publishes the present state now (also done by tick() when due).
  void publish();

  const SimStatus& status() const { return status_; }
  // The live simulation, for tests on the loop's own thread only (nullptr when none).
  const Simulation* simulation() const { return sim_.get(); }

 private:
  using Clock = std::chrono::steady_clock;
  void apply(const Command& command, Scene& next, bool& rebuild);
  bool rebuild(const Scene& scene);
  void step_once();
  bool solo_step();  // whether this step runs on the loop's thread alone (threads_)
  void note_step_time(bool solo, double step_s);  // into threads_ and the status's step times
  void sample();
  void note_stretch_break();
  void take_stage_means();
  RunPhase running_phase() const;

  Scene scene_;
  LoopOptions options_;
  CommandQueue& commands_;
  SnapshotExchange& frames_;
  LoopControl& control_;
  std::unique_ptr<Simulation> sim_;
  SimStatus status_;
  std::uint64_t sequence_ = 0;
  std::uint64_t next_sample_ = 1;   // index k of the next sample at k * every_s
  int steps_pending_ = 0;           // single steps asked for while paused
  bool was_paused_ = false;         // the pause state the last publication showed
  // timing of the stepping stretch (since the last pause, rebuild or limit change)
  bool in_stretch_ = false;
  ThreadChoice threads_;  // one thread or all, step by step
  Clock::time_point last_step_wall_{}, last_publish_wall_{}, window_start_wall_{}, limit_anchor_wall_{};
  double limit_anchor_sim_s_ = 0, window_sim_start_s_ = 0;
  std::uint64_t window_steps_ = 0;
};

}  // namespace sievelab
