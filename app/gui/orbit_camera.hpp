// The window's mouse camera: orbit (left drag), pan (right or middle drag) and zoom (wheel)
// around the bed, starting from the renderer's oblique preset (render/camera.cpp) so that the
// window and the PNG frames open on the same picture.
#pragma once
#include "render/camera.hpp"

namespace sievelab {

struct OrbitCamera {
  float azimuth_rad = -0.6981317f;   // -40 degrees round from -y, as the oblique preset
  float elevation_rad = 0.6981317f;  // 40 degrees above the mesh plane
  float zoom = 1;                    // distance divided by the framing distance
  float pan_right_m = 0, pan_up_m = 0;  // target offset in the view plane

  void orbit(float dx_px, float dy_px);
  void pan(float dx_px, float dy_px, float view_height_px, const SceneExtent& extent);
  void zoom_by(float wheel_steps);
  void reset() { *this = OrbitCamera{}; }

  Camera camera(const SceneExtent& extent, float aspect_width_over_height) const;
  bool operator==(const OrbitCamera&) const = default;
};

}  // namespace sievelab
