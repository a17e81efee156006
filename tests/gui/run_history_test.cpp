// The plots keep the previous runs (grey, behind) when a rebuild starts a new run.
#include "app/gui/run_history.hpp"

#include <gtest/gtest.h>

namespace sievelab {
namespace {

SimFrame frame(std::uint64_t sequence, std::uint64_t run, int samples, double frequency_hz = 28) {
  SimFrame f;
  f.sequence = sequence;
  f.status.run_id = run;
  f.status.scene.vibration.frequency_hz = frequency_hz;
  for (int i = 0; i < samples; ++i) {
    Sample s;
    s.t_s = 0.01 * i;
    s.residue = 1 - 0.01 * i;
    f.snapshot.curve.push_back(s);
  }
  return f;
}

TEST(RunHistory, ANewRunMovesTheOldCurveToThePreviousRuns) {
  RunHistory history(2);
  history.update(frame(1, 1, 3));
  history.update(frame(2, 1, 5, 36));  // a live slider change: same run, longer curve
  ASSERT_EQ(history.curves().size(), 1u);
  EXPECT_EQ(history.curves()[0].samples.size(), 5u);
  EXPECT_FALSE(history.curves()[0].previous);
  EXPECT_NE(history.curves()[0].name.find("F = 36 Hz"), std::string::npos) << history.curves()[0].name;

  history.update(frame(3, 2, 1));  // reset: run 2 starts at t = 0
  const auto curves = history.curves();
  ASSERT_EQ(curves.size(), 2u);
  EXPECT_TRUE(curves[0].previous);
  EXPECT_EQ(curves[0].samples.size(), 5u);
  EXPECT_FALSE(curves[1].previous);
  EXPECT_EQ(curves[1].samples.size(), 1u);
  // and the plot draws the previous run grey, the current one in colour
  const PlotSpec spec = residue_time_plot(curves);
  ASSERT_EQ(spec.series.size(), 2u);
  EXPECT_TRUE(spec.series[0].previous);
  EXPECT_FALSE(spec.series[1].previous);
}

TEST(RunHistory, KeepsAtMostTheNewestPreviousRunsAndSkipsEmptyOnes) {
  RunHistory history(2);
  for (std::uint64_t run = 1; run <= 4; ++run) history.update(frame(run, run, 2 + static_cast<int>(run)));
  history.update(frame(5, 5, 1));  // only its t = 0 sample: not kept when run 6 starts
  history.update(frame(6, 6, 1));
  const auto curves = history.curves();
  ASSERT_EQ(history.previous_count(), 2u);
  EXPECT_EQ(curves[0].samples.size(), 5u);  // run 3
  EXPECT_EQ(curves[1].samples.size(), 6u);  // run 4
  history.clear_previous();
  EXPECT_EQ(history.curves().size(), 1u);
}

}  // namespace
}  // namespace sievelab
