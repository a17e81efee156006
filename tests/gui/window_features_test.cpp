// The real window under Xvfb in scripted mode, driven as a user would drive it (key presses
// through the window's own key handler, a drop event through its drop callback), its
// screenshots checked pixel by pixel:
//   - Ctrl+S writes sievelab-gui-0002.png, -0003.png next to an existing -0001.png, which
//     stays as it was;
//   - F1 brings up a help overlay with a line of text per key and mouse action;
//   - a live change of F and A is a vertical line across both plots, and the legend has an
//     entry in each segment's colour;
//   - at 1024x768 and 1366x768 no text runs into a panel's edge (ImGui clips text there);
//   - a scene file dropped on the window is loaded, run, and joins the recent files; one that
//     is refused is reported, and the scripted run exits 2.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "app/gui/gui_keys.hpp"
#include "app/gui/window_layout.hpp"
#include "render/image.hpp"
#include "render/plot_presets.hpp"
#include "tests/gui/window_test_support.hpp"

namespace sievelab {
namespace {

namespace fs = std::filesystem;
using namespace window_test;

const fs::path kOut = fs::path(SIEVELAB_TEST_OUT_DIR) / "window_features";

std::string file_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// One run for the key tests: 1024x768, F and A changed live at t = 0.15 s, then at the end F2
// (the info overlay off: its timings change from frame to frame, and the help test counts the
// rows of new ink in the view), Ctrl+S (the layout as it is), F1, Ctrl+S (with the help).
struct KeysRun {
  WindowRun run;
  fs::path dir = kOut / "keys";
  std::string first_bytes;
};

const KeysRun& keys_run() {
  static const KeysRun result = [] {
    KeysRun r;
    fs::remove_all(r.dir);
    fs::create_directories(r.dir);
    RgbaImage marker;  // a file the window must not overwrite
    marker.width = marker.height = 2;
    marker.pixels.assign(16, 7);
    write_png(marker, (r.dir / "sievelab-gui-0001.png").string());
    r.first_bytes = file_bytes(r.dir / "sievelab-gui-0001.png");
    r.run = run_window(r.dir, std::string(kSmallBed) + " --size 1024x768 --run-for 0.3 --live-change 0.15,40,2.5"
                                                       " --press F2,ctrl+s,F1,ctrl+s --output-dir .");
    return r;
  }();
  return result;
}

RgbaImage read(const fs::path& p) {
  RgbaImage image;
  EXPECT_TRUE(read_png(p.string(), image)) << p;
  return image;
}

// Text touching a panel's right or bottom edge: ImGui clips text at the window's edge, so a
// line too long for its panel leaves ink in the last pixels before the edge.
void expect_no_text_at_panel_edges(const RgbaImage& image, const WindowLayout& layout, const char* what) {
  const struct { const char* name; PixelRect r; } panels[] = {{"controls", layout.controls},
                                                             {"toolbar", layout.toolbar},
                                                             {"residue plot", layout.residue_plot},
                                                             {"blocking plot", layout.blocking_plot}};
  for (const auto& p : panels) {
    const PixelRect right{p.r.x1 - 5, p.r.y0, p.r.x1 - 1, p.r.y1};
    const PixelRect bottom{p.r.x0, p.r.y1 - 4, p.r.x1, p.r.y1 - 1};
    EXPECT_EQ(count_in(image, right, ink), 0) << what << ": text at the right edge of the " << p.name;
    EXPECT_EQ(count_in(image, bottom, ink), 0) << what << ": text at the bottom edge of the " << p.name;
  }
}

TEST(GuiWindowKeys, CtrlSWritesNumberedScreenshotsAndNeverOverwrites) {
  if (!have_display()) GTEST_SKIP() << "neither a DISPLAY nor xvfb-run";
  const KeysRun& r = keys_run();
  ASSERT_EQ(r.run.status, 0) << r.run.command << "\n" << r.run.output;
  EXPECT_EQ(file_bytes(r.dir / "sievelab-gui-0001.png"), r.first_bytes) << "the existing 0001 was overwritten";
  for (const char* name : {"sievelab-gui-0002.png", "sievelab-gui-0003.png"}) {
    const RgbaImage shot = read(r.dir / name);
    EXPECT_EQ(shot.width, 1024) << name;
    EXPECT_EQ(shot.height, 768) << name;
  }
  EXPECT_FALSE(fs::exists(r.dir / "sievelab-gui-0004.png"));
}

TEST(GuiWindowKeys, F1ShowsAHelpLinePerKeyAndMouseAction) {
  if (!have_display()) GTEST_SKIP() << "neither a DISPLAY nor xvfb-run";
  const KeysRun& r = keys_run();
  ASSERT_EQ(r.run.status, 0) << r.run.output;
  const RgbaImage before = read(r.dir / "sievelab-gui-0002.png"), after = read(r.dir / "sievelab-gui-0003.png");
  ASSERT_EQ(before.width, after.width);
  const PixelRect view = compute_window_layout(1024, 768).view3d;
  // Lines of new text: bands of rows with ink that was not there before F1.
  int lines = 0, band = 0;
  for (int y = 0; y < after.height; ++y) {
    int fresh = 0;
    for (int x = static_cast<int>(view.x0); x < static_cast<int>(view.x1); ++x)
      fresh += ink(after.at(x, y)) && !ink(before.at(x, y));
    band = fresh >= 3 ? band + 1 : 0;
    lines += band == 4;  // a line of glyphs is at least 4 rows tall
  }
  const std::size_t expected = key_bindings().size() + mouse_bindings().size();
  std::printf("help overlay: %d lines of new text, %zu key and mouse actions\n", lines, expected);
  EXPECT_GE(lines, static_cast<int>(expected));
  EXPECT_LE(lines, static_cast<int>(expected) + 3);  // the title and at most a wrapped line or two
}

TEST(GuiWindowKeys, ALiveChangeIsAVerticalLineOnBothPlotsWithALegendEntryPerSegment) {
  if (!have_display()) GTEST_SKIP() << "neither a DISPLAY nor xvfb-run";
  const KeysRun& r = keys_run();
  ASSERT_EQ(r.run.status, 0) << r.run.output;
  const RgbaImage image = read(r.dir / "sievelab-gui-0002.png");
  const WindowLayout layout = compute_window_layout(1024, 768);
  const PlotColour first = series_colour(0), second = series_colour(1);
  const auto colour = [](const PlotColour& c) {
    return [c](const auto& px) {
      return equals_rgb(px, static_cast<int>(c.r * 255 + 0.5f), static_cast<int>(c.g * 255 + 0.5f),
                        static_cast<int>(c.b * 255 + 0.5f), 40);
    };
  };
  for (const PixelRect& plot : {layout.residue_plot, layout.blocking_plot}) {
    // t = 0.15 s of 0 .. 0.3 s lies mid-way along the plot area: a dark column there that runs
    // down most of the plot (the axes are at the ends; the grid is light grey). At 1024x768 the
    // plot area is about 40 % of the panel (title, axis labels and a legend of up to three rows:
    // a segment each and the blocking plot's key to its thin and faint lines).
    int best = 0;
    for (int x = static_cast<int>(plot.x0 + 0.3f * plot.width()); x < static_cast<int>(plot.x0 + 0.7f * plot.width()); ++x)
      best = std::max(best, static_cast<int>(count_in(image, {static_cast<float>(x), plot.y0, x + 1.0f, plot.y1}, ink)));
    EXPECT_GT(best, 0.3 * plot.height()) << "no vertical mark line in the middle of the plot";
    // the legend, under the plot: one entry in each segment's colour
    const PixelRect legend{plot.x0, plot.y1 - 50, plot.x0 + 60, plot.y1};
    EXPECT_GT(count_in(image, legend, colour(first)), 30) << "legend entry of the segment before the change";
    EXPECT_GT(count_in(image, legend, colour(second)), 30) << "legend entry of the segment after the change";
  }
}

TEST(GuiWindowLayout, At1024x768NoTextReachesAPanelEdge) {
  if (!have_display()) GTEST_SKIP() << "neither a DISPLAY nor xvfb-run";
  const KeysRun& r = keys_run();
  ASSERT_EQ(r.run.status, 0) << r.run.output;
  expect_no_text_at_panel_edges(read(r.dir / "sievelab-gui-0002.png"), compute_window_layout(1024, 768), "1024x768");
}

// 1366x768, and a scene file dropped on the window: loaded, run to t, and remembered.
TEST(GuiWindowDrop, ADroppedSceneFileIsLoadedAndRemembered) {
  if (!have_display()) GTEST_SKIP() << "neither a DISPLAY nor xvfb-run";
  const fs::path dir = kOut / "drop";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path scene = dir / "dropped.toml";
  std::ofstream(scene) << "name = \"dropped bed\"\n[mesh]\nkind = \"plate\"\n"
                          "[particles]\nsmall_count = 30\nlarge_count = 20\nsettle = false\n";
  const fs::path png = dir / "drop.png";
  const WindowRun run = run_window(dir, std::string(kSmallBed) + " --size 1366x768 --run-for 0.1 --drop '" +
                                            scene.string() + "' --screenshot '" + png.string() + "'");
  ASSERT_EQ(run.status, 0) << run.command << "\n" << run.output;
  EXPECT_NE(run.output.find("loaded " + scene.string()), std::string::npos) << run.output;
  // the run at the end is the dropped scene's (run 2), where --run-for sent it
  EXPECT_NE(run.output.find("scene dropped bed, run 2, paused: t = 0.1"), std::string::npos) << run.output;
  const std::string recent = file_bytes(dir / "sievelab" / "recent-scenes.txt");
  EXPECT_EQ(recent, fs::absolute(scene).lexically_normal().string() + "\n");
  expect_no_text_at_panel_edges(read(png), compute_window_layout(1366, 768), "1366x768");
}

// A dropped file that is not a valid scene: the reason, naming the file and the key, and the
// scripted run ends with the bad-input status (2) instead of waiting for a run that never comes.
TEST(GuiWindowDrop, ARefusedDroppedFileIsReportedWithStatus2) {
  if (!have_display()) GTEST_SKIP() << "neither a DISPLAY nor xvfb-run";
  const fs::path dir = kOut / "drop_bad";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "bad.toml") << "name = \"bad\"\n[mesh]\nkind = \"sieve\"\n";
  const WindowRun run = run_window(dir, std::string(kSmallBed) + " --run-for 0.05 --drop bad.toml");
  ASSERT_TRUE(WIFEXITED(run.status)) << run.output;
  EXPECT_EQ(WEXITSTATUS(run.status), 2) << run.output;
  EXPECT_NE(run.output.find("bad.toml:3: mesh.kind"), std::string::npos) << run.output;
}

}  // namespace
}  // namespace sievelab
