// Camera presets over the column: "oblique" (perspective, from above and aside), "top"
// (orthographic, straight down on the mesh: the blocking map of the paper's Figs. 11-12) and
// "side" (orthographic, along +y, the near half cut away at y = 0).
#pragma once
#include <string>

#include <Eigen/Core>

namespace sievelab {

struct Snapshot;

enum class ViewPreset { oblique, top, side };

// "oblique" | "top" | "side"
bool parse_view_preset(const std::string& text, ViewPreset& out);
const char* to_string(ViewPreset view);

// What the camera frames: the column (or, without one, the same region the column would take).
struct SceneExtent {
  float radius_m = 0.1f;
  float height_m = 0.15f;
  float bottom_z_m = 0;  // lowest drawn point (mesh underside, with the vibration offset)
};
SceneExtent scene_extent(const Snapshot& snapshot);

struct Camera {
  Eigen::Matrix4f view = Eigen::Matrix4f::Identity();        // world -> view (camera looks down -z)
  Eigen::Matrix4f projection = Eigen::Matrix4f::Identity();  // view -> clip
  bool orthographic = false;
  // Geometry with dot(clip_plane_world, (p, 1)) < 0 is not drawn; (0, 0, 0, 1) keeps all.
  Eigen::Vector4f clip_plane_world{0, 0, 0, 1};
  bool cuts() const { return clip_plane_world != Eigen::Vector4f(0, 0, 0, 1); }

  // Pixel position of a world point: x right, y down from the top-left corner of a
  // width x height image, in the same units as pixel indices (pixel (i, j) covers [i, i+1)).
  Eigen::Vector2f project_to_pixel(const Eigen::Vector3f& world_m, int width_px, int height_px) const;
};

Camera make_camera(ViewPreset view, const SceneExtent& extent, float aspect_width_over_height);

}  // namespace sievelab
