// Pictures of the whole window: the back buffer read after the frame is drawn, written as a
// PNG (screenshots), or appended to a recording: an MP4 through ffmpeg when ffmpeg is on the
// PATH (H.264, 30 frames/s, the window's frames as they come), else a numbered folder of PNGs.
#pragma once
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "render/image.hpp"

namespace sievelab {

// The window's default framebuffer now (rows from the top, opaque).
RgbaImage read_window_image(int width_px, int height_px);
bool write_window_png(int width_px, int height_px, const std::string& path, std::string* error);

class WindowRecorder {
 public:
  WindowRecorder() = default;
  ~WindowRecorder() { stop(); }
  WindowRecorder(const WindowRecorder&) = delete;
  WindowRecorder& operator=(const WindowRecorder&) = delete;

  // Starts a recording of frames of this size in dir: sievelab-gui-NNNN.mp4, or the folder
  // sievelab-gui-NNNN/ of frame-NNNNNN.png without ffmpeg. Returns what it writes to, or ""
  // with *error set.
  std::string start(const std::filesystem::path& dir, int width_px, int height_px, std::string* error);
  // Appends the window's present frame; a frame of another size stops the recording.
  bool add_frame(int width_px, int height_px, std::string* error);
  // Closes the file (waits for ffmpeg); returns the number of frames written.
  long stop();

  bool recording() const { return active_; }
  const std::string& target() const { return target_; }
  long frames() const { return frames_; }

 private:
  bool active_ = false;
  std::FILE* pipe_ = nullptr;  // ffmpeg's stdin
  std::string target_;
  int width_ = 0, height_ = 0;
  long frames_ = 0;
  std::vector<std::uint8_t> raw_;
};

}  // namespace sievelab
