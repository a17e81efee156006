#include "app/outputs/frame_hook.hpp"

#include <cstdio>
#include <filesystem>

#include "core/model/scene.hpp"

#if defined(SIEVELAB_HAVE_RENDER)
#include "core/sim/sample_clock.hpp"
#include "core/sim/simulation.hpp"
#include "render/frame_writer.hpp"
#include "render/plot_presets.hpp"
#include "render/plot_renderer.hpp"
#endif

namespace sievelab {

namespace {

void parse_size_flag(const std::string& text, int& width, int& height) {
  char tail = 0;
  if (std::sscanf(text.c_str(), "%dx%d%c", &width, &height, &tail) != 2 || width <= 0 || height <= 0 ||
      width > 16384 || height > 16384)
    throw UsageError("--size " + text + ": expected WIDTHxHEIGHT in pixels, e.g. 1280x720 (each 1 to 16384)");
}

#if defined(SIEVELAB_HAVE_RENDER)
class RenderedFrames : public FrameSink {
 public:
  RenderedFrames(std::unique_ptr<FrameWriter> writer, std::optional<SampleClock> clock)
      : writer_(std::move(writer)), clock_(clock) {}
  void after_step(const Simulation& sim) override {
    const double t_s = sim.time_s(), phase_rad = sim.vibration_phase_rad();
    const bool first = writer_->frames_written() == 0;
    if (clock_ && !first ? !clock_->due(t_s, phase_rad) : !writer_->due(t_s)) return;
    std::string error;
    if (!writer_->write(sim.snapshot(), &error)) throw std::runtime_error("frames: " + error);
    if (clock_) clock_->sampled_at(t_s, phase_rad);
  }
  void finish() override {
    std::string error;
    if (!writer_->finish(&error)) throw std::runtime_error("video: " + error);
  }
  int frames_written() const override { return writer_->frames_written(); }
 private:
  std::unique_ptr<FrameWriter> writer_;
  std::optional<SampleClock> clock_;  // phase-locked frames
};
#endif

}  // namespace

void check_frame_options(const FrameOptions& options) {
  if (!options.requested()) {
    if (!options.flags_given.empty())
      throw UsageError(options.flags_given.front() + " needs --frames DIR (or --video FILE): without them no "
                       "frames are drawn");
    return;
  }
  int width = 0, height = 0;
  parse_size_flag(options.size, width, height);
  if (options.frame_every_s < 0) throw UsageError("--frame-every must be >= 0 s (0: output.every_s)");
  if (options.view != "oblique" && options.view != "top" && options.view != "side")
    throw UsageError("--view " + options.view + ": expected oblique, top or side");
  if (options.colour != "size" && options.colour != "speed" && options.colour != "height")
    throw UsageError("--colour " + options.colour + ": expected size, speed or height");
#if !defined(SIEVELAB_HAVE_RENDER)
  throw UsageError(
      "--frames / --video need the off-screen renderer, which this build of sievelab does not have "
      "(build with -DSIEVELAB_BUILD_RENDER=ON and OSMesa or EGL installed)");
#endif
}

std::unique_ptr<FrameSink> make_frame_sink(const FrameOptions& options, const Scene& scene, const std::string& out_dir,
                                           std::optional<double> phase_locked_deg) {
  check_frame_options(options);
  if (!options.requested()) return nullptr;
#if defined(SIEVELAB_HAVE_RENDER)
  FrameSettings settings;
  settings.directory =
      options.frames_dir.empty() ? (std::filesystem::path(out_dir) / "frames").string() : options.frames_dir;
  // Frames on the same grid as timeseries.csv unless asked otherwise.
  settings.every_s = options.frame_every_s > 0 ? options.frame_every_s : scene.output.every_s;
  parse_size_flag(options.size, settings.width_px, settings.height_px);
  parse_view_preset(options.view, settings.view);
  parse_colour_by(options.colour, settings.colour_by);
  settings.annotation.stamp = options.stamp;
  settings.annotation.key = options.key;
  settings.annotation.labels = {scene.vibration.frequency_hz, scene.vibration.amplitude_m, to_string(scene.mesh.kind)};
  settings.video_path = options.video_file;
  std::string error;
  auto writer = FrameWriter::open(settings, &error);
  if (!writer) throw UsageError("--frames: " + error);
  std::optional<SampleClock> clock;
  // the grid test's tolerance: rounding of the summed steps, far below a step
  if (phase_locked_deg) clock.emplace(settings.every_s, 2e-6 * settings.every_s, true, *phase_locked_deg);
  return std::make_unique<RenderedFrames>(std::move(writer), clock);
#else
  (void)scene;
  (void)out_dir;
  (void)phase_locked_deg;
  return nullptr;  // not reached: check_frame_options refused
#endif
}

bool write_run_plots(const std::vector<Sample>& curve, const std::vector<CycleSample>& cycles, double end_s, const std::string& dir, const std::string& legend,
                     std::string* error) {
#if defined(SIEVELAB_HAVE_RENDER)
  const std::vector<RunCurve> runs{RunCurve{legend, curve, false, cycles}};
  const std::filesystem::path d(dir);
  std::vector<PlotFile> files{{residue_time_plot(runs), (d / "residue.png").string()},
                              {blocking_time_plot(runs), (d / "blocking.png").string()},
                              {relative_velocity_plot(runs), (d / "rel_velocity.png").string()}};
  for (PlotFile& f : files) end_time_axis_at(f.spec, end_s);
  return write_plot_pngs(files, 900, 560, error);
#else
  (void)curve;
  (void)cycles;
  (void)end_s;
  (void)dir;
  (void)legend;
  if (error) *error = "this build has no renderer";
  return false;
#endif
}

}  // namespace sievelab
