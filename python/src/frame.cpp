#include "python/src/frame.hpp"

#include <cstring>
#include <memory>
#include <stdexcept>

#include <pybind11/pybind11.h>

#include "core/sim/snapshot.hpp"
#include "render/gl_context.hpp"
#include "render/snapshot_renderer.hpp"

namespace py = pybind11;

namespace sievelab {

namespace {

struct FrameRenderer {
  std::unique_ptr<GlContext> context;
  std::unique_ptr<SnapshotRenderer> renderer;
};

FrameRenderer& frame_renderer() {
  static FrameRenderer instance;
  return instance;
}

bool render(const Snapshot& snapshot, const RenderOptions& options, int width_px, int height_px, RgbaImage& out,
            std::string* error) {
  FrameRenderer& f = frame_renderer();
  if (!f.context) {
    f.context = create_offscreen_context(OffscreenBackend::automatic, error);
    if (!f.context) return false;
  }
  if (!f.context->make_current()) {
    *error = "cannot make the off-screen GL context current";
    return false;
  }
  if (!f.renderer) {
    f.renderer = SnapshotRenderer::create(error);
    if (!f.renderer) return false;
  }
  return f.renderer->render(snapshot, options, width_px, height_px, out, error);
}

RenderOptions options_of(const std::string& view, const std::string& colour_by) {
  RenderOptions options;
  if (!parse_view_preset(view, options.view))
    throw py::value_error("view '" + view + "': expected oblique, top or side");
  if (!parse_colour_by(colour_by, options.colour_by))
    throw py::value_error("colour_by '" + colour_by + "': expected size, speed or height");
  return options;
}

}  // namespace

py::array_t<std::uint8_t> frame_image(const Snapshot& snapshot, int width_px, int height_px, const std::string& view,
                                      const std::string& colour_by, bool alpha) {
  // the CLI's --size limits (app/outputs/frame_hook.cpp)
  if (width_px < 1 || height_px < 1 || width_px > 16384 || height_px > 16384)
    throw py::value_error("frame size " + std::to_string(width_px) + "x" + std::to_string(height_px) +
                          ": each side must be 1 to 16384 pixels");
  const RenderOptions options = options_of(view, colour_by);
  RgbaImage image;
  std::string error;
  if (!render(snapshot, options, width_px, height_px, image, &error)) throw std::runtime_error("frame: " + error);
  const py::ssize_t channels = alpha ? 4 : 3;
  py::array_t<std::uint8_t> out({static_cast<py::ssize_t>(image.height), static_cast<py::ssize_t>(image.width), channels});
  std::uint8_t* dst = out.mutable_data();
  const std::size_t pixels = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
  if (alpha) {
    std::memcpy(dst, image.pixels.data(), pixels * 4);
  } else {
    for (std::size_t k = 0; k < pixels; ++k) std::memcpy(dst + 3 * k, image.pixels.data() + 4 * k, 3);
  }
  return out;
}

void release_frame_renderer() {
  FrameRenderer& f = frame_renderer();
  if (f.context && f.renderer && f.context->make_current()) f.renderer.reset();
  (void)f.renderer.release();  // a context that cannot be made current: its GL objects die with it
  f.context.reset();
}

}  // namespace sievelab
