// The simulation thread: runs a SimulationLoop until exit. The UI pushes commands, flips the
// pause atomic and takes the newest SimFrame; it never waits for a step (only stop() joins; a
// settle in progress stops at its next step, as it does on cancel_settling()).
#pragma once
#include <memory>
#include <thread>

#include "app/gui/sim_loop.hpp"

namespace sievelab {

class SimulationThread {
 public:
  SimulationThread(Scene scene, LoopOptions options, bool start_paused = false);
  ~SimulationThread();  // stop()
  SimulationThread(const SimulationThread&) = delete;
  SimulationThread& operator=(const SimulationThread&) = delete;

  void start();
  void stop();  // asks the loop to exit and joins; idempotent

  void push(Command command) { commands_.push(std::move(command)); }
  void set_paused(bool paused) {
    control_.paused.store(paused);
    commands_.wake();
  }
  bool paused() const { return control_.paused.load(); }
  // Stops the bed's settling at its next step (the run is then stopped: Reset settles again).
  void cancel_settling() { control_.cancel_settle.store(true); }
  // Around a frame, from its events to its swap (LoopControl::frame_drawing): the steps meanwhile use one core.
  void set_frame_drawing(bool drawing) { control_.frame_drawing.store(drawing, std::memory_order_relaxed); }

  // UI side of the triple buffer: true when a newer frame was taken.
  bool acquire() { return frames_.acquire(); }
  const SimFrame& latest() const { return frames_.front(); }
  std::uint64_t published_count() const { return frames_.published_count(); }

 private:
  void run();
  CommandQueue commands_;
  SnapshotExchange frames_;
  LoopControl control_;
  std::unique_ptr<SimulationLoop> loop_;  // touched only by the thread once started
  std::thread thread_;
};

}  // namespace sievelab
