// The run's optional picture outputs: --frames DIR --frame-every S --size WxH --view NAME
// --video FILE. They are served by the off-screen renderer (render/frame_writer.hpp) when the
// build has it (SIEVELAB_HAVE_RENDER); without it asking for them is a usage error (exit 2).
#pragma once
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace sievelab {

class Simulation;
struct Sample;
struct CycleSample;
struct Scene;

struct FrameOptions {
  std::string frames_dir;       // PNG frames, frame_000000.png ...; default with --video: OUT/frames
  double frame_every_s = 0;     // simulated seconds between frames; 0: output.every_s
  std::string size = "1280x720";
  std::string view = "oblique";  // oblique | top | side (render/camera.hpp)
  std::string video_file;       // an mp4 encoded from the frames by ffmpeg
  std::string colour = "size";  // --colour / --color: size | speed | height (render/colour_map.hpp)
  bool stamp = true;            // t, F, A and the mesh at the top left (--no-stamp)
  bool key = true;              // the colours' key at the bottom left (--no-key)
  // The picture flags given on the command line (as typed: "--frame-every"); without --frames
  // or --video each is an error naming what is missing, not silently ignored.
  std::vector<std::string> flags_given;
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

// The run's plots (residue.png, blocking.png, rel_velocity.png in dir) of its curve and its
// vibration periods (blocking.png draws their mean bold), the time
// axis ending at end_s (the run's time.duration_s), when the build has the renderer; returns
// false (and says why in error) otherwise. Call it with the simulation released: the GL stack
// it loads (about 110 MB resident under llvmpipe) then never adds to a large bed's memory.
bool write_run_plots(const std::vector<Sample>& curve, const std::vector<CycleSample>& cycles, double end_s, const std::string& dir, const std::string& legend,
                     std::string* error);

// nullptr when no picture output was asked for. Throws UsageError for bad flags, for a
// renderer that cannot start, or when this build has no renderer.

// Frames every options.frame_every_s, else every scene.output.every_s; the stamp gives the
// scene's F, A and mesh. phase_locked_deg: frames at that vibration phase after each grid
// time, as the phase-locked samples (core/sim/sample_clock.hpp; output.phase_locked).
std::unique_ptr<FrameSink> make_frame_sink(const FrameOptions& options, const Scene& scene, const std::string& out_dir,
                                           std::optional<double> phase_locked_deg = std::nullopt);

}  // namespace sievelab
