// The window's smoothed wall times (the simulation loop's and the UI's readouts).
#pragma once

namespace sievelab {

// An exponential mean: each sample moves it by `weight` of the difference (about 1/weight
// samples make it up); the first sample sets it.
inline void smooth(double& mean_s, double sample_s, double weight = 1.0 / 50) {
  mean_s = mean_s == 0 ? sample_s : mean_s + (sample_s - mean_s) * weight;
}

}  // namespace sievelab
