// The run's optional picture outputs: --frames DIR --frame-every S --size WxH --view NAME
// --video FILE. They are served by the off-screen renderer (render/frame_writer.hpp) when the
// build has it (SIEVELAB_HAVE_RENDER); without it asking for them is a usage error (exit 2).
#pragma once
#include <memory>
#include <stdexcept>
#include <string>

namespace sievelab {

class Simulation;

struct FrameOptions {
  std::string frames_dir;     // PNG frames, frame_000000.png ...
  double frame_every_s = 0;   // simulated seconds between frames; 0: output.every_s
  std::string size = "1280x720";
  std::string view = "side";  // a camera preset of the renderer
  std::string video_file;     // an MP4 / GIF assembled from the frames
  bool requested() const { return !frames_dir.empty() || !video_file.empty(); }
};

// Bad flags (exit status 2).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Parses "WxH" into positive pixel counts; throws UsageError.
void parse_frame_size(const std::string& text, int& width, int& height);

// Called by the run loop after every step; the sink decides when a frame is due.
class FrameSink {
 public:
  virtual ~FrameSink() = default;
  virtual void after_step(const Simulation& sim) = 0;
  virtual void finish() = 0;  // the last frame, the video
};

// nullptr when no picture output was asked for. Throws UsageError for bad flags, or when
// they were asked for and this build has no renderer.
std::unique_ptr<FrameSink> make_frame_sink(const FrameOptions& options, double default_every_s);

}  // namespace sievelab
