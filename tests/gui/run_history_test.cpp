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

namespace sievelab {
namespace {

// A live change of F and A cuts the run's curve where the simulation made it (not where the
// UI first saw it): each segment keeps its own label, and the plots get the mark.
TEST(RunHistory, ALiveChangeIsMarkedAndEachSegmentKeepsItsLabel) {
  RunHistory history;
  SimFrame f = frame(1, 1, 10);  // samples at 0 .. 0.09 s, F = 28 Hz
  f.status.scene.vibration.amplitude_m = 1.5e-3;
  f.snapshot.t_s = 0.05;
  history.update(f);
  f.sequence = 2;
  f.snapshot.t_s = 0.07;                        // the UI sees it later ...
  f.status.vibration_changed_t_s = 0.045;       // ... than the simulation made it
  f.status.scene.vibration.frequency_hz = 40;
  f.status.scene.vibration.amplitude_m = 2.5e-3;
  history.update(f);
  f.sequence = 3;
  f.status.vibration_changed_t_s = 0.06;        // the same drag of the slider, 15 ms on
  f.status.scene.vibration.amplitude_m = 2.0e-3;
  history.update(f);
  ASSERT_EQ(history.marks().size(), 1u);
  EXPECT_DOUBLE_EQ(history.marks()[0].t_s, 0.045);
  EXPECT_DOUBLE_EQ(history.marks()[0].frequency_hz, 40);
  EXPECT_DOUBLE_EQ(history.marks()[0].amplitude_m, 2.0e-3);
  const auto curves = history.curves();
  ASSERT_EQ(curves.size(), 2u);
  EXPECT_NE(curves[0].name.find("F = 28 Hz, A = 1.5 mm"), std::string::npos) << curves[0].name;
  EXPECT_NE(curves[1].name.find("F = 40 Hz, A = 2 mm"), std::string::npos) << curves[1].name;
  EXPECT_DOUBLE_EQ(curves[0].samples.back().t_s, 0.04);   // before the change
  EXPECT_DOUBLE_EQ(curves[1].samples.front().t_s, 0.04);  // joined to the first segment
  EXPECT_DOUBLE_EQ(curves[1].samples.back().t_s, 0.09);

  history.update(frame(4, 2, 3));  // a reset: the marks were the old run's
  EXPECT_TRUE(history.marks().empty());
  ASSERT_EQ(history.curves().size(), 2u);
  EXPECT_NE(history.curves()[0].name.find("F = 40 Hz"), std::string::npos);  // the old run, by its last label
}

}  // namespace
}  // namespace sievelab

namespace sievelab {
namespace {

// The blocking plot's period means reach the window: each segment between live changes carries
// the periods whose middle lies in it, and the plot draws them bold over the sampled curve.
TEST(RunHistory, EachSegmentCarriesItsPeriodsForTheBoldMeanLine) {
  RunHistory history;
  SimFrame f = frame(1, 1, 20);  // samples at 0 .. 0.19 s, F = 28 Hz
  for (int k = 0; k < 5; ++k) {  // periods of 1/28 s from t = 0
    CycleSample c;
    c.cycle = k;
    c.t_start_s = k / 28.0;
    c.t_end_s = (k + 1) / 28.0;
    c.blocked_mean = 0.1 * (k + 1);
    f.snapshot.cycles.push_back(c);
  }
  history.update(f);
  f.sequence = 2;
  f.status.vibration_changed_t_s = 0.1;  // a live change at 0.1 s: periods 0-2 before, 3-4 after
  f.status.scene.vibration.frequency_hz = 40;
  f.snapshot.t_s = 0.12;
  history.update(f);
  const auto curves = history.curves();
  ASSERT_EQ(curves.size(), 2u);
  ASSERT_EQ(curves[0].cycles.size(), 3u);
  ASSERT_EQ(curves[1].cycles.size(), 2u);
  EXPECT_EQ(curves[1].cycles[0].cycle, 3);
  // the plot: per segment the faint samples, the thin period maximum and the bold period mean
  const PlotSpec spec = blocking_time_plot(curves);
  int bold = 0;
  for (const PlotSeries& s : spec.series) bold += s.width_scale > 1.5f;
  EXPECT_EQ(bold, 2);
}

}  // namespace
}  // namespace sievelab
