#include "render/shader_program.hpp"

#include <vector>

#include "render/shader_sources.hpp"

namespace sievelab {
namespace {

GLuint compile(GLenum stage, const char* name, std::string* error) {
  std::string source;
  if (!shader_source(name, source, error)) return 0;
  const GLuint shader = gl::CreateShader(stage);
  const char* text = source.c_str();
  gl::ShaderSource(shader, 1, &text, nullptr);
  gl::CompileShader(shader);
  GLint ok = GL_FALSE;
  gl::GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    gl::GetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(static_cast<std::size_t>(length) + 1, '\0');
    gl::GetShaderInfoLog(shader, length, nullptr, log.data());
    if (error) *error = std::string(name) + ": " + log.data();
    gl::DeleteShader(shader);
    return 0;
  }
  return shader;
}

}  // namespace

ShaderProgram::~ShaderProgram() {
  if (program_) gl::DeleteProgram(program_);
}

bool ShaderProgram::build(const char* vertex_name, const char* fragment_name, std::string* error) {
  const GLuint vertex = compile(GL_VERTEX_SHADER, vertex_name, error);
  if (!vertex) return false;
  const GLuint fragment = compile(GL_FRAGMENT_SHADER, fragment_name, error);
  if (!fragment) {
    gl::DeleteShader(vertex);
    return false;
  }
  program_ = gl::CreateProgram();
  gl::AttachShader(program_, vertex);
  gl::AttachShader(program_, fragment);
  gl::LinkProgram(program_);
  gl::DeleteShader(vertex);  // flagged; freed with the program
  gl::DeleteShader(fragment);
  GLint ok = GL_FALSE;
  gl::GetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    char log[2048] = {};
    gl::GetProgramInfoLog(program_, sizeof log - 1, nullptr, log);
    if (error) *error = std::string(vertex_name) + " + " + fragment_name + ": " + log;
    gl::DeleteProgram(program_);
    program_ = 0;
    return false;
  }
  return true;
}

void ShaderProgram::use() const { gl::UseProgram(program_); }

void ShaderProgram::set(const char* name, float value) const {
  gl::Uniform1f(gl::GetUniformLocation(program_, name), value);
}
void ShaderProgram::set(const char* name, int value) const {
  gl::Uniform1i(gl::GetUniformLocation(program_, name), value);
}
void ShaderProgram::set(const char* name, const Eigen::Vector2f& v) const {
  gl::Uniform2f(gl::GetUniformLocation(program_, name), v.x(), v.y());
}
void ShaderProgram::set(const char* name, const Eigen::Vector3f& v) const {
  gl::Uniform3f(gl::GetUniformLocation(program_, name), v.x(), v.y(), v.z());
}
void ShaderProgram::set(const char* name, const Eigen::Vector4f& v) const {
  gl::Uniform4f(gl::GetUniformLocation(program_, name), v.x(), v.y(), v.z(), v.w());
}
void ShaderProgram::set(const char* name, const Eigen::Matrix4f& m) const {
  // Eigen stores column-major, as GL expects.
  gl::UniformMatrix4fv(gl::GetUniformLocation(program_, name), 1, GL_FALSE, m.data());
}

}  // namespace sievelab
