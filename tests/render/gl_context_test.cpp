// Both off-screen back ends give a GL 3.3+ core context, and the renderer, which never knows
// which one it runs in, draws the same frame in each.
#include "render/gl_context.hpp"

#include <gtest/gtest.h>

#include <cstring>

#include "render/snapshot_renderer.hpp"
#include "tests/render/render_fixtures.hpp"

namespace sievelab {
namespace {

TEST(GlContext, ParsesBackendNames) {
  OffscreenBackend b = OffscreenBackend::automatic;
  EXPECT_TRUE(parse_offscreen_backend("egl", b));
  EXPECT_EQ(b, OffscreenBackend::egl);
  EXPECT_TRUE(parse_offscreen_backend("osmesa", b));
  EXPECT_EQ(b, OffscreenBackend::osmesa);
  EXPECT_TRUE(parse_offscreen_backend("auto", b));
  EXPECT_EQ(b, OffscreenBackend::automatic);
  EXPECT_FALSE(parse_offscreen_backend("glx", b));
}

RgbaImage frame_in(OffscreenBackend backend, std::string& kind) {
  std::string error;
  std::unique_ptr<GlContext> context = create_offscreen_context(backend, &error);
  EXPECT_TRUE(context) << error;
  if (!context) return {};
  kind = context->kind();
  GLint major = 0;
  gl::GetIntegerv(GL_MAJOR_VERSION, &major);
  EXPECT_GE(major, 3);
  std::unique_ptr<SnapshotRenderer> renderer = SnapshotRenderer::create(&error);
  EXPECT_TRUE(renderer) << error;
  RgbaImage image;
  Snapshot s = test::paper_bed_snapshot(40, 40);
  s.apertures[10].blocked = true;
  if (renderer) {
    EXPECT_TRUE(renderer->render(s, RenderOptions{}, 200, 120, image, &error)) << error;
  }
  return image;
}

TEST(GlContext, OsmesaAndEglDrawTheSameFrame) {
  std::string osmesa_kind, egl_kind;
  const RgbaImage a = frame_in(OffscreenBackend::osmesa, osmesa_kind);
  const RgbaImage b = frame_in(OffscreenBackend::egl, egl_kind);
  EXPECT_EQ(osmesa_kind, "OSMesa");
  EXPECT_EQ(egl_kind, "EGL surfaceless");
  ASSERT_EQ(a.pixels.size(), b.pixels.size());
  ASSERT_FALSE(a.pixels.empty());
  // Both are Mesa's llvmpipe here, so the frames agree to the bit; another driver behind EGL
  // would differ by rounding only, hence a tolerance of 2/255 rather than equality.
  int worst = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) worst = std::max(worst, std::abs(a.pixels[i] - b.pixels[i]));
  EXPECT_LE(worst, 2);
}

}  // namespace
}  // namespace sievelab
