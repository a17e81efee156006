#include "render/gpu_mesh.hpp"

namespace sievelab {

GpuMesh::~GpuMesh() {
  if (vao_) {
    gl::DeleteVertexArrays(1, &vao_);
    const GLuint buffers[] = {vertex_buffer_, index_buffer_};
    gl::DeleteBuffers(2, buffers);
  }
}

void GpuMesh::upload(const TriangleMesh& mesh, GLenum usage) {
  if (!vao_) {
    gl::GenVertexArrays(1, &vao_);
    gl::GenBuffers(1, &vertex_buffer_);
    gl::GenBuffers(1, &index_buffer_);
    gl::BindVertexArray(vao_);
    gl::BindBuffer(GL_ARRAY_BUFFER, vertex_buffer_);
    gl::BindBuffer(GL_ELEMENT_ARRAY_BUFFER, index_buffer_);  // recorded in the VAO
    const GLsizei stride = 6 * sizeof(float);
    gl::EnableVertexAttribArray(0);
    gl::VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
    gl::EnableVertexAttribArray(1);
    gl::VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(3 * sizeof(float)));
  }
  gl::BindVertexArray(vao_);
  gl::BindBuffer(GL_ARRAY_BUFFER, vertex_buffer_);
  gl::BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.vertices.size() * sizeof(float)), mesh.vertices.data(), usage);
  gl::BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
                 mesh.indices.data(), usage);
  index_count_ = static_cast<GLsizei>(mesh.indices.size());
  gl::BindVertexArray(0);
}

void GpuMesh::draw() const {
  if (index_count_ == 0) return;
  gl::BindVertexArray(vao_);
  gl::DrawElements(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr);
  gl::BindVertexArray(0);
}

}  // namespace sievelab
