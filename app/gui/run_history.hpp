// The curves of this session's runs: the run in progress (from the newest snapshot) and the
// previous ones, kept when a rebuild starts a new run and drawn grey behind it for comparison.
// A live change of F or A within a run is a ChangeMark: the run's curve is cut there into
// segments, each with its own legend label (its own F and A), and the plots draw a vertical
// line at the mark. (A mesh or size change rebuilds: a new run, its label naming the mesh.)
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "app/gui/sim_loop.hpp"
#include "render/plot_presets.hpp"

namespace sievelab {

// "woven, F = 28 Hz, A = 1.5 mm, 7/10.5 mm, seed 1": what a legend entry says of a run.
std::string run_label(const Scene& scene);

struct ChangeMark {
  double t_s = 0;  // simulated time of the change (SimStatus::vibration_changed_t_s)
  double frequency_hz = 0, amplitude_m = 0;
};

class RunHistory {
 public:
  explicit RunHistory(std::size_t max_previous = 8) : max_previous_(max_previous) {}

  // Takes the newest frame: a new run_id moves the run in progress to the previous runs
  // (when it has more than its t = 0 sample).
  void update(const SimFrame& frame);
  void clear_previous() { previous_.clear(); }

  // Previous runs first (grey, behind), then the run in progress, one curve per segment
  // between its change marks (each segment starts at the last sample before its mark, so the
  // curve stays joined).
  std::vector<RunCurve> curves() const;
  // The live changes of the run in progress, in time order.
  const std::vector<ChangeMark>& marks() const { return marks_; }
  std::size_t previous_count() const { return previous_.size(); }

 private:
  std::size_t max_previous_;
  std::vector<RunCurve> previous_;
  RunCurve current_;
  Scene scene_;                     // of the run in progress, as first seen
  std::vector<ChangeMark> marks_;   // of the run in progress
  std::uint64_t run_id_ = 0;
};

}  // namespace sievelab
