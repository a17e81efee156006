// The off-screen back ends behind create_offscreen_context (internal to render/).
#pragma once
#include <memory>
#include <string>

#include "render/gl_context.hpp"

namespace sievelab {

// Each returns nullptr with the reason in *error when its library is absent from the build or
// the driver refuses a 3.3 core context.
std::unique_ptr<GlContext> create_osmesa_context(std::string* error);
std::unique_ptr<GlContext> create_egl_surfaceless_context(std::string* error);

}  // namespace sievelab
