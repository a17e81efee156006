// The GLSL sources of shaders/, embedded at build time (see embed_shaders.cmake).
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace sievelab {

struct EmbeddedShader {
  const char* name;    // file name in shaders/, e.g. "sphere.frag"
  const char* source;  // its text as it was at build time
};

const std::vector<EmbeddedShader>& embedded_shaders();

// The source of shader `name` with every `#include "other.glsl"` line replaced by that
// embedded file (GLSL has no includes). Returns false with the reason in *error when a name
// is unknown.
bool shader_source(std::string_view name, std::string& out, std::string* error = nullptr);

}  // namespace sievelab
