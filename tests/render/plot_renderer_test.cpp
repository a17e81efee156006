// Pixels of a rendered plot: a known line lies where the axes say, text is drawn, and the
// PNG has the requested size.
#include "render/plot_renderer.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "tests/render/render_context.hpp"

namespace sievelab {
namespace {

using test::channel_distance;
using test::rgb;

PlotSpec known_line() {
  PlotSpec spec;
  spec.title = "known line";
  spec.x_label = "x (m)";
  spec.y_label = "y (m)";
  spec.x = {false, 0, 2};
  spec.y = {false, 0, 1};
  spec.legend = false;
  spec.series.push_back({"line", {0, 2}, {1, 0}, {0.9f, 0.1f, 0.1f, 1}});
  return spec;
}

// Distance in pixels from (x, y) to the nearest pixel within `radius` whose colour is within
// 0.2 of `colour` (a line 2 px wide, antialiased, keeps its core colour); radius + 1 if none.
float distance_to_colour(const RgbaImage& image, float x, float y, const Eigen::Vector3f& colour, int radius) {
  float best = static_cast<float>(radius + 1);
  for (int dy = -radius; dy <= radius; ++dy) {
    for (int dx = -radius; dx <= radius; ++dx) {
      const int px = static_cast<int>(std::floor(x)) + dx, py = static_cast<int>(std::floor(y)) + dy;
      if (px < 0 || py < 0 || px >= image.width || py >= image.height) continue;
      if (channel_distance(rgb(image, px, py), colour) > 0.2f) continue;
      best = std::min(best, std::hypot(px + 0.5f - x, py + 0.5f - y));
    }
  }
  return best;
}

TEST(PlotRenderer, KnownLineLiesWhereItsAxesSay) {
  test::SharedGl* gl = test::shared_gl();
  if (!gl) return;
  const PlotPrimitives p = layout_plot(known_line(), 640, 420, PlotStyle{}, gl->plots->text_measure());
  RgbaImage image;
  ASSERT_TRUE(gl->plots->render(p, image));
  ASSERT_EQ(image.width, 640);
  ASSERT_EQ(image.height, 420);
  const Eigen::Vector3f line(0.9f, 0.1f, 0.1f);
  // On the line y = 1 - x / 2: the curve's pixels within 2 px of where the axes map the point.
  for (double x : {0.25, 0.5, 1.0, 1.5, 1.75}) {
    const float px = p.area.x_to_px(x), py = p.area.y_to_px(1 - x / 2);
    EXPECT_LE(distance_to_colour(image, px, py, line, 3), 2.0f) << "x = " << x;
  }
  // Off the line (y = 0.8 at x = 1.5, 0.55 above it: ~100 px away), no curve within 5 px.
  EXPECT_GT(distance_to_colour(image, p.area.x_to_px(1.5), p.area.y_to_px(0.8), line, 5), 5.0f);
  // The axis frame sits on the area's edges.
  const PlotStyle style;
  const Eigen::Vector3f axis(style.axis.r, style.axis.g, style.axis.b);
  const float mid_y = 0.5f * (p.area.top + p.area.bottom) + 3;  // off the grid lines
  EXPECT_LE(distance_to_colour(image, p.area.left, mid_y, axis, 3), 2.0f);
  EXPECT_LE(distance_to_colour(image, 0.5f * (p.area.left + p.area.right) + 7, p.area.bottom, axis, 3), 2.0f);
}

TEST(PlotRenderer, DrawsTextWhereTheLayoutPutsIt) {
  test::SharedGl* gl = test::shared_gl();
  if (!gl) return;
  const PlotPrimitives p = layout_plot(known_line(), 640, 420, PlotStyle{}, gl->plots->text_measure());
  RgbaImage image;
  ASSERT_TRUE(gl->plots->render(p, image));
  const PlotStyle style;
  const Eigen::Vector3f ink(style.text.r, style.text.g, style.text.b);
  // The title is centred at the top: dark pixels in its box, none in the empty band above it.
  int title_ink = 0, above_ink = 0;
  const int centre = static_cast<int>(0.5f * (p.area.left + p.area.right));
  for (int x = centre - 50; x < centre + 50; ++x) {
    for (int y = static_cast<int>(style.margin_px); y < static_cast<int>(style.margin_px + style.title_font_px); ++y) {
      title_ink += channel_distance(rgb(image, x, y), ink) < 0.3f;
    }
    for (int y = 0; y < static_cast<int>(style.margin_px) - 2; ++y) above_ink += channel_distance(rgb(image, x, y), ink) < 0.3f;
  }
  EXPECT_GT(title_ink, 40);
  EXPECT_EQ(above_ink, 0);
  // The measure the layout used is the font's: a longer string is wider, spaces count.
  const TextWidth measure = gl->plots->text_measure();
  EXPECT_GT(measure("known line", 19), measure("known", 19));
  EXPECT_NEAR(measure("ab", 15) * 2, measure("abab", 15), 0.01);
}

TEST(PlotRenderer, WritePlotPngMakesItsOwnContextAndTheRequestedSize) {
  const std::string path = (std::filesystem::temp_directory_path() / "sievelab_plot_test.png").string();
  std::string error;
  ASSERT_TRUE(write_plot_png(known_line(), 500, 300, path, &error)) << error;
  RgbaImage back;
  ASSERT_TRUE(read_png(path, back));
  EXPECT_EQ(back.width, 500);
  EXPECT_EQ(back.height, 300);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace sievelab
