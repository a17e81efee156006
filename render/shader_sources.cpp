#include "render/shader_sources.hpp"

#include <sstream>

namespace sievelab {
namespace {

const char* find_shader(std::string_view name) {
  for (const EmbeddedShader& shader : embedded_shaders()) {
    if (name == shader.name) return shader.source;
  }
  return nullptr;
}

bool expand(std::string_view name, std::string& out, std::string* error, int depth) {
  const char* text = find_shader(name);
  if (!text || depth > 4) {
    if (error) *error = text ? "shader include nesting too deep at " + std::string(name)
                             : "no embedded shader " + std::string(name);
    return false;
  }
  std::istringstream lines(text);
  const std::string directive = "#include \"";
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind(directive, 0) == 0 && line.size() > directive.size() + 1) {
      const std::string included = line.substr(directive.size(), line.find('"', directive.size()) - directive.size());
      if (!expand(included, out, error, depth + 1)) return false;
    } else {
      out += line;
      out += '\n';
    }
  }
  return true;
}

}  // namespace

bool shader_source(std::string_view name, std::string& out, std::string* error) {
  out.clear();
  return expand(name, out, error, 0);
}

}  // namespace sievelab
