// Pixels of rendered snapshots: size, particle colours at their projected centres, depth of
// impostors against geometry, blocked apertures in the top view, an empty scene, the mesh
// moving with the vibration.
#include "render/snapshot_renderer.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include <Eigen/Geometry>  // cross, inverse

#include "render/camera.hpp"
#include "tests/render/render_context.hpp"
#include "tests/render/render_fixtures.hpp"

namespace sievelab {
namespace {

using test::channel_distance;
using test::rgb;

// At a sphere's centre pixel the surface faces the camera; lighting.glsl shades it 0.35 +
// 0.65 cos(angle to the light) of the base colour plus a highlight. The light is 30 degrees off
// the view axis, and in perspective the normal at the centre pixel tilts up to 10 degrees more
// for the positions below: a factor 0.80 to 0.92 and a highlight of at most 0.03, i.e. within
// 0.15 of the base colour per channel. The two size colours differ by 0.65 and more in red and
// blue, so a swapped or missed particle fails.
constexpr float kCentreShadingTolerance = 0.15f;
// Unlit colours (background, highlights) come back exactly but for 8-bit rounding.
constexpr float kExactTolerance = 1.5f / 255;

RenderOptions view_options(ViewPreset view) {
  RenderOptions o;
  o.view = view;
  return o;
}

TEST(SnapshotRenderer, PngHasTheRequestedSize) {
  test::SharedGl* gl = test::shared_gl();
  if (!gl) return;
  const std::string path = (std::filesystem::temp_directory_path() / "sievelab_render_size_test.png").string();
  std::string error;
  ASSERT_TRUE(write_snapshot_png(*gl->scene, test::paper_bed_snapshot(20, 20), {}, 333, 217, path, &error)) << error;
  RgbaImage back;
  ASSERT_TRUE(read_png(path, back));
  EXPECT_EQ(back.width, 333);
  EXPECT_EQ(back.height, 217);
  for (int y = 0; y < back.height; y += 7) {
    for (int x = 0; x < back.width; x += 7) ASSERT_EQ(back.at(x, y)[3], 255) << "frames are opaque";
  }
  std::filesystem::remove(path);
}

TEST(SnapshotRenderer, ParticleCentrePixelHasItsSizeClassColour) {
  test::SharedGl* gl = test::shared_gl();
  if (!gl) return;
  Snapshot s = test::paper_bed_snapshot(0, 0);
  s.column_enabled = false;  // its translucent near half would tint the oblique view
  // Spread over the frame (off the image centre too, where perspective tilts the normal), on
  // the y = 0.01 plane so that the side cut keeps them.
  test::add_particle(s, -0.05f, 0.01f, 0.02f, 3.5e-3f, SizeClass::small);
  test::add_particle(s, 0.04f, 0.01f, 0.05f, 5.25e-3f, SizeClass::large);
  test::add_particle(s, 0.07f, 0.03f, 0.01f, 3.5e-3f, SizeClass::small);
  test::add_particle(s, -0.02f, 0.06f, 0.08f, 5.25e-3f, SizeClass::large);
  const Palette palette;
  for (ViewPreset view : {ViewPreset::oblique, ViewPreset::top, ViewPreset::side}) {
    const RenderOptions o = view_options(view);
    RgbaImage image;
    ASSERT_TRUE(gl->scene->render(s, o, 640, 360, image));
    const Camera camera = SnapshotRenderer::camera_for(s, o, 640, 360);
    for (std::size_t i = 0; i < s.x_m.size(); ++i) {
      if (view == ViewPreset::side && i == 3) continue;  // behind particle 1 seen from the side
      const Eigen::Vector2f centre = camera.project_to_pixel({s.x_m[i], s.y_m[i], s.z_m[i]}, 640, 360);
      const Eigen::Vector3f expected = s.size_class[i] == SizeClass::small ? palette.small_particle : palette.large_particle;
      const Eigen::Vector3f other = s.size_class[i] == SizeClass::small ? palette.large_particle : palette.small_particle;
      const Eigen::Vector3f got = rgb(image, centre);
      EXPECT_LE(channel_distance(got, expected), kCentreShadingTolerance)
          << to_string(view) << " particle " << i << " at " << centre.transpose() << " is " << got.transpose();
      EXPECT_GT(channel_distance(got, other), 0.5f) << to_string(view) << " particle " << i;
    }
  }
}

TEST(SnapshotRenderer, ImpostorDepthIsTheSphereSurfaceNotItsQuad) {
  // A sphere half sunk into a floor, seen from the top: where the sphere's surface lies below
  // the floor the floor must show, although the impostor's quad lies above the floor there.
  test::SharedGl* gl = test::shared_gl();
  if (!gl) return;
  Snapshot s = test::empty_snapshot();
  s.column_enabled = false;
  s.mesh = test::paper_mesh(MeshKind::floor);
  const float r = 0.02f, depth = 0.012f;  // visible cap radius sqrt(r^2 - depth^2) = 16 mm
  test::add_particle(s, 0, 0, -depth, r, SizeClass::large);
  const RenderOptions o = view_options(ViewPreset::top);
  RgbaImage image;
  ASSERT_TRUE(gl->scene->render(s, o, 500, 500, image));
  const Camera camera = SnapshotRenderer::camera_for(s, o, 500, 500);
  const Palette palette;
  const float floor_lit = 0.35f + 0.65f * Eigen::Vector3f(-0.35f, 0.45f, 1.0f).normalized().z();  // faces the eye
  const Eigen::Vector3f floor_colour = palette.mesh * floor_lit;
  const Eigen::Vector2f inside = camera.project_to_pixel({0.012f, 0, 0}, 500, 500);   // sphere top at +4 mm
  const Eigen::Vector2f outside = camera.project_to_pixel({0.018f, 0, 0}, 500, 500);  // surface at -3.3 mm
  EXPECT_LE(channel_distance(rgb(image, outside), floor_colour), 0.06f) << rgb(image, outside).transpose();
  EXPECT_GT(channel_distance(rgb(image, inside), floor_colour), 0.2f) << rgb(image, inside).transpose();
  EXPECT_LT(rgb(image, inside).x(), rgb(image, inside).z()) << "the sphere is blue";
}

TEST(SnapshotRenderer, ImpostorHoldsTheWholeSilhouetteOffAxis) {
  // A big sphere near a corner of the perspective view, where its silhouette is widest
  // compared with a quad facing the view axis. The circle of 0.95 r about the centre, across
  // the eye ray, lies inside the silhouette (whose radius there is r D / sqrt(D^2 - r^2)): all
  // of it must show the sphere.
  test::SharedGl* gl = test::shared_gl();
  if (!gl) return;
  Snapshot s = test::empty_snapshot();
  const RenderOptions o = view_options(ViewPreset::oblique);
  const Camera camera = SnapshotRenderer::camera_for(s, o, 640, 360);
  // Centre on the eye ray through pixel (110, 70) of 640 x 360, 0.35 m from the eye.
  const Eigen::Matrix4f unproject = (camera.projection * camera.view).inverse();
  const float ndc_x = 110.0f / 640 * 2 - 1, ndc_y = 1 - 70.0f / 360 * 2;
  const Eigen::Vector4f near_h = unproject * Eigen::Vector4f(ndc_x, ndc_y, -1, 1);
  const Eigen::Vector4f far_h = unproject * Eigen::Vector4f(ndc_x, ndc_y, 1, 1);
  const Eigen::Vector3f near_m = near_h.head<3>() / near_h.w(), far_m = far_h.head<3>() / far_h.w();
  const Eigen::Vector3f eye = camera.view.inverse().col(3).head<3>();
  const Eigen::Vector3f centre = eye + 0.35f * (far_m - near_m).normalized();
  const float r = 0.02f;
  const Eigen::Vector2f c_px = camera.project_to_pixel(centre, 640, 360);
  ASSERT_NEAR(c_px.x(), 110, 0.5);
  ASSERT_NEAR(c_px.y(), 70, 0.5);
  test::add_particle(s, centre.x(), centre.y(), centre.z(), r, SizeClass::large);
  RgbaImage image;
  ASSERT_TRUE(gl->scene->render(s, o, 640, 360, image));
  const Eigen::Vector3f axis = (centre - eye).normalized();
  const Eigen::Vector3f e1 = axis.cross(Eigen::Vector3f::UnitZ()).normalized(), e2 = axis.cross(e1);
  const Palette palette;
  for (int k = 0; k < 24; ++k) {
    const float phi = 2 * 3.14159265f * k / 24;
    const Eigen::Vector3f rim = centre + 0.95f * r * (std::cos(phi) * e1 + std::sin(phi) * e2);
    const Eigen::Vector2f px = camera.project_to_pixel(rim, 640, 360);
    EXPECT_GT(channel_distance(rgb(image, px), palette.background), 0.1f) << "rim point " << k << " at " << px.transpose();
  }
}

TEST(SnapshotRenderer, BlockedApertureShowsTheBlockedColourInTheTopView) {
  test::SharedGl* gl = test::shared_gl();
  if (!gl) return;
  Snapshot s = test::paper_bed_snapshot(0, 0);
  ASSERT_GT(s.apertures.size(), 100u);
  ApertureState& blocked = s.apertures[37];
  const ApertureState& open = s.apertures[38];
  blocked.blocked = true;
  const RenderOptions o = view_options(ViewPreset::top);
  RgbaImage image;
  ASSERT_TRUE(gl->scene->render(s, o, 800, 800, image));
  const Camera camera = SnapshotRenderer::camera_for(s, o, 800, 800);
  const float z = static_cast<float>(s.mesh_z_m);
  const Palette palette;
  const Eigen::Vector3f at_blocked = rgb(image, camera.project_to_pixel({blocked.centre_x_m, blocked.centre_y_m, z}, 800, 800));
  const Eigen::Vector3f at_open = rgb(image, camera.project_to_pixel({open.centre_x_m, open.centre_y_m, z}, 800, 800));
  EXPECT_LE(channel_distance(at_blocked, palette.blocked_aperture), kExactTolerance) << at_blocked.transpose();
  EXPECT_GT(channel_distance(at_open, palette.blocked_aperture), 0.5f) << at_open.transpose();
  EXPECT_LE(channel_distance(at_open, palette.background), kExactTolerance) << "an open aperture shows what is below";

  // With the blocking particle sitting in it, the map still reads red through the bed.
  test::add_particle(s, blocked.centre_x_m, blocked.centre_y_m, static_cast<float>(s.mesh.top_z_m) + z + 2e-3f,
                     5.25e-3f, SizeClass::large);
  ASSERT_TRUE(gl->scene->render(s, o, 800, 800, image));
  const Eigen::Vector3f covered = rgb(image, camera.project_to_pixel({blocked.centre_x_m, blocked.centre_y_m, z}, 800, 800));
  EXPECT_GT(covered.x(), covered.z() + 0.15f) << covered.transpose();
}

TEST(SnapshotRenderer, EmptySnapshotIsBackgroundOnly) {
  test::SharedGl* gl = test::shared_gl();
  if (!gl) return;
  const Palette palette;
  for (ViewPreset view : {ViewPreset::oblique, ViewPreset::top, ViewPreset::side}) {
    RgbaImage image;
    ASSERT_TRUE(gl->scene->render(test::empty_snapshot(), view_options(view), 320, 240, image));
    float worst = 0;
    for (int y = 0; y < image.height; ++y) {
      for (int x = 0; x < image.width; ++x) worst = std::max(worst, channel_distance(rgb(image, x, y), palette.background));
    }
    EXPECT_LE(worst, kExactTolerance) << to_string(view);
  }
}

// Lowest image row (largest y) in column x that is not background.
int lowest_drawn_row(const RgbaImage& image, int x, const Eigen::Vector3f& background) {
  for (int y = image.height - 1; y >= 0; --y) {
    if (channel_distance(rgb(image, x, y), background) > 0.05f) return y;
  }
  return -1;
}

TEST(SnapshotRenderer, MeshMovesWithTheVibrationDisplacement) {
  test::SharedGl* gl = test::shared_gl();
  if (!gl) return;
  Snapshot s = test::empty_snapshot();
  s.mesh = test::paper_mesh(MeshKind::plate);
  s.column_diameter_m = 0.2;
  const RenderOptions o = view_options(ViewPreset::side);
  const Palette palette;
  RgbaImage at_rest, lifted;
  ASSERT_TRUE(gl->scene->render(s, o, 800, 450, at_rest));
  const Camera camera = SnapshotRenderer::camera_for(s, o, 800, 450);  // the framing of z = 0
  s.mesh_z_m = 4e-3;
  RenderOptions same_camera = o;
  same_camera.camera = camera;
  ASSERT_TRUE(gl->scene->render(s, same_camera, 800, 450, lifted));
  const float expected_px = camera.project_to_pixel({0, 0, 0}, 800, 450).y() - camera.project_to_pixel({0, 0, 4e-3f}, 800, 450).y();
  ASSERT_GT(expected_px, 10);
  for (int x : {300, 400, 500}) {
    const int rest = lowest_drawn_row(at_rest, x, palette.background), up = lowest_drawn_row(lifted, x, palette.background);
    ASSERT_GE(rest, 0);
    EXPECT_NEAR(rest - up, expected_px, 1.5) << "column " << x;
  }
}

TEST(SnapshotRenderer, ColumnWallTintsOnlyWhenEnabled) {
  test::SharedGl* gl = test::shared_gl();
  if (!gl) return;
  Snapshot s = test::empty_snapshot();
  s.column_enabled = true;
  const RenderOptions o = view_options(ViewPreset::oblique);
  const Camera camera = SnapshotRenderer::camera_for(s, o, 400, 300);
  const Eigen::Vector2f wall = camera.project_to_pixel({0, 0.1f, 0.1f}, 400, 300);  // far side of the wall
  const Palette palette;
  RgbaImage with, without;
  ASSERT_TRUE(gl->scene->render(s, o, 400, 300, with));
  s.column_enabled = false;
  ASSERT_TRUE(gl->scene->render(s, o, 400, 300, without));
  EXPECT_GT(channel_distance(rgb(with, wall), palette.background), 0.03f);
  EXPECT_LE(channel_distance(rgb(without, wall), palette.background), kExactTolerance);
}

// The side cut removes the sieve on the cut-away side and keeps it on the other: seen from
// above with the side view's cut (y >= 0 kept), the solid floor shows only at y > 0.
TEST(SnapshotRenderer, SideCutRemovesTheSieveOnTheCutAwaySideOnly) {
  test::SharedGl* gl = test::shared_gl();
  if (!gl) return;
  Snapshot s = test::empty_snapshot();
  s.mesh = test::paper_mesh(MeshKind::floor);
  s.column_diameter_m = 0.2;
  RenderOptions o = view_options(ViewPreset::top);
  Camera camera = SnapshotRenderer::camera_for(s, o, 400, 400);
  const Palette palette;
  for (const bool cut : {false, true}) {
    camera.clip_plane_world = cut ? Eigen::Vector4f(0, 1, 0, 0) : Eigen::Vector4f(0, 0, 0, 1);
    o.camera = camera;
    RgbaImage image;
    ASSERT_TRUE(gl->scene->render(s, o, 400, 400, image));
    for (const float x : {-0.05f, 0.0f, 0.05f}) {
      const float z = static_cast<float>(s.mesh.top_z_m);
      const Eigen::Vector2f kept = camera.project_to_pixel({x, 0.05f, z}, 400, 400);
      const Eigen::Vector2f away = camera.project_to_pixel({x, -0.05f, z}, 400, 400);
      EXPECT_GT(channel_distance(rgb(image, kept), palette.background), 0.1f) << "x = " << x << ", cut " << cut;
      if (cut) EXPECT_LE(channel_distance(rgb(image, away), palette.background), kExactTolerance) << "x = " << x;
      else EXPECT_GT(channel_distance(rgb(image, away), palette.background), 0.1f) << "x = " << x;
    }
  }
}

}  // namespace
}  // namespace sievelab
