// A GL context the renderer can draw in, whatever made it: OSMesa or EGL surfaceless here
// (off-screen), a GLFW window in the GUI. The renderer only ever asks for the entry points
// (get_proc_address) and draws into framebuffers it makes itself, so it never knows which.
//
// A window supplies its own (sketch for GLFW):
//   class GlfwContext final : public GlContext {
//    public:
//     explicit GlfwContext(GLFWwindow* w) : window_(w) {}
//     bool make_current() override { glfwMakeContextCurrent(window_); return true; }
//     GlGetProcAddress proc_address_function() const override {
//       return [](const char* name) { return reinterpret_cast<GlProc>(glfwGetProcAddress(name)); };
//     }
//     std::string kind() const override { return "GLFW"; }
//    private:
//     GLFWwindow* window_;
//   };
//   GlfwContext context(window);
//   activate_gl_context(context, &error);           // loads gl::* through GLFW
//   auto renderer = SnapshotRenderer::create(&error);
//   ... each frame: renderer->draw(snapshot, options, fb_width, fb_height);
// GL objects belong to the context they were made in: destroy renderers with it current.
#pragma once
#include <memory>
#include <string>

#include "render/gl_api.hpp"

namespace sievelab {

class GlContext {
 public:
  virtual ~GlContext() = default;
  // Makes this context current on the calling thread.
  virtual bool make_current() = 0;
  // The context's own loader (OSMesaGetProcAddress, eglGetProcAddress, glfwGetProcAddress).
  virtual GlGetProcAddress proc_address_function() const = 0;
  // "OSMesa", "EGL surfaceless", "GLFW", ...
  virtual std::string kind() const = 0;
};

enum class OffscreenBackend { automatic, osmesa, egl };

// "auto" | "osmesa" | "egl"
bool parse_offscreen_backend(const std::string& text, OffscreenBackend& out);

// Creates an off-screen OpenGL >= 3.3 core context, makes it current and loads the GL entry
// points through it. `automatic` tries EGL surfaceless first (OSMesa's successor), then
// OSMesa; the environment variable SIEVELAB_GL=osmesa|egl overrides it. Returns nullptr with
// the reason in *error when no back end works.
std::unique_ptr<GlContext> create_offscreen_context(OffscreenBackend backend = OffscreenBackend::automatic,
                                                    std::string* error = nullptr);

// Makes `context` current and loads the GL entry points through it (what
// create_offscreen_context does; the window calls it with its own GlContext).
bool activate_gl_context(GlContext& context, std::string* error = nullptr);

// Whether the current context draws on the CPU (Mesa's llvmpipe, softpipe, swrast, OpenSWR),
// by its GL_RENDERER string: then a frame costs tens of milliseconds of the cores that the
// simulation steps on.
bool software_renderer();

}  // namespace sievelab
