// The window's frame spacing (app/gui/frame_pacing.hpp): the cap when nothing steps or the
// pool gains nothing, frames spaced so that they cost the stepping at most draw_cost of its
// speed, and never fewer than min_fps.
#include "app/gui/frame_pacing.hpp"

#include <gtest/gtest.h>

namespace sievelab {
namespace {

// The stepping's speed, as a fraction of the pooled speed, with frames a share s of the time:
// steps of t1 during frames, of tn between them.
double stepping_fraction(double s, double t1, double tn) { return (s / t1 + (1 - s) / tn) * tn; }

TEST(FramePacing, PausedOrUnmeasuredFramesComeAtTheCap) {
  const FramePacing p{30, 0.1, 10};
  EXPECT_DOUBLE_EQ(frame_period_s(p, /*stepping=*/false, 0.040, 30e-6, 17e-6), 1.0 / 30);
  EXPECT_DOUBLE_EQ(frame_share_limit(0, 17e-6, 0.1), 1.0);  // not measured yet (or one thread)
  EXPECT_DOUBLE_EQ(frame_share_limit(0, 0, 0.1), 1.0);
}

// Frames back to back leave the pool no time between them to be measured in: until it is,
// they take at most half the wall time.
TEST(FramePacing, AnUnmeasuredPoolGetsGapsToBeMeasuredIn) {
  const FramePacing p{30, 0.1, 2};
  EXPECT_DOUBLE_EQ(frame_share_limit(30e-6, 0, 0.1), kShareUntilPoolMeasured);
  EXPECT_DOUBLE_EQ(frame_period_s(p, true, 0.040, 30e-6, 0), 0.040 / kShareUntilPoolMeasured);
  EXPECT_DOUBLE_EQ(frame_period_s(p, true, 0.010, 30e-6, 0), 1.0 / 30);  // cheap frames: the cap
}

TEST(FramePacing, APoolThatGainsLittleLeavesTheFramesAtTheCap) {
  const FramePacing p{30, 0.1, 10};
  // the pool slower than one thread, or faster by less than the cost: frames cost at most that
  EXPECT_DOUBLE_EQ(frame_share_limit(28e-6, 40e-6, 0.1), 1.0);
  EXPECT_DOUBLE_EQ(frame_share_limit(28e-6, 26e-6, 0.1), 1.0);
  EXPECT_DOUBLE_EQ(frame_period_s(p, true, 0.020, 28e-6, 26e-6), 1.0 / 30);
}

TEST(FramePacing, FramesAreSpacedToCostTheStepsAtMostDrawCost) {
  const FramePacing p{30, 0.1, 2};
  const double t1 = 29e-6, tn = 17e-6, draw_s = 0.040;
  const double period_s = frame_period_s(p, true, draw_s, t1, tn);
  const double share = draw_s / period_s;
  EXPECT_NEAR(stepping_fraction(share, t1, tn), 0.9, 1e-12);  // exactly the allowed cost
  EXPECT_GT(period_s, 1.0 / 30);
  // a dearer frame is spaced further out, for the same cost
  EXPECT_NEAR(frame_period_s(p, true, 2 * draw_s, t1, tn), 2 * period_s, 1e-12);
}

TEST(FramePacing, NeverFewerThanMinFps) {
  const FramePacing p{30, 0.1, 10};
  // the spacing the cost asks for (0.040 / 0.24 = 0.17 s) is longer than 1 / min_fps
  EXPECT_DOUBLE_EQ(frame_period_s(p, true, 0.040, 29e-6, 17e-6), 0.1);
  // and min_fps above the cap leaves the cap
  EXPECT_DOUBLE_EQ(frame_period_s({30, 0.1, 60}, true, 0.040, 29e-6, 17e-6), 1.0 / 30);
}

}  // namespace
}  // namespace sievelab
