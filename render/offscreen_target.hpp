// A framebuffer object to draw into off-screen (optionally multisampled) and read back as an
// image with rows from the top. Needs a current GL context with the entry points loaded.
#pragma once
#include <string>

#include "render/gl_api.hpp"
#include "render/image.hpp"

namespace sievelab {

class OffscreenTarget {
 public:
  OffscreenTarget() = default;
  ~OffscreenTarget();
  OffscreenTarget(const OffscreenTarget&) = delete;
  OffscreenTarget& operator=(const OffscreenTarget&) = delete;

  // (Re)allocates colour and depth storage when the size or sample count changes.
  bool ensure(int width_px, int height_px, int samples, std::string* error = nullptr);
  // Binds it for drawing and sets the viewport to all of it.
  void bind_for_drawing() const;
  // Resolves the samples and reads the pixels back, flipped so that row 0 is the top.
  RgbaImage read_back() const;

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  void release();
  int width_ = 0, height_ = 0, samples_ = 0;
  GLuint draw_fbo_ = 0, colour_rb_ = 0, depth_rb_ = 0;      // what is drawn into
  GLuint resolve_fbo_ = 0, resolve_rb_ = 0;                 // single-sample copy (MSAA only)
};

}  // namespace sievelab
