#include "render/sphere_batch.hpp"

namespace sievelab {

SphereBatch::~SphereBatch() {
  if (vao_) {
    gl::DeleteVertexArrays(1, &vao_);
    const GLuint buffers[] = {corner_buffer_, instance_buffer_};
    gl::DeleteBuffers(2, buffers);
  }
}

void SphereBatch::upload(const std::vector<SphereInstance>& spheres, GLenum usage) {
  if (!vao_) {
    gl::GenVertexArrays(1, &vao_);
    gl::GenBuffers(1, &corner_buffer_);
    gl::GenBuffers(1, &instance_buffer_);
    gl::BindVertexArray(vao_);
    const float corners[] = {-1, -1, 1, -1, -1, 1, 1, 1};  // a triangle strip
    gl::BindBuffer(GL_ARRAY_BUFFER, corner_buffer_);
    gl::BufferData(GL_ARRAY_BUFFER, sizeof corners, corners, GL_STATIC_DRAW);
    gl::EnableVertexAttribArray(0);
    gl::VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
    gl::BindBuffer(GL_ARRAY_BUFFER, instance_buffer_);
    const GLsizei stride = 7 * sizeof(float);
    gl::EnableVertexAttribArray(1);
    gl::VertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, stride, nullptr);
    gl::VertexAttribDivisor(1, 1);
    gl::EnableVertexAttribArray(2);
    gl::VertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(4 * sizeof(float)));
    gl::VertexAttribDivisor(2, 1);
    gl::BindVertexArray(0);
  }
  staging_.clear();
  staging_.reserve(spheres.size() * 7);
  for (const SphereInstance& s : spheres) {
    staging_.insert(staging_.end(), {s.centre_radius_m.x(), s.centre_radius_m.y(), s.centre_radius_m.z(),
                                     s.centre_radius_m.w(), s.colour.x(), s.colour.y(), s.colour.z()});
  }
  gl::BindBuffer(GL_ARRAY_BUFFER, instance_buffer_);
  gl::BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(staging_.size() * sizeof(float)), staging_.data(), usage);
  count_ = spheres.size();
}

void SphereBatch::draw() const {
  if (count_ == 0) return;
  gl::BindVertexArray(vao_);
  gl::DrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(count_));
  gl::BindVertexArray(0);
}

}  // namespace sievelab
