// The run's optional picture outputs: --frames DIR --frame-every S --size WxH --view NAME
// --video FILE. They are served by the off-screen renderer (render/frame_writer.hpp) when the
// build has it (SIEVELAB_HAVE_RENDER); without it asking for them is a usage error (exit 2).
#pragma once
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

namespace sievelab {

class Simulation;

struct FrameOptions {
  std::string frames_dir;       // PNG frames, frame_000000.png ...; default with --video: OUT/frames
  double frame_every_s = 0;     // simulated seconds between frames; 0: output.every_s
  std::string size = "1280x720";
  std::string view = "oblique";  // oblique | top | side (render/camera.hpp)
  std::string video_file;       // an mp4 encoded from the frames by ffmpeg
  bool requested() const { return !frames_dir.empty() || !video_file.empty(); }
};

// Bad flags (exit status 2).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Checks the flags before anything runs; throws UsageError.
void check_frame_options(const FrameOptions& options);

// Called by the run loop after the sample of a step is taken; the sink decides when a frame
// is due (the first call, then at each multiple of the frame spacing).
class FrameSink {
 public:
  virtual ~FrameSink() = default;
  virtual void after_step(const Simulation& sim) = 0;  // throws std::runtime_error
  virtual void finish() = 0;                            // closes the video; throws
  virtual int frames_written() const = 0;
};

// nullptr when no picture output was asked for. Throws UsageError for bad flags, for a
// renderer that cannot start, or when this build has no renderer.
// The run's plots (residue.png, blocking.png, rel_velocity.png in dir) from the simulation's
// curve, when the build has the renderer; returns false (and says why in error) otherwise.
bool write_run_plots(const Simulation& sim, const std::string& dir, const std::string& legend, std::string* error);

// phase_locked_deg: frames at that vibration phase after each grid time, as the phase-locked
// samples (core/sim/sample_clock.hpp; output.phase_locked).
std::unique_ptr<FrameSink> make_frame_sink(const FrameOptions& options, double default_every_s,
                                           const std::string& out_dir,
                                           std::optional<double> phase_locked_deg = std::nullopt);

}  // namespace sievelab
