// The plot layout alone (no GL): nice ticks, the data-to-pixel map, clipping, the legend.
#include "render/plot_layout.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "render/plot_presets.hpp"

namespace sievelab {
namespace {

TEST(NiceTicks, AreOneTwoFiveTimesAPowerOfTen) {
  const Ticks a = nice_ticks(0, 2, 6);
  EXPECT_DOUBLE_EQ(a.step, 0.5);
  EXPECT_DOUBLE_EQ(a.first, 0);
  EXPECT_DOUBLE_EQ(a.last, 2);
  EXPECT_EQ(a.decimals, 1);
  // Span 0.034 -> nice 0.05, over 5 intervals 0.01.
  const Ticks b = nice_ticks(-0.013, 0.021, 6);
  EXPECT_DOUBLE_EQ(b.step, 0.01);
  EXPECT_NEAR(b.first, -0.02, 1e-15);
  EXPECT_NEAR(b.last, 0.03, 1e-15);
  EXPECT_EQ(b.decimals, 2);
  const Ticks c = nice_ticks(3, 870, 5);
  EXPECT_DOUBLE_EQ(c.step, 200);
  EXPECT_EQ(c.decimals, 0);
  EXPECT_EQ(format_tick(-1e-17, 2), "0.00");
  EXPECT_EQ(format_tick(0.25, 2), "0.25");
}

PlotSpec known_line() {
  PlotSpec spec;
  spec.title = "known line";
  spec.x_label = "x (m)";
  spec.y_label = "y (m)";
  spec.x = {false, 0, 2};
  spec.y = {false, 0, 1};
  spec.series.push_back({"line", {0, 2}, {1, 0}, {1, 0, 0, 1}});
  spec.legend = false;  // its swatch would be one more polyline in the curve's colour
  return spec;
}

template <class T>
std::vector<T> items_of(const PlotPrimitives& p) {
  std::vector<T> out;
  for (const PlotItem& item : p.items) {
    if (const T* t = std::get_if<T>(&item)) out.push_back(*t);
  }
  return out;
}

TEST(PlotLayout, CurveEndsLieWhereTheAxesPutTheirValues) {
  const PlotPrimitives p = layout_plot(known_line(), 600, 400);
  const PlotArea& a = p.area;
  EXPECT_FLOAT_EQ(a.x_to_px(0), a.left);
  EXPECT_FLOAT_EQ(a.x_to_px(2), a.right);
  EXPECT_FLOAT_EQ(a.y_to_px(0), a.bottom);
  EXPECT_FLOAT_EQ(a.y_to_px(1), a.top);
  EXPECT_GT(a.left, 20);
  EXPECT_LT(a.right, 600);
  EXPECT_LT(a.bottom, 400 - 20);
  bool found = false;
  for (const PlotPolyline& l : items_of<PlotPolyline>(p)) {
    if (l.colour.r != 1 || l.colour.g != 0) continue;
    found = true;
    ASSERT_EQ(l.points_px.size(), 2u);
    EXPECT_FLOAT_EQ(l.points_px[0][0], a.left);
    EXPECT_FLOAT_EQ(l.points_px[0][1], a.top);
    EXPECT_FLOAT_EQ(l.points_px[1][0], a.right);
    EXPECT_FLOAT_EQ(l.points_px[1][1], a.bottom);
  }
  EXPECT_TRUE(found);
  // Tick labels 0.0 ... 2.0 under the x ticks, and the title, labels and legend text.
  int x_labels = 0;
  bool title = false;
  for (const PlotText& t : items_of<PlotText>(p)) {
    if (t.text == "1.0" && t.align == TextAlign::centre) {
      ++x_labels;
      EXPECT_FLOAT_EQ(t.x_px, a.x_to_px(1.0));
    }
    title = title || t.text == "known line";
  }
  EXPECT_EQ(x_labels, 1);
  EXPECT_TRUE(title);
}

TEST(PlotLayout, CurvesAreClippedToTheAreaAndBrokenAtGaps) {
  PlotSpec spec = known_line();
  spec.series[0] = {"wide", {-1, 1, 3, 4, 5}, {0.5, 0.5, 0.5, NAN, 0.5}, {1, 0, 0, 1}};
  const PlotPrimitives p = layout_plot(spec, 600, 400);
  std::vector<PlotPolyline> curves;
  for (const PlotPolyline& l : items_of<PlotPolyline>(p)) {
    if (l.colour.r == 1 && l.colour.g == 0) curves.push_back(l);
  }
  ASSERT_EQ(curves.size(), 1u) << "the part beyond x = 2 and the NaN gap draw nothing";
  EXPECT_FLOAT_EQ(curves[0].points_px.front()[0], p.area.left);
  EXPECT_FLOAT_EQ(curves[0].points_px.back()[0], p.area.right);
  for (const auto& pt : curves[0].points_px) EXPECT_FLOAT_EQ(pt[1], p.area.y_to_px(0.5));
}

// A curve with far more points than the plot has pixel columns (a long live run) is thinned to
// at most four points per column, the first, lowest, highest and last of each, in order: the
// same pixels, a fraction of the segments. A curve with few points is left whole.
TEST(PlotLayout, LongCurvesAreThinnedToWhatEachPixelColumnShows) {
  PlotSpec spec = known_line();
  PlotSeries& s = spec.series[0];
  s.xs.clear();
  s.ys.clear();
  const int n = 30000;
  for (int i = 0; i < n; ++i) {  // B(t)-like: a swing within each period, and drift
    const double t = 2.0 * i / (n - 1);
    s.xs.push_back(t);
    s.ys.push_back(0.5 + 0.4 * std::sin(2 * M_PI * 60 * t) * std::cos(3 * t));
  }
  const PlotPrimitives p = layout_plot(spec, 600, 400);
  std::vector<PlotPolyline> curves;
  for (const PlotPolyline& l : items_of<PlotPolyline>(p))
    if (l.colour.r == 1 && l.colour.g == 0) curves.push_back(l);
  ASSERT_EQ(curves.size(), 1u);
  const auto& kept = curves[0].points_px;
  const double columns = std::floor(p.area.right) - std::floor(p.area.left) + 1;
  EXPECT_LE(static_cast<double>(kept.size()), 4 * columns);
  EXPECT_GE(static_cast<double>(kept.size()), columns);
  // every sample lies within the span its column keeps, and the ends are kept
  std::map<int, std::pair<float, float>> span;
  for (const auto& pt : kept) {
    auto [it, fresh] = span.try_emplace(static_cast<int>(std::floor(pt[0])), pt[1], pt[1]);
    it->second.first = std::min(it->second.first, pt[1]);
    it->second.second = std::max(it->second.second, pt[1]);
  }
  for (int i = 0; i < n; ++i) {
    const float x = p.area.x_to_px(s.xs[i]), y = p.area.y_to_px(s.ys[i]);
    const auto it = span.find(static_cast<int>(std::floor(x)));
    ASSERT_NE(it, span.end()) << "sample " << i << " has no column";
    EXPECT_GE(y, it->second.first) << i;
    EXPECT_LE(y, it->second.second) << i;
  }
  EXPECT_FLOAT_EQ(kept.front()[0], p.area.x_to_px(s.xs.front()));
  EXPECT_FLOAT_EQ(kept.back()[1], p.area.y_to_px(s.ys.back()));
  // kept in order: x never goes back
  for (std::size_t k = 1; k < kept.size(); ++k) EXPECT_GE(kept[k][0], kept[k - 1][0]);
  // a short curve keeps every point
  spec.series[0] = {"short", {0, 0.5, 1, 1.5, 2}, {0.1, 0.9, 0.1, 0.9, 0.1}, {1, 0, 0, 1}};
  const PlotPrimitives q = layout_plot(spec, 600, 400);
  for (const PlotPolyline& l : items_of<PlotPolyline>(q)) {
    if (l.colour.r == 1 && l.colour.g == 0) {
      EXPECT_EQ(l.points_px.size(), 5u);
    }
  }
}

TEST(PlotLayout, AutomaticRangesEndOnTicksAndHoldTheData) {
  PlotSpec spec;
  spec.series.push_back({"a", {0.1, 1.7}, {-0.013, 0.021}, {0, 0, 1, 1}});
  const PlotPrimitives p = layout_plot(spec, 600, 400);
  EXPECT_DOUBLE_EQ(p.area.x_min, 0);
  EXPECT_DOUBLE_EQ(p.area.x_max, 2);
  EXPECT_NEAR(p.area.y_min, -0.02, 1e-12);
  EXPECT_NEAR(p.area.y_max, 0.03, 1e-12);
}

TEST(PlotLayout, LegendAvoidsTheCurvesAndNamesEveryCurrentRunOnce) {
  // Curves rising like a square root end in the top right, the legend's first choice: it
  // must move to a corner that holds no data point.
  std::vector<RunCurve> runs(3);
  for (int r = 0; r < 3; ++r) {
    runs[r].name = "run " + std::to_string(r);
    runs[r].previous = r == 0;
    for (int i = 0; i <= 50; ++i) {
      Sample s;
      s.t_s = i * 0.04;
      s.blocked_fraction = (0.3 + 0.1 * r) * std::sqrt(s.t_s / 2);
      runs[r].samples.push_back(s);
    }
  }
  const PlotSpec spec = blocking_time_plot(runs);
  const PlotPrimitives p = layout_plot(spec, 800, 500);
  std::vector<std::string> names;
  for (const PlotText& t : items_of<PlotText>(p)) {
    if (t.text.rfind("run ", 0) == 0 || t.text == "previous runs") names.push_back(t.text);
  }
  EXPECT_EQ(names, (std::vector<std::string>{"run 1", "run 2", "previous runs"}));
  const PlotStyle style;
  int boxes = 0;
  for (const PlotRect& box : items_of<PlotRect>(p)) {
    if (box.outline_px > 0 || box.colour.a != style.legend_fill.a) continue;
    ++boxes;
    EXPECT_FALSE(box.x0 > 0.5f * (p.area.left + p.area.right) && box.y1 < 0.5f * (p.area.top + p.area.bottom))
        << "not in the top right, where the curves end";
    for (const PlotSeries& s : spec.series) {
      for (std::size_t i = 0; i < s.xs.size(); ++i) {
        const float x = p.area.x_to_px(s.xs[i]), y = p.area.y_to_px(s.ys[i]);
        EXPECT_FALSE(x >= box.x0 && x <= box.x1 && y >= box.y0 && y <= box.y1) << s.name << " point " << i;
      }
    }
  }
  EXPECT_EQ(boxes, 1);
}

TEST(PlotPresets, ResidueAxisIsFixedToZeroOneAndSeriesHaveDistinctColours) {
  std::vector<RunCurve> runs(2);
  runs[0].samples = {Sample{0.0, 1.0}, Sample{1.0, 0.4}};
  runs[1].samples = {Sample{0.0, 1.0}, Sample{1.0, 0.6}};
  const PlotSpec spec = residue_time_plot(runs);
  EXPECT_FALSE(spec.y.automatic);
  EXPECT_EQ(spec.y.min, 0);
  EXPECT_EQ(spec.y.max, 1);
  EXPECT_EQ(spec.x_label, "time t (s)");
  ASSERT_EQ(spec.series.size(), 2u);
  EXPECT_NE(spec.series[0].colour.r, spec.series[1].colour.r);
  EXPECT_EQ(spec.series[1].ys, (std::vector<double>{1.0, 0.6}));
}

}  // namespace
}  // namespace sievelab
