// A TriangleMesh uploaded to the GPU (position + normal per vertex), drawn with one call.
#pragma once
#include "render/gl_api.hpp"
#include "render/sieve_model.hpp"

namespace sievelab {

class GpuMesh {
 public:
  GpuMesh() = default;
  ~GpuMesh();
  GpuMesh(const GpuMesh&) = delete;
  GpuMesh& operator=(const GpuMesh&) = delete;

  // Replaces the contents (GL_STATIC_DRAW when uploaded once, GL_STREAM_DRAW per frame).
  void upload(const TriangleMesh& mesh, GLenum usage = GL_STATIC_DRAW);
  void draw() const;
  bool empty() const { return index_count_ == 0; }

 private:
  GLuint vao_ = 0, vertex_buffer_ = 0, index_buffer_ = 0;
  GLsizei index_count_ = 0;
};

}  // namespace sievelab
