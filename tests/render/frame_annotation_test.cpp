// The stamp and key over a frame (render/frame_annotation.hpp), the blocked-aperture marks
// (render/aperture_marks.hpp) and a steep plotted line, checked on the pixels.
#include <gtest/gtest.h>

#include "render/aperture_marks.hpp"
#include "render/frame_annotation.hpp"
#include "tests/render/render_context.hpp"
#include "tests/render/render_fixtures.hpp"

namespace sievelab {
namespace {

using test::channel_distance;
using test::rgb;

constexpr int kWidth = 960, kHeight = 540;

FrameAnnotation paper_annotation() {
  FrameAnnotation a;
  a.labels = {28, 1.5e-3, "woven"};
  return a;
}

Snapshot bed_with_blocking() {
  Snapshot s = test::paper_bed_snapshot();
  for (std::size_t k = 0; k < s.apertures.size(); k += 9) s.apertures[k].blocked = true;
  return s;
}

template <class T>
std::vector<const T*> items_of(const PlotPrimitives& p) {
  std::vector<const T*> out;
  for (const PlotItem& item : p.items)
    if (const T* t = std::get_if<T>(&item)) out.push_back(t);
  return out;
}

// Pixels in the rectangle darker than `luminance` (text on the light panel).
int dark_pixels(const RgbaImage& image, float x0, float y0, float x1, float y1, float luminance) {
  int n = 0;
  for (int y = static_cast<int>(y0); y < static_cast<int>(y1); ++y)
    for (int x = static_cast<int>(x0); x < static_cast<int>(x1); ++x) n += rgb(image, x, y).mean() < luminance;
  return n;
}

TEST(FrameAnnotation, StampNamesTimeFrequencyAmplitudeAndMesh) {
  Snapshot s = test::paper_bed_snapshot();
  s.t_s = 1.25;
  EXPECT_EQ(frame_stamp_text(s, paper_annotation().labels), "t = 1.250 s   F = 28 Hz   A = 1.5 mm   woven mesh");
  EXPECT_EQ(frame_stamp_text(s, FrameLabels{}), "t = 1.250 s   woven mesh");  // a snapshot alone knows no F or A
}

TEST(FrameAnnotation, StampAndKeyArePresentOnTheFrame) {
  test::SharedGl* gl = test::shared_gl();
  if (!gl) return;
  const Snapshot s = bed_with_blocking();
  RenderOptions o;
  RgbaImage plain, annotated;
  ASSERT_TRUE(gl->scene->render(s, o, kWidth, kHeight, plain));
  ASSERT_TRUE(render_annotated_frame(*gl->scene, *gl->plots, s, o, paper_annotation(), kWidth, kHeight, annotated));
  const PlotPrimitives p =
      layout_frame_annotation(s, o, paper_annotation(), kWidth, kHeight, gl->plots->text_measure());

  // The stamp: its text in the top-left quarter, drawn as dark glyphs where the plain frame has none.
  const auto texts = items_of<PlotText>(p);
  ASSERT_FALSE(texts.empty());
  const PlotText& stamp = *texts.front();
  EXPECT_EQ(stamp.text.rfind("t = 0.500 s", 0), 0u) << stamp.text;
  EXPECT_LT(stamp.y_px, kHeight / 4.0f);
  const float w = gl->plots->text_measure()(stamp.text, stamp.size_px);
  const float x0 = stamp.x_px, y0 = stamp.y_px, x1 = stamp.x_px + w, y1 = stamp.y_px + stamp.size_px;
  EXPECT_GT(dark_pixels(annotated, x0, y0, x1, y1, 0.35f), 40) << "no glyphs of the stamp";
  EXPECT_EQ(dark_pixels(plain, x0, y0, x1, y1, 0.35f), 0) << "the plain frame has dark pixels there already";

  // The key: a swatch of each size class and of the blocked colour, each showing its colour.
  const Palette palette;
  int swatches = 0;
  for (const PlotRect* r : items_of<PlotRect>(p)) {
    if (r->outline_px > 0) continue;
    for (const Eigen::Vector3f& c : {palette.small_particle, palette.large_particle, palette.blocked_aperture}) {
      if (channel_distance(Eigen::Vector3f(r->colour.r, r->colour.g, r->colour.b), c) > 1e-6f) continue;
      const Eigen::Vector2f centre(0.5f * (r->x0 + r->x1), 0.5f * (r->y0 + r->y1));
      EXPECT_GT(centre.y(), kHeight / 2.0f) << "the key sits at the bottom";
      EXPECT_LE(channel_distance(rgb(annotated, centre), c), 0.02f) << rgb(annotated, centre).transpose();
      ++swatches;
    }
  }
  EXPECT_EQ(swatches, 3);
  bool counts_blocked = false;
  for (const PlotText* t : texts) counts_blocked |= t->text.find("blocked aperture (") != std::string::npos;
  EXPECT_TRUE(counts_blocked);
}

TEST(FrameAnnotation, TurnedOffLeavesTheFrameAsDrawn) {
  test::SharedGl* gl = test::shared_gl();
  if (!gl) return;
  const Snapshot s = bed_with_blocking();
  RenderOptions o;
  FrameAnnotation off = paper_annotation();
  off.stamp = off.key = false;
  RgbaImage plain, frame;
  ASSERT_TRUE(gl->scene->render(s, o, kWidth, kHeight, plain));
  ASSERT_TRUE(render_annotated_frame(*gl->scene, *gl->plots, s, o, off, kWidth, kHeight, frame));
  EXPECT_EQ(plain.pixels, frame.pixels);
}

TEST(FrameAnnotation, TopViewDwellMapHasAColourBarInSeconds) {
  test::SharedGl* gl = test::shared_gl();
  if (!gl) return;
  Snapshot s = test::paper_bed_snapshot(0, 0);
  ApertureState& young = s.apertures[37];
  ApertureState& old = s.apertures[120];
  young.blocked = old.blocked = true;
  young.dwell_s = 0.05;
  old.dwell_s = 1.0;
  RenderOptions o;
  o.view = ViewPreset::top;
  const FrameScales scales = SnapshotRenderer::scales_for(s, o);
  EXPECT_TRUE(scales.dwell_map);
  EXPECT_FLOAT_EQ(scales.dwell_max_s, 1.0f);
  const PlotPrimitives p = layout_frame_annotation(s, o, paper_annotation(), 800, 800);
  bool bar_title = false;
  for (const PlotText* t : items_of<PlotText>(p)) bar_title |= t->text.find("plug dwell (s)") != std::string::npos;
  EXPECT_TRUE(bar_title);

  RgbaImage image;
  ASSERT_TRUE(gl->scene->render(s, o, 800, 800, image));
  const Camera camera = SnapshotRenderer::camera_for(s, o, 800, 800);
  const float z = static_cast<float>(s.mesh_z_m);
  const Eigen::Vector3f at_young = rgb(image, camera.project_to_pixel({young.centre_x_m, young.centre_y_m, z}, 800, 800));
  const Eigen::Vector3f at_old = rgb(image, camera.project_to_pixel({old.centre_x_m, old.centre_y_m, z}, 800, 800));
  // The scale's bottom and top step (viridis: dark purple, yellow), not the blocked red.
  EXPECT_LE(channel_distance(at_young, sequential_colour(0.5f / 12)), 0.03f) << at_young.transpose();
  EXPECT_LE(channel_distance(at_old, sequential_colour(11.5f / 12)), 0.03f) << at_old.transpose();
}

TEST(ApertureMarks, SquaresAreClippedToTheColumn) {
  const float side = 8.5e-3f, radius = 0.1f;
  EXPECT_EQ(square_in_disc(0.0f, 0.0f, side, radius).size(), 4u) << "wholly inside: the square itself";
  EXPECT_TRUE(square_in_disc(0.2f, 0.0f, side, radius).empty()) << "wholly outside: nothing";
  const Polygon2 cut = square_in_disc(0.1f, 0.0f, side, radius);  // straddling the wall
  ASSERT_GE(cut.size(), 3u);
  double area = 0;
  for (std::size_t k = 0; k < cut.size(); ++k) {
    const auto& a = cut[k];
    const auto& b = cut[(k + 1) % cut.size()];
    area += 0.5 * (a[0] * b[1] - b[0] * a[1]);
    EXPECT_LE(std::hypot(a[0], a[1]), radius * (1 + 1e-5f));
  }
  // About half the square lies inside (the wall is nearly straight across 8.5 mm).
  EXPECT_NEAR(area / (side * side), 0.5, 0.03);
}

TEST(ApertureMarks, SideViewShowsTheBlockedAperture) {
  test::SharedGl* gl = test::shared_gl();
  if (!gl) return;
  Snapshot s = test::paper_bed_snapshot(0, 0);
  s.column_enabled = false;
  for (ApertureState& a : s.apertures) a.blocked = a.centre_y_m > 0.01f;  // behind the side view's cut at y = 0
  RenderOptions o;
  o.view = ViewPreset::side;
  RgbaImage image;
  ASSERT_TRUE(gl->scene->render(s, o, 800, 450, image));
  const Camera camera = SnapshotRenderer::camera_for(s, o, 800, 450);
  const Eigen::Vector2f at = camera.project_to_pixel({0.0f, 0.05f, static_cast<float>(s.mesh_z_m)}, 800, 450);
  const Eigen::Vector3f c = rgb(image, at);
  EXPECT_GT(c.x(), c.z() + 0.3f) << "no red where the marks stand edge-on: " << c.transpose();
}

TEST(PlotRenderer, SteepLineIsContinuous) {
  test::SharedGl* gl = test::shared_gl();
  if (!gl) return;
  PlotSpec spec;
  spec.x = {false, 0.0, 1.0};
  spec.y = {false, 0.0, 1.0};
  spec.legend = false;
  // From y = 0 to y = 1 within a thousandth of the x range: a near-vertical stroke.
  spec.series.push_back({"steep", {0.0, 0.5, 0.501, 1.0}, {0.0, 0.0, 1.0, 1.0}, PlotColour{0.9f, 0.1f, 0.1f, 1}});
  const PlotPrimitives p = layout_plot(spec, 600, 400, PlotStyle{}, gl->plots->text_measure());
  RgbaImage image;
  ASSERT_TRUE(gl->plots->render(p, image));
  const int x_mid = static_cast<int>(p.area.x_to_px(0.5005));
  const int top = static_cast<int>(std::ceil(p.area.y_to_px(1.0))) + 2;
  const int bottom = static_cast<int>(std::floor(p.area.y_to_px(0.0))) - 2;
  ASSERT_GT(bottom - top, 100);
  int gaps = 0;
  for (int y = top; y <= bottom; ++y) {
    bool red = false;
    for (int x = x_mid - 2; x <= x_mid + 2; ++x) {
      const Eigen::Vector3f c = rgb(image, x, y);
      red |= c.x() > 0.6f && c.y() < 0.45f;
    }
    gaps += red ? 0 : 1;
  }
  EXPECT_EQ(gaps, 0) << "rows of the steep segment without its colour";
}

}  // namespace
}  // namespace sievelab
