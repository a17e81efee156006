// How far apart the window's frames start. At most --fps a second; while the run steps, also
// far enough apart that drawing costs the stepping at most --draw-cost of its speed, but at
// least --min-fps a second (docs/window.md, "The window and the simulation share the cores").
//
// During a frame a step takes t1 (the simulation thread alone), between frames tn (all
// threads). With a share s of the wall time in frames the stepping's rate is s/t1 + (1 - s)/tn,
// the pooled rate times 1 - s (1 - tn/t1); it loses at most `cost` of it when
// s <= cost / (1 - tn/t1). Where the pool gains little (one thread, a host that runs the two
// vCPUs unevenly) frames cost little and the cap alone holds them.
#pragma once
#include <algorithm>

namespace sievelab {

struct FramePacing {
  double fps = 30;         // the cap
  double draw_cost = 0.1;  // the largest fraction of the stepping's speed that frames may cost
  double min_fps = 10;     // ... but frames at least this often
};

// The share of the wall time frames may take while the pool's step is not measured yet, or is
// due to be measured again (thread_choice.hpp), but the lone thread's is (more than one
// thread): gaps between frames, where the pool can show what it gains (it is measured only
// there).
constexpr double kShareUntilPoolMeasured = 0.5;

// The largest share of the wall time frames may take; 1 while the lone thread's step time is
// unknown (0: one thread, or nothing stepped yet).
inline double frame_share_limit(double solo_step_s, double pooled_step_s, double cost, bool pool_remeasure = false) {
  if (solo_step_s <= 0) return 1;
  if (pooled_step_s <= 0 || pool_remeasure) return kShareUntilPoolMeasured;
  const double gain = 1 - pooled_step_s / solo_step_s;
  return gain <= cost ? 1 : cost / gain;
}

// The wall time from one frame's start to the next's, for frames that take draw_s to draw.
inline double frame_period_s(const FramePacing& p, bool stepping, double draw_s, double solo_step_s,
                             double pooled_step_s, bool pool_remeasure = false) {
  const double cap_s = 1.0 / p.fps;
  if (!stepping) return cap_s;
  const double spaced_s = draw_s / frame_share_limit(solo_step_s, pooled_step_s, p.draw_cost, pool_remeasure);
  return std::max(cap_s, std::min(spaced_s, 1.0 / p.min_fps));
}

}  // namespace sievelab
