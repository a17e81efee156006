#include "app/gui/run_history.hpp"

#include <cstdio>

namespace sievelab {

std::string run_label(const Scene& s) {
  char text[160];
  std::snprintf(text, sizeof text, "%s, F = %.3g Hz, A = %.3g mm, %.3g/%.3g mm, seed %llu", to_string(s.mesh.kind),
                s.vibration.frequency_hz, s.vibration.amplitude_m * 1e3, s.particles.small_diameter_m * 1e3,
                s.particles.large_diameter_m * 1e3, static_cast<unsigned long long>(s.particles.seed));
  return text;
}

void RunHistory::update(const SimFrame& frame) {
  if (frame.sequence == 0) return;
  if (frame.status.run_id != run_id_) {
    if (current_.samples.size() > 1) {
      current_.previous = true;
      previous_.push_back(std::move(current_));
      if (previous_.size() > max_previous_) previous_.erase(previous_.begin());
    }
    current_ = RunCurve{};
    run_id_ = frame.status.run_id;
  }
  current_.name = run_label(frame.status.scene);
  current_.samples = frame.snapshot.curve;
  current_.cycles = frame.snapshot.cycles;  // the blocking plot's period means
}

std::vector<RunCurve> RunHistory::curves() const {
  std::vector<RunCurve> out = previous_;
  out.push_back(current_);
  return out;
}

}  // namespace sievelab
