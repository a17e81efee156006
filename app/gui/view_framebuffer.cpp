#include "app/gui/view_framebuffer.hpp"

namespace sievelab {
namespace {

// The name of the framebuffer an OffscreenTarget binds (it keeps its names to itself).
GLuint framebuffer_of(const OffscreenTarget& target) {
  target.bind_for_drawing();
  GLint name = 0;
  gl::GetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &name);
  return static_cast<GLuint>(name);
}

}  // namespace

bool ViewFramebuffer::ensure(int width_px, int height_px, int samples, std::string* error) {
  ready_ = resolved_.ensure(width_px, height_px, 0, error) &&
           (samples <= 0 || multisampled_.ensure(width_px, height_px, samples, error));
  samples_ = samples;
  gl::BindFramebuffer(GL_FRAMEBUFFER, 0);
  return ready_;
}

void ViewFramebuffer::bind_for_drawing() const {
  if (samples_ > 0) multisampled_.bind_for_drawing();
  else resolved_.bind_for_drawing();
}

void ViewFramebuffer::resolve() const {
  if (samples_ <= 0 || !ready_) return;
  const GLuint from = framebuffer_of(multisampled_), to = framebuffer_of(resolved_);
  gl::BindFramebuffer(GL_READ_FRAMEBUFFER, from);
  gl::BindFramebuffer(GL_DRAW_FRAMEBUFFER, to);
  const int w = resolved_.width(), h = resolved_.height();
  gl::BlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  gl::BindFramebuffer(GL_FRAMEBUFFER, 0);
}

void ViewFramebuffer::present(int x_px, int y_from_top_px, int window_height_px) const {
  if (!ready_) return;
  const int w = resolved_.width(), h = resolved_.height();
  const int y0 = window_height_px - y_from_top_px - h;  // GL counts window rows from the bottom
  gl::BindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_of(resolved_));
  gl::BindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  gl::BlitFramebuffer(0, 0, w, h, x_px, y0, x_px + w, y0 + h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  gl::BindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace sievelab
