#include "render/gl_api.hpp"

namespace sievelab {

namespace gl {
#define SIEVELAB_GL_DEFINE(upper, name) PFNGL##upper##PROC name = nullptr;
SIEVELAB_GL_FUNCTIONS(SIEVELAB_GL_DEFINE)
#undef SIEVELAB_GL_DEFINE
}  // namespace gl

namespace {
bool g_loaded = false;
}

bool load_gl_functions(GlGetProcAddress get_proc, std::string* missing) {
  bool ok = true;
  // Mesa returns the same pointers for every context of one driver, so one global table
  // serves all contexts of the process (the off-screen one and the window's).
#define SIEVELAB_GL_LOAD(upper, name)                                              \
  gl::name = reinterpret_cast<PFNGL##upper##PROC>(get_proc("gl" #name));          \
  if (!gl::name && ok) {                                                           \
    ok = false;                                                                    \
    if (missing) *missing = "gl" #name;                                            \
  }
  SIEVELAB_GL_FUNCTIONS(SIEVELAB_GL_LOAD)
#undef SIEVELAB_GL_LOAD
  g_loaded = ok;
  return ok;
}

bool gl_functions_loaded() { return g_loaded; }

}  // namespace sievelab
