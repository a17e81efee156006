// OSMesa: Mesa's software off-screen context (Debian 12 gives GL 4.5 core on llvmpipe).
// Mesa removed OSMesa in 25.1; the EGL back end is its successor.
#include "render/offscreen_backends.hpp"

#ifdef SIEVELAB_HAVE_OSMESA
#include <GL/osmesa.h>

#include <array>

namespace sievelab {
namespace {

GlProc osmesa_get_proc(const char* name) { return reinterpret_cast<GlProc>(OSMesaGetProcAddress(name)); }

class OsmesaContext final : public GlContext {
 public:
  explicit OsmesaContext(OSMesaContext context) : context_(context) {}
  ~OsmesaContext() override { OSMesaDestroyContext(context_); }
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  bool make_current() override {
    // OSMesa needs a colour buffer to be current; we draw into our own framebuffer objects,
    // so a single pixel does.
    return OSMesaMakeCurrent(context_, pixel_.data(), GL_UNSIGNED_BYTE, 1, 1) == GL_TRUE;
  }
  GlGetProcAddress proc_address_function() const override { return &osmesa_get_proc; }
  std::string kind() const override { return "OSMesa"; }

 private:
  OSMesaContext context_;
  std::array<unsigned char, 4> pixel_{};
};

}  // namespace

std::unique_ptr<GlContext> create_osmesa_context(std::string* error) {
  const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                            OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!context) {
    if (error) *error = "OSMesa refused an OpenGL 3.3 core context";
    return nullptr;
  }
  return std::make_unique<OsmesaContext>(context);
}

}  // namespace sievelab

#else

namespace sievelab {
std::unique_ptr<GlContext> create_osmesa_context(std::string* error) {
  if (error) *error = "built without OSMesa";
  return nullptr;
}
}  // namespace sievelab

#endif
