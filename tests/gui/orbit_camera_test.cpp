// The window's mouse camera opens on the renderer's oblique preset (the window and the PNG
// frames show the same picture) and moves as a person expects: orbiting keeps the distance,
// the wheel comes closer, panning moves the target across the view.
#include "app/gui/orbit_camera.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

namespace sievelab {
namespace {

Eigen::Vector3f eye_of(const Camera& c) { return (c.view.inverse() * Eigen::Vector4f(0, 0, 0, 1)).head<3>(); }
// The point straight ahead at distance d.
Eigen::Vector3f ahead_of(const Camera& c, float d) { return (c.view.inverse() * Eigen::Vector4f(0, 0, -d, 1)).head<3>(); }

TEST(OrbitCamera, OpensOnTheRenderersObliquePreset) {
  const SceneExtent extent;  // the paper's column: r = 0.1 m, h = 0.15 m
  for (float aspect : {1.6f, 1.0f, 0.7f}) {
    const Camera orbit = OrbitCamera{}.camera(extent, aspect);
    const Camera preset = make_camera(ViewPreset::oblique, extent, aspect);
    // float matrices of entries ~1 (translations ~1 m): agreement to rounding
    EXPECT_LT((orbit.view - preset.view).cwiseAbs().maxCoeff(), 1e-5f) << "aspect " << aspect;
    EXPECT_LT((orbit.projection - preset.projection).cwiseAbs().maxCoeff(), 1e-4f) << "aspect " << aspect;
  }
}

TEST(OrbitCamera, OrbitKeepsTheDistanceAndZoomComesCloser) {
  const SceneExtent extent;
  OrbitCamera camera;
  const Eigen::Vector3f target(0, 0, 0.2f * extent.height_m);  // the preset's aim, low in the column
  const float d0 = (eye_of(camera.camera(extent, 1.5f)) - target).norm();
  camera.orbit(300, -120);
  const Camera moved = camera.camera(extent, 1.5f);
  EXPECT_NEAR((eye_of(moved) - target).norm(), d0, 1e-4f * d0);
  EXPECT_GT((eye_of(moved) - eye_of(OrbitCamera{}.camera(extent, 1.5f))).norm(), 0.2f * d0);  // it did move
  EXPECT_LT((ahead_of(moved, d0) - target).norm(), 1e-4f * d0);  // still aimed at the bed
  camera.zoom_by(2);  // two wheel steps in: 0.9^2 of the distance
  EXPECT_NEAR((eye_of(camera.camera(extent, 1.5f)) - target).norm(), 0.81f * d0, 1e-3f * d0);
}

TEST(OrbitCamera, PanMovesTheTargetAcrossTheView) {
  const SceneExtent extent;
  OrbitCamera camera;
  const Camera before = camera.camera(extent, 1.5f);
  camera.pan(-100, 0, 600, extent);  // drag left: the scene follows the mouse, the camera goes right
  const Camera after = camera.camera(extent, 1.5f);
  const Eigen::Vector3f shift = eye_of(after) - eye_of(before);
  const Eigen::Vector3f right = before.view.block<1, 3>(0, 0).transpose();  // camera x axis in world
  EXPECT_GT(shift.dot(right), 0);
  EXPECT_NEAR(shift.norm(), shift.dot(right), 1e-5f);  // purely sideways: same direction of view
  EXPECT_LT((after.view.block<3, 3>(0, 0) - before.view.block<3, 3>(0, 0)).cwiseAbs().maxCoeff(), 1e-6f);
}

}  // namespace
}  // namespace sievelab
