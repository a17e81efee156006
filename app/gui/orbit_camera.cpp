#include "app/gui/orbit_camera.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace sievelab {
namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kFovy = 30 * kPi / 180;  // the oblique preset's

// A camera at `eye` looking at `target` (gluLookAt's convention, as render/camera.cpp): the
// rows of the rotation are the camera's right, up and backward axes in world coordinates.
Eigen::Matrix4f view_matrix(const Eigen::Vector3f& eye, const Eigen::Vector3f& target, const Eigen::Vector3f& up) {
  const Eigen::Vector3f backward = (eye - target).normalized();
  const Eigen::Vector3f right = up.cross(backward).normalized();
  Eigen::Matrix3f rotation;
  rotation << right.transpose(), backward.cross(right).transpose(), backward.transpose();
  Eigen::Affine3f view = Eigen::Affine3f::Identity();
  view.linear() = rotation;
  view.translation() = -(rotation * eye);
  return view.matrix();
}

// The framing distance of the oblique preset: the bed's bounding sphere fills the narrower
// field of view with 10% to spare.
float framing_distance_m(const SceneExtent& e, float aspect, float* bounding_m) {
  const float r = e.radius_m, h = e.height_m;
  *bounding_m = std::sqrt(r * r + 0.3f * h * 0.3f * h);
  const float fov_min = aspect >= 1 ? kFovy : 2 * std::atan(std::tan(kFovy / 2) * aspect);
  return 1.1f * *bounding_m / std::sin(fov_min / 2);
}

}  // namespace

void OrbitCamera::orbit(float dx_px, float dy_px) {
  constexpr float kRadPerPx = 0.008f;
  azimuth_rad -= dx_px * kRadPerPx;
  elevation_rad = std::clamp(elevation_rad + dy_px * kRadPerPx, -1.45f, 1.55f);  // not past the poles
}

void OrbitCamera::pan(float dx_px, float dy_px, float view_height_px, const SceneExtent& extent) {
  float bounding = 0;
  const float distance = zoom * framing_distance_m(extent, 1, &bounding);
  // a pixel at the target's depth spans this many metres
  const float m_per_px = 2 * distance * std::tan(kFovy / 2) / std::max(view_height_px, 1.0f);
  pan_right_m -= dx_px * m_per_px;
  pan_up_m += dy_px * m_per_px;
}

void OrbitCamera::zoom_by(float wheel_steps) { zoom = std::clamp(zoom * std::pow(0.9f, wheel_steps), 0.15f, 6.0f); }

Camera OrbitCamera::camera(const SceneExtent& extent, float aspect) const {
  float bounding = 0;
  const float distance = zoom * framing_distance_m(extent, aspect, &bounding);
  const Eigen::Vector3f direction(std::cos(elevation_rad) * std::sin(azimuth_rad),
                                  -std::cos(elevation_rad) * std::cos(azimuth_rad), std::sin(elevation_rad));
  const Eigen::Vector3f up(0, 0, 1);
  const Eigen::Vector3f right = (-direction).cross(up).normalized();
  const Eigen::Vector3f view_up = right.cross(-direction);
  const Eigen::Vector3f target = Eigen::Vector3f(0, 0, 0.2f * extent.height_m) + pan_right_m * right + pan_up_m * view_up;
  // The oblique preset's projection (its field of view and aspect handling), with the depth
  // range moved to this distance: near and far enter gluPerspective's third row only.
  Camera c = make_camera(ViewPreset::oblique, extent, aspect);
  const float near_m = 0.05f * distance, far_m = distance + 4 * bounding;
  c.projection(2, 2) = (far_m + near_m) / (near_m - far_m);
  c.projection(2, 3) = 2 * far_m * near_m / (near_m - far_m);
  c.view = view_matrix(target + distance * direction, target, up);
  return c;
}

}  // namespace sievelab
