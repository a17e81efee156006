#include "app/gui/window_recorder.hpp"

#include <algorithm>
#include <cstdlib>

#include "app/gui/numbered_file.hpp"
#include "render/gl_api.hpp"

namespace sievelab {
namespace {

void read_back_buffer(int width, int height, std::vector<std::uint8_t>& raw) {
  raw.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  gl::BindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  gl::ReadBuffer(GL_BACK);
  gl::PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl::ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, raw.data());
}

bool ffmpeg_on_path() { return std::system("command -v ffmpeg >/dev/null 2>&1") == 0; }

}  // namespace

RgbaImage read_window_image(int width, int height) {
  std::vector<std::uint8_t> raw;
  read_back_buffer(width, height, raw);
  RgbaImage image;
  image.width = width;
  image.height = height;
  image.pixels.resize(raw.size());
  const std::size_t row = static_cast<std::size_t>(width) * 4;
  for (int y = 0; y < height; ++y)  // GL rows go up from the bottom
    std::copy_n(raw.data() + static_cast<std::size_t>(height - 1 - y) * row, row,
                image.pixels.data() + static_cast<std::size_t>(y) * row);
  for (std::size_t i = 3; i < image.pixels.size(); i += 4) image.pixels[i] = 255;
  return image;
}

bool write_window_png(int width, int height, const std::string& path, std::string* error) {
  return write_png(read_window_image(width, height), path, error);
}

std::string WindowRecorder::start(const std::filesystem::path& dir, int width, int height, std::string* error) {
  stop();
  width_ = width;
  height_ = height;
  frames_ = 0;
  if (ffmpeg_on_path()) {
    target_ = next_numbered_path(dir, "sievelab-gui", ".mp4").string();
    // GL rows come bottom-up (vflip); H.264 in yuv420p needs even sizes (the crop drops a
    // last odd row or column).
    const std::string command = "ffmpeg -loglevel error -y -f rawvideo -pixel_format rgba -video_size " +
                                std::to_string(width) + "x" + std::to_string(height) +
                                " -framerate 30 -i - -vf 'vflip,crop=trunc(iw/2)*2:trunc(ih/2)*2' -pix_fmt yuv420p "
                                "-c:v libx264 -preset veryfast '" + target_ + "'";
    pipe_ = popen(command.c_str(), "w");
    if (!pipe_) {
      if (error) *error = "could not start ffmpeg";
      return {};
    }
  } else {
    target_ = next_numbered_path(dir, "sievelab-gui", "").string();
    std::error_code ec;
    std::filesystem::create_directories(target_, ec);
    if (ec) {
      if (error) *error = target_ + ": " + ec.message();
      return {};
    }
  }
  active_ = true;
  return target_;
}

bool WindowRecorder::add_frame(int width, int height, std::string* error) {
  if (!active_) return false;
  if (width != width_ || height != height_) {
    if (error) *error = "the window changed size: recording stopped";
    stop();
    return false;
  }
  bool ok = true;
  if (pipe_) {
    read_back_buffer(width, height, raw_);
    ok = std::fwrite(raw_.data(), 1, raw_.size(), pipe_) == raw_.size();
    if (!ok && error) *error = "ffmpeg stopped taking frames";
  } else {
    char name[32];
    std::snprintf(name, sizeof name, "frame-%06ld.png", frames_ + 1);
    ok = write_window_png(width, height, (std::filesystem::path(target_) / name).string(), error);
  }
  if (!ok) {
    stop();
    return false;
  }
  ++frames_;
  return true;
}

long WindowRecorder::stop() {
  if (pipe_) pclose(pipe_);
  pipe_ = nullptr;
  active_ = false;
  return frames_;
}

}  // namespace sievelab
