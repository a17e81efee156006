// OSMesa: Mesa's software off-screen context (Debian 12 gives GL 4.5 core on llvmpipe).
// Mesa removed OSMesa in 25.1; the EGL back end is its successor.
#include "render/offscreen_backends.hpp"

#ifdef SIEVELAB_HAVE_OSMESA
#include <GL/osmesa.h>

#include <array>

#include "render/shared_library.hpp"

namespace sievelab {
namespace {

// The entry points of libOSMesa, opened on first use (render/shared_library.hpp says why).
struct OsmesaApi {
  decltype(&OSMesaCreateContextAttribs) create_context_attribs = nullptr;
  decltype(&OSMesaMakeCurrent) make_current = nullptr;
  decltype(&OSMesaDestroyContext) destroy_context = nullptr;
  decltype(&OSMesaGetProcAddress) get_proc_address = nullptr;
  std::string error;  // why the library or an entry point is missing
};

const OsmesaApi& osmesa_api() {
  static const OsmesaApi api = [] {
    OsmesaApi a;
    void* library = open_shared_library({"libOSMesa.so.8", "libOSMesa.so"}, &a.error);
    if (!library) return a;
    a.create_context_attribs = library_function<decltype(a.create_context_attribs)>(library, "OSMesaCreateContextAttribs");
    a.make_current = library_function<decltype(a.make_current)>(library, "OSMesaMakeCurrent");
    a.destroy_context = library_function<decltype(a.destroy_context)>(library, "OSMesaDestroyContext");
    a.get_proc_address = library_function<decltype(a.get_proc_address)>(library, "OSMesaGetProcAddress");
    if (!a.create_context_attribs || !a.make_current || !a.destroy_context || !a.get_proc_address)
      a.error = "libOSMesa lacks OSMesaCreateContextAttribs";
    return a;
  }();
  return api;
}

GlProc osmesa_get_proc(const char* name) { return reinterpret_cast<GlProc>(osmesa_api().get_proc_address(name)); }

class OsmesaContext final : public GlContext {
 public:
  explicit OsmesaContext(OSMesaContext context) : context_(context) {}
  ~OsmesaContext() override { osmesa_api().destroy_context(context_); }
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  bool make_current() override {
    // OSMesa needs a colour buffer to be current; we draw into our own framebuffer objects,
    // so a single pixel does.
    return osmesa_api().make_current(context_, pixel_.data(), GL_UNSIGNED_BYTE, 1, 1) == GL_TRUE;
  }
  GlGetProcAddress proc_address_function() const override { return &osmesa_get_proc; }
  std::string kind() const override { return "OSMesa"; }

 private:
  OSMesaContext context_;
  std::array<unsigned char, 4> pixel_{};
};

}  // namespace

std::unique_ptr<GlContext> create_osmesa_context(std::string* error) {
  const OsmesaApi& api = osmesa_api();
  if (!api.error.empty()) {
    if (error) *error = "OSMesa: " + api.error;
    return nullptr;
  }
  const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                            OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  OSMesaContext context = api.create_context_attribs(attributes, nullptr);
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
