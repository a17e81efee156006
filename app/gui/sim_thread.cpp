#include "app/gui/sim_thread.hpp"

#include <algorithm>
#include <chrono>

namespace sievelab {

SimulationThread::SimulationThread(Scene scene, LoopOptions options, bool start_paused)
    : loop_(std::make_unique<SimulationLoop>(std::move(scene), options, commands_, frames_, control_)) {
  control_.paused.store(start_paused);
}

SimulationThread::~SimulationThread() { stop(); }

void SimulationThread::start() {
  if (thread_.joinable()) return;
  thread_ = std::thread([this] { run(); });
}

void SimulationThread::stop() {
  control_.exit.store(true);
  commands_.wake();
  if (thread_.joinable()) thread_.join();
}

void SimulationThread::run() {
  using namespace std::chrono;
  if (control_.exit.load()) return;
  loop_->start();
  while (!control_.exit.load()) {
    const SimulationLoop::Tick tick = loop_->tick();
    if (tick.stepped) continue;
    if (tick.throttle_s > 0) {
      // Ahead of the speed limit: sleep, but never so long that a command waits for it.
      const auto nap = duration<double>(std::min(tick.throttle_s, 0.02));
      std::this_thread::sleep_for(duration_cast<microseconds>(nap));
    } else {
      commands_.wait_for(milliseconds(20));  // paused, stopped or failed: idle until asked
    }
  }
}

}  // namespace sievelab
