// EGL on Mesa's surfaceless platform (EGL_MESA_platform_surfaceless): an off-screen context
// with no window system and no surface at all (EGL_KHR_surfaceless_context), the successor of
// OSMesa. With EGL_KHR_no_config_context no framebuffer config is needed either, since we draw
// only into our own framebuffer objects.
#include "render/offscreen_backends.hpp"

#ifdef SIEVELAB_HAVE_EGL
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstring>

#include "render/shared_library.hpp"

namespace sievelab {
namespace {

// The entry points of libEGL, opened on first use (render/shared_library.hpp says why).
#define SIEVELAB_EGL_FUNCTIONS(X) \
  X(GetProcAddress) X(QueryString) X(Initialize) X(BindAPI) X(CreateContext) X(DestroyContext) X(MakeCurrent) \
  X(GetCurrentContext)

struct EglApi {
#define SIEVELAB_EGL_POINTER(name) decltype(&egl##name) name = nullptr;
  SIEVELAB_EGL_FUNCTIONS(SIEVELAB_EGL_POINTER)
#undef SIEVELAB_EGL_POINTER
  std::string error;  // why the library or an entry point is missing
};

const EglApi& egl() {
  static const EglApi api = [] {
    EglApi a;
    void* library = open_shared_library({"libEGL.so.1", "libEGL.so"}, &a.error);
    if (!library) return a;
#define SIEVELAB_EGL_LOAD(name)                                                            \
  a.name = library_function<decltype(a.name)>(library, "egl" #name);                      \
  if (!a.name && a.error.empty()) a.error = "libEGL lacks egl" #name;
    SIEVELAB_EGL_FUNCTIONS(SIEVELAB_EGL_LOAD)
#undef SIEVELAB_EGL_LOAD
    return a;
  }();
  return api;
}

GlProc egl_get_proc(const char* name) { return reinterpret_cast<GlProc>(egl().GetProcAddress(name)); }

bool has_extension(const char* list, const char* name) {
  if (!list) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = std::strstr(list, name); p; p = std::strstr(p + 1, name)) {
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  }
  return false;
}

class EglContext final : public GlContext {
 public:
  EglContext(EGLDisplay display, EGLContext context) : display_(display), context_(context) {}
  ~EglContext() override {
    if (egl().GetCurrentContext() == context_) egl().MakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    egl().DestroyContext(display_, context_);
    // The display is shared by every context of the process (EGL reference-counts nothing),
    // so it is not terminated here.
  }
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  bool make_current() override {
    return egl().MakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_) == EGL_TRUE;
  }
  GlGetProcAddress proc_address_function() const override { return &egl_get_proc; }
  std::string kind() const override { return "EGL surfaceless"; }

 private:
  EGLDisplay display_;
  EGLContext context_;
};

bool fail(std::string* error, const char* why) {
  if (error) *error = why;
  return false;
}

}  // namespace

std::unique_ptr<GlContext> create_egl_surfaceless_context(std::string* error) {
  if (!egl().error.empty()) {
    fail(error, ("EGL: " + egl().error).c_str());
    return nullptr;
  }
  const char* client = egl().QueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!has_extension(client, "EGL_MESA_platform_surfaceless")) {
    fail(error, "EGL has no EGL_MESA_platform_surfaceless");
    return nullptr;
  }
  auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(egl().GetProcAddress("eglGetPlatformDisplayEXT"));
  if (!get_display) {
    fail(error, "EGL has no eglGetPlatformDisplayEXT");
    return nullptr;
  }
  EGLDisplay display = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  EGLint major = 0, minor = 0;
  if (display == EGL_NO_DISPLAY || !egl().Initialize(display, &major, &minor)) {
    fail(error, "eglInitialize failed on the surfaceless platform");
    return nullptr;
  }
  const char* extensions = egl().QueryString(display, EGL_EXTENSIONS);
  if (!has_extension(extensions, "EGL_KHR_surfaceless_context") ||
      !has_extension(extensions, "EGL_KHR_no_config_context") || !egl().BindAPI(EGL_OPENGL_API)) {
    fail(error, "EGL display lacks surfaceless / configless desktop-GL contexts");
    return nullptr;
  }
  const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                               EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                               EGL_NONE};
  EGLContext context = egl().CreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes);
  if (context == EGL_NO_CONTEXT) {
    fail(error, "EGL refused an OpenGL 3.3 core context");
    return nullptr;
  }
  return std::make_unique<EglContext>(display, context);
}

}  // namespace sievelab

#else

namespace sievelab {
std::unique_ptr<GlContext> create_egl_surfaceless_context(std::string* error) {
  if (error) *error = "built without EGL";
  return nullptr;
}
}  // namespace sievelab

#endif
