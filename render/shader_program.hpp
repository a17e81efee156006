// A linked GLSL program built from two embedded shaders, with uniform setters by name.
#pragma once
#include <string>

#include <Eigen/Core>

#include "render/gl_api.hpp"

namespace sievelab {

class ShaderProgram {
 public:
  ShaderProgram() = default;
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  // Compiles shaders/<vertex_name> and shaders/<fragment_name> (embedded) and links them.
  // Returns false with the compiler's log in *error.
  bool build(const char* vertex_name, const char* fragment_name, std::string* error);

  void use() const;
  GLuint id() const { return program_; }

  void set(const char* name, float value) const;
  void set(const char* name, int value) const;
  void set(const char* name, const Eigen::Vector2f& value) const;
  void set(const char* name, const Eigen::Vector3f& value) const;
  void set(const char* name, const Eigen::Vector4f& value) const;
  void set(const char* name, const Eigen::Matrix4f& value) const;

 private:
  GLuint program_ = 0;
};

}  // namespace sievelab
