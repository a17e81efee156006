// The 3D view's own framebuffer: the renderer draws the bed into it (multisampled when asked),
// it is resolved once, and then copied into the window's framebuffer at the view's place on
// every frame. So the bed is drawn again only when a new snapshot or a camera change calls for
// it, while the panels around it redraw at the UI's rate: on llvmpipe a frame of the bed is
// the dearest thing the window does. Built from the renderer's OffscreenTargets: a
// multisampled one to draw into and a single-sample one to resolve into and copy from (a
// multisampled framebuffer cannot be copied to another place in one blit).
#pragma once
#include <string>

#include "render/offscreen_target.hpp"

namespace sievelab {

class ViewFramebuffer {
 public:
  // (Re)allocates for this size and sample count (0: no multisampling); true when ready.
  bool ensure(int width_px, int height_px, int samples, std::string* error = nullptr);
  void bind_for_drawing() const;  // binds it and sets the viewport to all of it
  void resolve() const;           // multisampled colour -> the single-sample copy
  // Copies the resolved picture into the window's default framebuffer with its top-left
  // corner at (x, y) pixels from the window's top-left.
  void present(int x_px, int y_from_top_px, int window_height_px) const;

  int width() const { return resolved_.width(); }
  int height() const { return resolved_.height(); }

 private:
  OffscreenTarget multisampled_;  // used when samples > 0
  OffscreenTarget resolved_;
  int samples_ = 0;
  bool ready_ = false;
};

}  // namespace sievelab
