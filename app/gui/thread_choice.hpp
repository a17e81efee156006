// Whether each of the window's steps runs on the simulation thread alone or on all the pool's
// threads, from the step times it measures of each; the frames are spaced from the same two
// times (frame_pacing.hpp). Plain logic, no clock: the loop (sim_loop.cpp) feeds it the times.
//
// One thread while a frame is drawn, so that a software renderer has the other core. Between
// frames the pool, unless it has been measured slower than one thread (a host that runs the
// two vCPUs unevenly): then one thread there too, and kRemeasureAfterSteps steps later the pool
// is measured again. That measurement needs time between frames, which a losing pool's
// frames do not leave (they come back to back, frame_pacing.hpp), so while it is due
// remeasuring() asks the window to space its frames as for an unmeasured pool: otherwise one
// slow measurement (the first frames' shader compiles, a preempted stretch) would keep the
// window on one thread for the rest of the run.
#pragma once
#include <cstdint>

#include "app/gui/running_mean.hpp"

namespace sievelab {

class ThreadChoice {
 public:
  // the pooled steps after a frame or after steps on one thread that are not counted: the
  // workers wake and the caches fill again after the renderer (up to half as long again)
  static constexpr std::uint32_t kPoolWarmupSteps = 100;
  // steps after the pool was measured slower before it is measured again: about 0.15 s of the
  // default scene, within which a 0.5 s run finds a pool that one slow stretch made look slower;
  // where it really is slower the remeasures cost under a tenth of the steps at its speed
  static constexpr std::uint64_t kRemeasureAfterSteps = 4096;

  // Whether the next step runs on one thread; frame_drawing: whether a frame is being drawn.
  bool solo(bool frame_drawing) {
    const bool loses = pool_loses();
    if (!loses) {
      settle_pool();
    } else if (!remeasure_ && ++steps_since_measured_ >= kRemeasureAfterSteps) {
      remeasure_ = true;
      pooled_.restart();  // a window of fresh steps only
    }
    const bool alone = frame_drawing || (loses && !remeasure_);
    pooled_in_a_row_ = alone ? 0 : pooled_in_a_row_ + 1;
    return alone;
  }

  // The step just taken, step_s long, alone as solo() said; frame_drawing: whether a frame was
  // being drawn as it ended (a pooled step that a frame began during is not counted).
  void note(bool alone, bool frame_drawing, double step_s) {
    if (alone) {
      solo_.add(step_s);
    } else if (pooled_in_a_row_ > kPoolWarmupSteps && !frame_drawing && pooled_.add(step_s)) {
      settle_pool();
    }
  }

  double solo_step_s() const { return solo_.mean_s; }      // 0 until measured
  double pooled_step_s() const { return pooled_.mean_s; }  // 0 until measured
  bool pool_loses() const { return solo_.mean_s > 0 && pooled_.mean_s > solo_.mean_s; }
  // whether the pool is due to be measured again: the window leaves gaps between frames
  bool remeasuring() const { return remeasure_; }

 private:
  // the pool's time is current: no remeasure due, the count to the next starts again
  void settle_pool() { remeasure_ = false, steps_since_measured_ = 0; }

  WindowedMean solo_, pooled_;
  std::uint32_t pooled_in_a_row_ = 0;
  std::uint64_t steps_since_measured_ = 0;
  bool remeasure_ = false;
};

}  // namespace sievelab
