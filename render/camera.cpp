#include "render/camera.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "core/sim/snapshot.hpp"

namespace sievelab {
namespace {

constexpr float kPi = 3.14159265358979f;

Eigen::Matrix4f look_at(const Eigen::Vector3f& eye, const Eigen::Vector3f& target, const Eigen::Vector3f& up) {
  const Eigen::Vector3f f = (target - eye).normalized();
  const Eigen::Vector3f s = f.cross(up).normalized();
  const Eigen::Vector3f u = s.cross(f);
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

// gluPerspective / glOrtho, the OpenGL conventions (clip z in [-w, w]).
Eigen::Matrix4f perspective(float fovy_rad, float aspect, float near_m, float far_m) {
  const float f = 1.0f / std::tan(fovy_rad / 2);
  Eigen::Matrix4f m = Eigen::Matrix4f::Zero();
  m(0, 0) = f / aspect;
  m(1, 1) = f;
  m(2, 2) = (far_m + near_m) / (near_m - far_m);
  m(2, 3) = 2 * far_m * near_m / (near_m - far_m);
  m(3, 2) = -1;
  return m;
}

Eigen::Matrix4f orthographic(float half_w, float half_h, float near_m, float far_m) {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m(0, 0) = 1 / half_w;
  m(1, 1) = 1 / half_h;
  m(2, 2) = -2 / (far_m - near_m);
  m(2, 3) = -(far_m + near_m) / (far_m - near_m);
  return m;
}

}  // namespace

bool parse_view_preset(const std::string& text, ViewPreset& out) {
  if (text == "oblique") out = ViewPreset::oblique;
  else if (text == "top") out = ViewPreset::top;
  else if (text == "side") out = ViewPreset::side;
  else return false;
  return true;
}

const char* to_string(ViewPreset view) {
  switch (view) {
    case ViewPreset::oblique: return "oblique";
    case ViewPreset::top: return "top";
    case ViewPreset::side: return "side";
  }
  return "?";
}

SceneExtent scene_extent(const Snapshot& snapshot) {
  SceneExtent e;
  // The column's size frames the view even when its wall is switched off, so that frames of
  // one run keep one framing.
  if (snapshot.column_diameter_m > 0) e.radius_m = static_cast<float>(snapshot.column_diameter_m / 2);
  else if (snapshot.mesh.column_radius_m > 0) e.radius_m = static_cast<float>(snapshot.mesh.column_radius_m);
  if (snapshot.column_height_m > 0) e.height_m = static_cast<float>(snapshot.column_height_m);
  // Mesh kind none has no underside (bottom_z_m = -inf): frame from the mid-plane then.
  const double underside = std::isfinite(snapshot.mesh.bottom_z_m) ? std::min(0.0, snapshot.mesh.bottom_z_m) : 0.0;
  e.bottom_z_m = static_cast<float>(underside + snapshot.mesh_z_m);
  return e;
}

Eigen::Vector2f Camera::project_to_pixel(const Eigen::Vector3f& world_m, int width_px, int height_px) const {
  const Eigen::Vector4f clip = projection * view * world_m.homogeneous();
  const float ndc_x = clip.x() / clip.w(), ndc_y = clip.y() / clip.w();
  return {(ndc_x + 1) / 2 * static_cast<float>(width_px), (1 - ndc_y) / 2 * static_cast<float>(height_px)};
}

Camera make_camera(ViewPreset view, const SceneExtent& extent, float aspect) {
  Camera c;
  const float r = extent.radius_m, h = extent.height_m;
  switch (view) {
    case ViewPreset::oblique: {
      // From 40 degrees above the mesh plane, 40 degrees round from -y, aimed low in the
      // column where the bed lies: the frame holds the mesh and the lower part of the wall.
      const float fovy = 30 * kPi / 180, elevation = 40 * kPi / 180, azimuth = -40 * kPi / 180;
      const Eigen::Vector3f target(0, 0, 0.2f * h);
      const float bounding_m = std::sqrt(r * r + 0.3f * h * 0.3f * h);
      const float fov_min = aspect >= 1 ? fovy : 2 * std::atan(std::tan(fovy / 2) * aspect);
      const float distance_m = 1.1f * bounding_m / std::sin(fov_min / 2);
      const Eigen::Vector3f direction(std::cos(elevation) * std::sin(azimuth), -std::cos(elevation) * std::cos(azimuth),
                                      std::sin(elevation));
      c.view = look_at(target + distance_m * direction, target, {0, 0, 1});
      c.projection = perspective(fovy, aspect, 0.05f * distance_m, distance_m + 4 * bounding_m);
      break;
    }
    case ViewPreset::top: {
      const float half_h = 1.08f * r / std::min(1.0f, aspect);
      const float eye_z = h + 1;
      c.view = look_at({0, 0, eye_z}, {0, 0, 0}, {0, 1, 0});
      c.projection = orthographic(half_h * aspect, half_h, 0.1f, eye_z - extent.bottom_z_m + 1);
      c.orthographic = true;
      break;
    }
    case ViewPreset::side: {
      // Looking along +y at the y = 0 cut; the near half (y < 0) is clipped away.
      const float bottom = extent.bottom_z_m - 0.05f * h, top = 1.02f * h;
      const float half_h = std::max(0.5f * (top - bottom), 1.05f * r / aspect);
      const float centre_z = 0.5f * (top + bottom);
      const float eye_y = -(r + 1);
      c.view = look_at({0, eye_y, centre_z}, {0, 0, centre_z}, {0, 0, 1});
      c.projection = orthographic(half_h * aspect, half_h, 0.1f, 2 * (r + 1));
      c.orthographic = true;
      c.clip_plane_world = {0, 1, 0, 0};
      break;
    }
  }
  return c;
}

}  // namespace sievelab
