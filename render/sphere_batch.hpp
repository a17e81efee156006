// Instanced sphere impostors: one quad drawn per sphere, ray-cast in shaders/sphere.frag.
#pragma once
#include <vector>

#include <Eigen/Core>

#include "render/gl_api.hpp"

namespace sievelab {

struct SphereInstance {
  Eigen::Vector4f centre_radius_m;  // world centre xyz, radius
  Eigen::Vector3f colour;
};

class SphereBatch {
 public:
  SphereBatch() = default;
  ~SphereBatch();
  SphereBatch(const SphereBatch&) = delete;
  SphereBatch& operator=(const SphereBatch&) = delete;

  void upload(const std::vector<SphereInstance>& spheres, GLenum usage = GL_STREAM_DRAW);
  // Draws with the sphere program in use.
  void draw() const;
  std::size_t size() const { return count_; }

 private:
  GLuint vao_ = 0, corner_buffer_ = 0, instance_buffer_ = 0;
  std::size_t count_ = 0;
  std::vector<float> staging_;  // (count x 7), kept to avoid a reallocation per frame
};

}  // namespace sievelab
