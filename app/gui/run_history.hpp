// The curves of this session's runs: the run in progress (from the newest snapshot) and the
// previous ones, kept when a rebuild starts a new run and drawn grey behind it for comparison.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "app/gui/sim_loop.hpp"
#include "render/plot_presets.hpp"

namespace sievelab {

// "woven, F = 28 Hz, A = 1.5 mm, 7/10.5 mm, seed 1": what a legend entry says of a run.
std::string run_label(const Scene& scene);

class RunHistory {
 public:
  explicit RunHistory(std::size_t max_previous = 8) : max_previous_(max_previous) {}

  // Takes the newest frame: a new run_id moves the run in progress to the previous runs
  // (when it has more than its t = 0 sample).
  void update(const SimFrame& frame);
  void clear_previous() { previous_.clear(); }

  // Previous runs first (grey, behind), the run in progress last.
  std::vector<RunCurve> curves() const;
  std::size_t previous_count() const { return previous_.size(); }

 private:
  std::size_t max_previous_;
  std::vector<RunCurve> previous_;
  RunCurve current_;
  std::uint64_t run_id_ = 0;
};

}  // namespace sievelab
