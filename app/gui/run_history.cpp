#include "app/gui/run_history.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sievelab {

namespace {
// Changes closer than this in simulated time are one (a drag of a slider sends one per frame).
constexpr double kDragMerge_s = 0.05;
}  // namespace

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
    // the run that ends keeps only its last label: it is drawn grey, one entry for all
    const std::vector<RunCurve> ending = curves();
    if (current_.samples.size() > 1) {
      current_.previous = true;
      current_.name = ending.empty() ? current_.name : ending.back().name;
      previous_.push_back(std::move(current_));
      if (previous_.size() > max_previous_) previous_.erase(previous_.begin());
    }
    current_ = RunCurve{};
    marks_.clear();
    scene_ = frame.status.scene;
    run_id_ = frame.status.run_id;
  }
  const VibrationSection& now = frame.status.scene.vibration;
  const double f_hz = marks_.empty() ? scene_.vibration.frequency_hz : marks_.back().frequency_hz;
  const double a_m = marks_.empty() ? scene_.vibration.amplitude_m : marks_.back().amplitude_m;
  if (now.frequency_hz != f_hz || now.amplitude_m != a_m) {
    const double t_s = std::min(frame.status.vibration_changed_t_s, frame.snapshot.t_s);
    // a slider drag is one change: the values of its end, at the time of its start
    if (!marks_.empty() && t_s - marks_.back().t_s < kDragMerge_s) {
      marks_.back().frequency_hz = now.frequency_hz;
      marks_.back().amplitude_m = now.amplitude_m;
    } else {
      marks_.push_back({t_s, now.frequency_hz, now.amplitude_m});
    }
  }
  current_.name = run_label(scene_);
  current_.samples = frame.snapshot.curve;
  current_.cycles = frame.snapshot.cycles;  // the blocking plot's period means
}

std::vector<RunCurve> RunHistory::curves() const {
  std::vector<RunCurve> out = previous_;
  const std::vector<Sample>& all = current_.samples;
  std::size_t begin = 0;
  for (std::size_t k = 0; k <= marks_.size(); ++k) {
    const double end_t_s = k < marks_.size() ? marks_[k].t_s : INFINITY;
    std::size_t end = begin;
    while (end < all.size() && all[end].t_s < end_t_s) ++end;
    Scene scene = scene_;
    if (k > 0) {
      scene.vibration.frequency_hz = marks_[k - 1].frequency_hz;
      scene.vibration.amplitude_m = marks_[k - 1].amplitude_m;
    }
    if (end > begin) {
      RunCurve segment;
      segment.name = run_label(scene);
      segment.samples.assign(all.begin() + static_cast<std::ptrdiff_t>(begin > 0 ? begin - 1 : 0),
                             all.begin() + static_cast<std::ptrdiff_t>(end));
      // the periods whose middle lies in the segment: a change lets the period in progress
      // finish (core/sim/cycle_blocking.hpp), so one period may straddle the mark
      const double start_t_s = k > 0 ? marks_[k - 1].t_s : -INFINITY;
      for (const CycleSample& c : current_.cycles) {
        const double mid_t_s = 0.5 * (c.t_start_s + c.t_end_s);
        if (mid_t_s >= start_t_s && mid_t_s < end_t_s) segment.cycles.push_back(c);
      }
      out.push_back(std::move(segment));
    }
    begin = end;
  }
  if (out.size() == previous_.size()) {  // nothing sampled yet: the run's label alone
    RunCurve empty = current_;
    empty.samples.clear();
    out.push_back(std::move(empty));
  }
  return out;
}

}  // namespace sievelab
