#include "render/gl_context.hpp"

#include <cstdlib>
#include <string>

#include "render/gl_api.hpp"
#include "render/offscreen_backends.hpp"

namespace sievelab {

bool parse_offscreen_backend(const std::string& text, OffscreenBackend& out) {
  if (text == "auto") out = OffscreenBackend::automatic;
  else if (text == "osmesa") out = OffscreenBackend::osmesa;
  else if (text == "egl") out = OffscreenBackend::egl;
  else return false;
  return true;
}

bool activate_gl_context(GlContext& context, std::string* error) {
  if (!context.make_current()) {
    if (error) *error = context.kind() + ": could not make the context current";
    return false;
  }
  std::string missing;
  if (!load_gl_functions(context.proc_address_function(), &missing)) {
    if (error) *error = context.kind() + ": no entry point " + missing;
    return false;
  }
  return true;
}

bool software_renderer() {
  const GLubyte* name = gl::GetString(GL_RENDERER);
  if (!name) return false;
  const std::string renderer(reinterpret_cast<const char*>(name));
  for (const char* cpu : {"llvmpipe", "softpipe", "swrast", "SWR", "Software Rasterizer"})
    if (renderer.find(cpu) != std::string::npos) return true;
  return false;
}

std::unique_ptr<GlContext> create_offscreen_context(OffscreenBackend backend, std::string* error) {
  if (backend == OffscreenBackend::automatic) {
    const char* forced = std::getenv("SIEVELAB_GL");
    if (forced) parse_offscreen_backend(forced, backend);
  }
  std::string reasons;
  auto attempt = [&](auto create) -> std::unique_ptr<GlContext> {
    std::string why;
    std::unique_ptr<GlContext> context = create(&why);
    if (context && activate_gl_context(*context, &why)) return context;
    reasons += (reasons.empty() ? "" : "; ") + why;
    return nullptr;
  };
  std::unique_ptr<GlContext> context;
  if (backend != OffscreenBackend::osmesa) context = attempt(create_egl_surfaceless_context);
  if (!context && backend != OffscreenBackend::egl) context = attempt(create_osmesa_context);
  if (!context && error) *error = "no off-screen OpenGL 3.3 context: " + reasons;
  return context;
}

}  // namespace sievelab
