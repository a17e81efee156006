// What the window asks of the simulation thread. Commands are queued by the UI and applied
// by the simulation thread between two steps, never during one; pause and exit are atomics
// of the thread (sim_thread.hpp), not commands, so that they act even while a queue drains.
#pragma once
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <variant>
#include <vector>

#include "core/model/scene.hpp"

namespace sievelab {

// Live: takes effect at the next step, the mesh's motion stays continuous.
struct SetVibration {
  double frequency_hz = 28;
  double amplitude_m = 1.5e-3;
};
// Scene edits: each rebuilds the simulation (a new run, settled again) from the edited scene.
struct SetMeshKind { MeshKind kind = MeshKind::woven; };
struct SetSizePair { double small_diameter_m = 7e-3, large_diameter_m = 10.5e-3; };
struct SetCounts { int small_count = 281, large_count = 563; };
struct SetArrangement { Arrangement arrangement = Arrangement::random; };
struct SetSeed { std::uint64_t seed = 1; };
struct SetTimeStep { double dt_s = 1e-5; bool dt_auto = false; };
struct LoadScene { Scene scene; };  // a file or a preset, already read and validated
struct Reset {};                    // the same scene again, from the start
// Run control.
struct StepOnce { int steps = 1; };      // while paused
struct RunTo { double t_s = 0; };        // run (even when paused) until t_s, then pause
struct SetSpeedLimit { double max_real_time_factor = 0; };  // 0: as fast as it goes

using Command = std::variant<SetVibration, SetMeshKind, SetSizePair, SetCounts, SetArrangement, SetSeed,
                             SetTimeStep, LoadScene, Reset, StepOnce, RunTo, SetSpeedLimit>;

// True for the commands that rebuild the simulation.
inline bool rebuilds_simulation(const Command& c) {
  return std::holds_alternative<SetMeshKind>(c) || std::holds_alternative<SetSizePair>(c) ||
         std::holds_alternative<SetCounts>(c) || std::holds_alternative<SetArrangement>(c) ||
         std::holds_alternative<SetSeed>(c) || std::holds_alternative<SetTimeStep>(c) ||
         std::holds_alternative<LoadScene>(c) || std::holds_alternative<Reset>(c);
}

// Many producers (UI, tests), one consumer (the simulation thread). The lock is held only to
// move commands in or out, never while a command is applied or a step runs.
class CommandQueue {
 public:
  void push(Command command) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      commands_.push_back(std::move(command));
      ++pushed_;
    }
    ready_.notify_one();
  }

  // Everything queued so far, in order; empty when nothing is.
  std::vector<Command> take_all() {
    std::vector<Command> out;
    std::lock_guard<std::mutex> lock(mutex_);
    out.reserve(commands_.size());
    for (Command& c : commands_) out.push_back(std::move(c));
    commands_.clear();
    return out;
  }

  // Sleeps until a command is queued, wake() is called, or the timeout passes (the paused
  // simulation thread idles here instead of spinning).
  void wait_for(std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    ready_.wait_for(lock, timeout, [&] { return !commands_.empty() || woken_; });
    woken_ = false;
  }
  void wake() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      woken_ = true;
    }
    ready_.notify_one();
  }

  std::size_t size() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return commands_.size();
  }
  std::uint64_t pushed_count() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return pushed_;
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<Command> commands_;
  std::uint64_t pushed_ = 0;
  bool woken_ = false;
};

}  // namespace sievelab
