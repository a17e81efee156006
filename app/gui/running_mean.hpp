// The window's smoothed wall times (the simulation loop's and the UI's readouts).
#pragma once

namespace sievelab {

// An exponential mean: each sample moves it by `weight` of the difference (about 1/weight
// samples make it up); the first sample sets it.
inline void smooth(double& mean_s, double sample_s, double weight = 1.0 / 50) {
  mean_s = mean_s == 0 ? sample_s : mean_s + (sample_s - mean_s) * weight;
}

// A step time's mean over windows of kSamples steps: each full window moves it half way to the
// window's mean (the first sets it). A window's mean is not thrown far by one step the host
// preempted (2 ms among 256 steps of 25 us adds 8 us), and a stale mean gives way within a few
// windows.
struct WindowedMean {
  static constexpr int kSamples = 256;
  double mean_s = 0;  // 0 until the first window is full
  double window_s = 0;
  int window_n = 0;
  // whether this sample completed a window
  bool add(double sample_s) {
    window_s += sample_s;
    if (++window_n < kSamples) return false;
    const double m = window_s / kSamples;
    mean_s = mean_s == 0 ? m : 0.5 * (mean_s + m);
    restart();
    return true;
  }
  void restart() { window_s = 0, window_n = 0; }
};

}  // namespace sievelab
