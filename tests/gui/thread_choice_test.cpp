// One thread or the pool, step by step (app/gui/thread_choice.hpp), fed step times as the
// loop measures them: the pool counted only between frames past its warm-up, a pool measured
// slower kept off the steps between frames, and measured again after a while, in gaps the
// window leaves for it.
#include "app/gui/thread_choice.hpp"

#include <gtest/gtest.h>

#include "app/gui/frame_pacing.hpp"

namespace sievelab {
namespace {

constexpr int kWindow = WindowedMean::kSamples;

// n steps with a frame being drawn or not, each taking step_s whichever way it runs; how many
// ran alone
int take_steps(ThreadChoice& c, int n, bool frame_drawing, double solo_s, double pooled_s) {
  int alone = 0;
  for (int i = 0; i < n; ++i) {
    const bool solo = c.solo(frame_drawing);
    c.note(solo, frame_drawing, solo ? solo_s : pooled_s);
    alone += solo;
  }
  return alone;
}

TEST(WindowedMean, OnePreemptedStepMovesAWindowOnlyByItsShare) {
  WindowedMean m;
  for (int i = 0; i < kWindow - 1; ++i) EXPECT_FALSE(m.add(25e-6));
  EXPECT_EQ(m.mean_s, 0);  // not a whole window yet
  EXPECT_TRUE(m.add(2e-3));
  EXPECT_NEAR(m.mean_s, 25e-6 + (2e-3 - 25e-6) / kWindow, 1e-12);  // +7.7 us, not 2 ms
  for (int i = 0; i < kWindow; ++i) m.add(25e-6);
  EXPECT_NEAR(m.mean_s, 0.5 * (25e-6 + (2e-3 - 25e-6) / kWindow) + 0.5 * 25e-6, 1e-12);  // half way
}

TEST(ThreadChoice, FramesStepAloneAndThePoolCountsPastItsWarmup) {
  ThreadChoice c;
  EXPECT_EQ(take_steps(c, kWindow, /*frame_drawing=*/true, 40e-6, 22e-6), kWindow);
  EXPECT_NEAR(c.solo_step_s(), 40e-6, 1e-15);
  EXPECT_EQ(c.pooled_step_s(), 0);
  // between frames: the pool, its first kPoolWarmupSteps not counted
  EXPECT_EQ(take_steps(c, static_cast<int>(ThreadChoice::kPoolWarmupSteps) + kWindow - 1, false, 40e-6, 22e-6), 0);
  EXPECT_EQ(c.pooled_step_s(), 0);
  EXPECT_EQ(take_steps(c, 1, false, 40e-6, 22e-6), 0);
  EXPECT_NEAR(c.pooled_step_s(), 22e-6, 1e-15);
  EXPECT_FALSE(c.pool_loses());
  EXPECT_FALSE(c.remeasuring());
}

// The trap this guards against: a pool once measured slower kept every step between frames on
// one thread, its frames back to back, so it was never measured again.
TEST(ThreadChoice, APoolMeasuredSlowerIsMeasuredAgainInGapsTheWindowLeaves) {
  ThreadChoice c;
  take_steps(c, kWindow, true, 40e-6, 0);
  take_steps(c, static_cast<int>(ThreadChoice::kPoolWarmupSteps) + kWindow, false, 40e-6, 90e-6);  // a slow stretch
  ASSERT_TRUE(c.pool_loses());
  // frames back to back with gaps of 50 steps: one thread throughout, until the pool is due
  int alone = 0, steps = 0;
  for (bool frame = true; !c.remeasuring() && steps < 4 * static_cast<int>(ThreadChoice::kRemeasureAfterSteps); frame = !frame) {
    const int n = frame ? 400 : 50;
    alone += take_steps(c, n, frame, 40e-6, 22e-6);
    steps += n;
  }
  ASSERT_TRUE(c.remeasuring());
  EXPECT_EQ(alone, steps);  // the pool lost: no step on it before the remeasure
  // the window paces a pool being remeasured as one not measured: frames at most half the time
  EXPECT_DOUBLE_EQ(frame_share_limit(c.solo_step_s(), c.pooled_step_s(), 0.1, c.remeasuring()), kShareUntilPoolMeasured);
  // in the gap the pool runs and is measured at its speed now: it wins, and keeps the steps
  const int gap = static_cast<int>(ThreadChoice::kPoolWarmupSteps) + kWindow;
  EXPECT_EQ(take_steps(c, gap, false, 40e-6, 22e-6), 0);
  EXPECT_FALSE(c.remeasuring());
  EXPECT_NEAR(c.pooled_step_s(), 0.5 * (90e-6 + 22e-6), 1e-12);  // half way from the stale one
  EXPECT_TRUE(c.pool_loses());  // 56 us: still slower, so measured again later ...
  alone = steps = 0;
  while (!c.remeasuring() && steps < 4 * static_cast<int>(ThreadChoice::kRemeasureAfterSteps)) {
    alone += take_steps(c, 50, false, 40e-6, 22e-6);
    steps += 50;
  }
  ASSERT_TRUE(c.remeasuring());
  take_steps(c, gap, false, 40e-6, 22e-6);
  EXPECT_FALSE(c.pool_loses());  // ... and then found faster (39 us)
  EXPECT_EQ(take_steps(c, 1000, false, 40e-6, 22e-6), 0);
}

TEST(ThreadChoice, APoolThatReallyLosesStaysOffTheStepsMostOfTheTime) {
  ThreadChoice c;
  take_steps(c, kWindow, true, 30e-6, 0);
  take_steps(c, static_cast<int>(ThreadChoice::kPoolWarmupSteps) + kWindow, false, 30e-6, 45e-6);
  ASSERT_TRUE(c.pool_loses());
  const int n = 20 * static_cast<int>(ThreadChoice::kRemeasureAfterSteps);
  const int alone = take_steps(c, n, false, 30e-6, 45e-6);
  EXPECT_TRUE(c.pool_loses());
  // each remeasure costs warm-up and a window of pooled steps per kRemeasureAfterSteps
  const double pooled_share = 1.0 - static_cast<double>(alone) / n;
  EXPECT_GT(pooled_share, 0.0);
  EXPECT_LT(pooled_share, 1.5 * (ThreadChoice::kPoolWarmupSteps + kWindow) / static_cast<double>(ThreadChoice::kRemeasureAfterSteps));
}

}  // namespace
}  // namespace sievelab
