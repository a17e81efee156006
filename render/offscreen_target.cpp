#include "render/offscreen_target.hpp"

#include <cstring>

namespace sievelab {
namespace {

GLuint make_renderbuffer(GLenum format, int samples, int w, int h) {
  GLuint rb = 0;
  gl::GenRenderbuffers(1, &rb);
  gl::BindRenderbuffer(GL_RENDERBUFFER, rb);
  gl::RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, w, h);
  return rb;
}

}  // namespace

OffscreenTarget::~OffscreenTarget() { release(); }

void OffscreenTarget::release() {
  const GLuint fbos[] = {draw_fbo_, resolve_fbo_};
  const GLuint rbs[] = {colour_rb_, depth_rb_, resolve_rb_};
  if (draw_fbo_) gl::DeleteFramebuffers(2, fbos);  // GL ignores the name 0
  if (colour_rb_) gl::DeleteRenderbuffers(3, rbs);
  draw_fbo_ = colour_rb_ = depth_rb_ = resolve_fbo_ = resolve_rb_ = 0;
  width_ = height_ = samples_ = 0;
}

bool OffscreenTarget::ensure(int width_px, int height_px, int samples, std::string* error) {
  if (width_px == width_ && height_px == height_ && samples == samples_ && draw_fbo_) return true;
  release();
  GLint max_size = 0;
  gl::GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  if (width_px <= 0 || height_px <= 0 || width_px > max_size || height_px > max_size) {
    if (error) *error = "frame size " + std::to_string(width_px) + "x" + std::to_string(height_px) + " outside 1.." + std::to_string(max_size);
    return false;
  }
  width_ = width_px;
  height_ = height_px;
  samples_ = samples;
  gl::GenFramebuffers(1, &draw_fbo_);
  gl::BindFramebuffer(GL_FRAMEBUFFER, draw_fbo_);
  colour_rb_ = make_renderbuffer(GL_RGBA8, samples, width_px, height_px);
  gl::FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_rb_);
  depth_rb_ = make_renderbuffer(GL_DEPTH_COMPONENT24, samples, width_px, height_px);
  gl::FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_rb_);
  bool complete = gl::CheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  if (samples > 0 && complete) {
    gl::GenFramebuffers(1, &resolve_fbo_);
    gl::BindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_);
    resolve_rb_ = make_renderbuffer(GL_RGBA8, 0, width_px, height_px);
    gl::FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolve_rb_);
    complete = gl::CheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  }
  if (!complete) {
    if (error) *error = "incomplete off-screen framebuffer";
    release();
    return false;
  }
  return true;
}

void OffscreenTarget::bind_for_drawing() const {
  gl::BindFramebuffer(GL_FRAMEBUFFER, draw_fbo_);
  gl::Viewport(0, 0, width_, height_);
}

RgbaImage OffscreenTarget::read_back() const {
  GLuint source = draw_fbo_;
  if (resolve_fbo_) {
    gl::BindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo_);
    gl::BindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
    gl::BlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    source = resolve_fbo_;
  }
  gl::BindFramebuffer(GL_READ_FRAMEBUFFER, source);
  gl::ReadBuffer(GL_COLOR_ATTACHMENT0);
  gl::PixelStorei(GL_PACK_ALIGNMENT, 1);
  RgbaImage image;
  image.width = width_;
  image.height = height_;
  const std::size_t row = static_cast<std::size_t>(width_) * 4;
  std::vector<std::uint8_t> bottom_up(row * static_cast<std::size_t>(height_));
  gl::ReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
  // GL counts rows from the bottom; images from the top.
  image.pixels.resize(bottom_up.size());
  for (int y = 0; y < height_; ++y) {
    std::memcpy(&image.pixels[static_cast<std::size_t>(y) * row],
                &bottom_up[static_cast<std::size_t>(height_ - 1 - y) * row], row);
  }
  gl::BindFramebuffer(GL_FRAMEBUFFER, 0);
  return image;
}

}  // namespace sievelab
