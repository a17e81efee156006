// The real window, under Xvfb (Mesa llvmpipe), in scripted mode: a small bed runs to
// t = 0.3 s, the window writes its screenshot and quits. The PNG must have the size asked
// for and show what the window is for: the panels (ImGui's window background where the layout
// puts them), the bed (pixels of both particle size-class colours in the 3D view) and the
// residue curve (pixels of the current run's colour along the plot). And the colour key shows
// what the view draws: the plug dwell colour bar in the top view, the red swatch elsewhere.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "app/gui/window_layout.hpp"
#include "tests/gui/window_test_support.hpp"
#include "render/colour_map.hpp"
#include "render/image.hpp"
#include "render/plot_presets.hpp"

namespace sievelab {
namespace {

namespace fs = std::filesystem;
using namespace window_test;

struct Rgb {
  float r, g, b;
};

// Same hue as `c` whatever the shading: the directions of the RGB vectors agree to within
// about 6 degrees (cos > 0.995), and the pixel is not much darker than a third of it.
bool shaded_like(const std::array<std::uint8_t, 4>& px, const Rgb& c) {
  const float r = px[0] / 255.0f, g = px[1] / 255.0f, b = px[2] / 255.0f;
  const float dot = r * c.r + g * c.g + b * c.b;
  const float np = std::sqrt(r * r + g * g + b * b), nc = std::sqrt(c.r * c.r + c.g * c.g + c.b * c.b);
  return np > 0.3f * nc && dot / (np * nc) > 0.995f;
}

TEST(GuiWindow, ScriptedRunWritesAScreenshotWithPanelsBedAndCurve) {
  if (!have_display()) GTEST_SKIP() << "neither a DISPLAY nor xvfb-run (apt-get install xvfb)";
  const int width = 1280, height = 800;
  const fs::path dir = fs::path(SIEVELAB_TEST_OUT_DIR) / "window_test";
  const fs::path png = dir / "window.png";
  fs::remove(png);
  const WindowRun run = run_window(dir, std::string(kSmallBed) + " --run-for 0.3 --size " + std::to_string(width) + "x" +
                                            std::to_string(height) + " --screenshot '" + png.string() + "'");
  const std::string& output = run.output;
  ASSERT_EQ(run.status, 0) << run.command << "\n" << output;
  std::printf("%s", output.c_str());

  RgbaImage image;
  ASSERT_TRUE(read_png(png.string(), image)) << png;
  EXPECT_EQ(image.width, width);
  EXPECT_EQ(image.height, height);
  const WindowLayout layout = compute_window_layout(width, height);

  // Panels: most of the control column and of the toolbar is the panels' background (the
  // rest is widgets and text).
  const auto panel_bg = [](const auto& px) {
    return equals_rgb(px, kPanelBackgroundRgb[0], kPanelBackgroundRgb[1], kPanelBackgroundRgb[2], 2);
  };
  const double controls_area = layout.controls.width() * layout.controls.height();
  const double toolbar_area = layout.toolbar.width() * layout.toolbar.height();
  EXPECT_GT(count_in(image, layout.controls, panel_bg), 0.4 * controls_area);
  EXPECT_GT(count_in(image, layout.toolbar, panel_bg), 0.3 * toolbar_area);
  // ... and the panels have something in them: text and widgets darker than the background.
  EXPECT_GT(count_in(image, layout.controls, ink), 2000);

  // The bed: both size classes in the 3D view (100 spheres of 7 and 10.5 mm at ~1.3 px/mm).
  const Palette palette;
  const Rgb small{palette.small_particle.x(), palette.small_particle.y(), palette.small_particle.z()};
  const Rgb large{palette.large_particle.x(), palette.large_particle.y(), palette.large_particle.z()};
  const long small_px = count_in(image, layout.view3d, [&](const auto& px) { return shaded_like(px, small); });
  const long large_px = count_in(image, layout.view3d, [&](const auto& px) { return shaded_like(px, large); });
  std::printf("3D view: %ld small-colour and %ld large-colour pixels\n", small_px, large_px);
  EXPECT_GT(small_px, 200) << "small (orange) particle pixels in the 3D view";
  EXPECT_GT(large_px, 400) << "large (blue) particle pixels in the 3D view";
  // The plots are not drawn into the 3D view and vice versa: no particle colour among the plots.
  EXPECT_LT(count_in(image, layout.residue_plot, [&](const auto& px) { return shaded_like(px, small); }), 50);

  // The curve: the current run's colour along the plot's width (a 2 px line over 0..0.3 s);
  // the legend's swatch alone is a few tens of pixels.
  const PlotColour c = series_colour(0);
  const auto curve = [&](const auto& px) {
    return equals_rgb(px, static_cast<int>(std::lround(c.r * 255)), static_cast<int>(std::lround(c.g * 255)),
                      static_cast<int>(std::lround(c.b * 255)), 40);
  };
  const long residue_px = count_in(image, layout.residue_plot, curve);
  const long blocking_px = count_in(image, layout.blocking_plot, curve);
  std::printf("curve-colour pixels: residue plot %ld, blocking plot %ld\n", residue_px, blocking_px);
  EXPECT_GT(residue_px, static_cast<long>(0.5 * layout.residue_plot.width()));
  EXPECT_GT(blocking_px, static_cast<long>(0.5 * layout.blocking_plot.width()));
  // The scripted run reports where it got to.
  EXPECT_NE(output.find("t = 0.3"), std::string::npos) << output;
}

// The colour key's corner of the 3D view: bottom left, above the replay bar (overlays.cpp).
PixelRect key_corner(const WindowLayout& layout) {
  const PixelRect& v = layout.view3d;
  return {v.x0, v.y1 - 220, v.x0 + 330, v.y1};
}

// The strips of a colour bar in the key: ImGui draws 32 of sequential_colour((k + 0.5) / 32),
// flat, so each is there to within rounding. How many of the 32 are in `rect`.
int colour_bar_strips_in(const RgbaImage& image, const PixelRect& rect) {
  int strips = 0;
  for (int k = 0; k < 32; ++k) {
    const Eigen::Vector3f c = sequential_colour((k + 0.5f) / 32);
    const int r = static_cast<int>(std::lround(c.x() * 255)), g = static_cast<int>(std::lround(c.y() * 255)),
              b = static_cast<int>(std::lround(c.z() * 255));
    strips += count_in(image, rect, [&](const auto& px) { return equals_rgb(px, r, g, b, 2); }) >= 20;
  }
  return strips;
}

long blocked_red_in(const RgbaImage& image, const PixelRect& rect) {
  const Eigen::Vector3f c = Palette{}.blocked_aperture;
  const int r = static_cast<int>(std::lround(c.x() * 255)), g = static_cast<int>(std::lround(c.y() * 255)),
            b = static_cast<int>(std::lround(c.z() * 255));
  return count_in(image, rect, [&](const auto& px) { return equals_rgb(px, r, g, b, 2); });
}

// The top view paints blocked apertures by their plug's dwell (the renderer's dwell map), so
// its key must show that colour bar, not the red "blocked aperture" swatch of the other views.
// The small bed at t = 0.3 s has a plug with a dwell (the run is the same bits every time).
TEST(GuiWindow, TheTopViewsKeyShowsThePlugDwellColourBarAndTheObliqueViewsTheRedSwatch) {
  if (!have_display()) GTEST_SKIP() << "neither a DISPLAY nor xvfb-run (apt-get install xvfb)";
  const fs::path dir = fs::path(SIEVELAB_TEST_OUT_DIR) / "window_key";
  const WindowLayout layout = compute_window_layout(1280, 800);
  RgbaImage top, oblique;
  for (const auto& [view, image] : {std::pair<const char*, RgbaImage*>{"top", &top}, {"oblique", &oblique}}) {
    const fs::path png = dir / (std::string(view) + ".png");
    fs::remove(png);
    const WindowRun run = run_window(dir, std::string(kSmallBed) + " --run-for 0.3 --size 1280x800 --view " + view +
                                              " --screenshot '" + png.string() + "'", std::string(view) + ".log");
    ASSERT_EQ(run.status, 0) << run.command << "\n" << run.output;
    ASSERT_TRUE(read_png(png.string(), *image)) << png;
  }
  const int top_strips = colour_bar_strips_in(top, key_corner(layout));
  const long top_red = blocked_red_in(top, key_corner(layout));
  std::printf("key, top view: %d of 32 colour-bar strips, %ld blocked-red pixels\n", top_strips, top_red);
  EXPECT_GE(top_strips, 30) << "the dwell colour bar in the top view's key";
  EXPECT_LT(top_red, 20) << "no red blocked-aperture swatch in the top view's key (a 12 x 12 swatch is 144 px)";
  // the oblique view draws blocked apertures red: its key has the swatch and no colour bar
  const int oblique_strips = colour_bar_strips_in(oblique, key_corner(layout));
  const long oblique_red = blocked_red_in(oblique, key_corner(layout));
  std::printf("key, oblique view: %d of 32 colour-bar strips, %ld blocked-red pixels\n", oblique_strips, oblique_red);
  EXPECT_LE(oblique_strips, 2);
  EXPECT_GE(oblique_red, 100);
}

}  // namespace
}  // namespace sievelab
