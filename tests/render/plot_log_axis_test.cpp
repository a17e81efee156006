// Log axes and marker series of the plot layout (work-precision plots of `sievelab converge`).
#include <gtest/gtest.h>

#include <cmath>
#include <variant>

#include "render/plot_layout.hpp"

namespace sievelab {
namespace {

PlotSpec work_precision() {
  PlotSpec spec;
  spec.x.log = spec.y.log = true;
  PlotSeries s{"error", {0.02, 0.2, 3.0}, {0.5, 0.004, 0.0}, {0, 0, 1, 1}};  // 0 cannot be drawn on a log axis
  s.markers = true;
  spec.series.push_back(s);
  return spec;
}

// The axes span whole decades of the data; 10^k sits a k-th of the way along (evenly spaced decades).
TEST(PlotLogAxis, DecadesAreEvenlySpaced) {
  const PlotPrimitives p = layout_plot(work_precision(), 800, 500);
  EXPECT_TRUE(p.area.x_log && p.area.y_log);
  EXPECT_DOUBLE_EQ(p.area.x_min, -2);  // 0.02 -> 0.01
  EXPECT_DOUBLE_EQ(p.area.x_max, 1);   // 3 -> 10
  EXPECT_DOUBLE_EQ(p.area.y_min, -3);  // 0.004 -> 0.001 (the 0 is left out)
  EXPECT_DOUBLE_EQ(p.area.y_max, 0);
  EXPECT_NEAR(p.area.x_to_px(0.01), p.area.left, 1e-3);
  EXPECT_NEAR(p.area.x_to_px(10), p.area.right, 1e-3);
  EXPECT_NEAR(p.area.x_to_px(0.1) - p.area.x_to_px(0.01), p.area.x_to_px(1) - p.area.x_to_px(0.1), 1e-3);
  EXPECT_FALSE(std::isfinite(p.area.y_to_px(0.0)));
  int decade_labels = 0;
  for (const PlotItem& item : p.items)
    if (const auto* t = std::get_if<PlotText>(&item))
      decade_labels += t->text == "0.01" || t->text == "0.1" || t->text == "1" || t->text == "10" || t->text == "0.001";
  EXPECT_EQ(decade_labels, 8);  // x: 0.01 0.1 1 10; y: 0.001 0.01 0.1 1
}

// A marker series draws one filled square per drawable point and no polyline.
TEST(PlotLogAxis, MarkersAreSquaresAtThePoints) {
  PlotSpec spec = work_precision();
  spec.legend = false;
  const PlotPrimitives p = layout_plot(spec, 800, 500);
  int squares = 0, blue_lines = 0;
  for (const PlotItem& item : p.items) {
    if (const auto* r = std::get_if<PlotRect>(&item); r && r->outline_px == 0 && r->colour.b == 1 && r->colour.r == 0) {
      ++squares;
      const float cx = 0.5f * (r->x0 + r->x1), cy = 0.5f * (r->y0 + r->y1);
      const bool first = std::abs(cx - p.area.x_to_px(0.02)) < 1e-3 && std::abs(cy - p.area.y_to_px(0.5)) < 1e-3;
      const bool second = std::abs(cx - p.area.x_to_px(0.2)) < 1e-3 && std::abs(cy - p.area.y_to_px(0.004)) < 1e-3;
      EXPECT_TRUE(first || second) << cx << ", " << cy;
    }
    if (const auto* l = std::get_if<PlotPolyline>(&item); l && l->colour.b == 1 && l->colour.r == 0) ++blue_lines;
  }
  EXPECT_EQ(squares, 2);  // (3, 0) has no place on a log axis
  EXPECT_EQ(blue_lines, 0);
}

}  // namespace
}  // namespace sievelab
