// Numbered PNG frames (and optionally an mp4) of a run, for `sievelab run SCENE --frames DIR
// [--frame-every S] [--size WxH] [--view NAME] [--video out.mp4]`.
//
//   FrameSettings settings;                       // defaults: 0.02 s, 1280x720, oblique
//   settings.directory = "out/frames";
//   parse_frame_size("1280x720", settings.width_px, settings.height_px);   // --size
//   parse_view_preset("top", settings.view);                               // --view
//   settings.video_path = "out/run.mp4";          // --video; needs ffmpeg on PATH
//   std::string error;
//   auto frames = FrameWriter::open(settings, &error);   // nullptr + error: exit status 2
//   ... after each published snapshot:
//   if (frames->due(snapshot.t_s) && !frames->write(snapshot, &error)) { ... }
//   frames->finish(&error);                       // closes the video; also done by ~FrameWriter
//
// Frames are DIR/frame_000000.png, frame_000001.png, ... The first snapshot offered is always
// due; after that the first snapshot at or past each multiple k every_s of simulated time
// (0: every snapshot), so frames line up with timeseries.csv rows of the same spacing. The writer owns its own off-screen GL context (OSMesa or EGL) and makes
// it current in write(); it reads the snapshot only, so the run's results do not depend on it.
// With a video, SIGPIPE is ignored in the process so that an ffmpeg that dies is an error
// from write(), not a crash.
#pragma once
#include <cstdio>
#include <memory>
#include <string>

#include "render/camera.hpp"
#include "render/colour_map.hpp"
#include "render/frame_annotation.hpp"
#include "render/gl_context.hpp"

namespace sievelab {

struct Snapshot;
class SnapshotRenderer;
class PlotRenderer;

struct FrameSettings {
  std::string directory;              // created when missing
  double every_s = 0.02;              // simulated seconds between frames; 0: every snapshot
  int width_px = 1280, height_px = 720;
  ViewPreset view = ViewPreset::oblique;
  ColourBy colour_by = ColourBy::size_class;
  int samples = 4;                    // multisampling (0 is about 3x faster on llvmpipe)
  std::string video_path;             // non-empty: also encode an H.264 mp4 through ffmpeg
  double video_fps = 25;
  OffscreenBackend backend = OffscreenBackend::automatic;
  FrameAnnotation annotation;         // the stamp and key over each frame (render/frame_annotation.hpp)
};

// "WxH" with both in 1..16384, e.g. "1280x720".
bool parse_frame_size(const std::string& text, int& width_px, int& height_px);

// True when an executable `ffmpeg` is on PATH.
bool ffmpeg_on_path();

class FrameWriter {
 public:
  static std::unique_ptr<FrameWriter> open(const FrameSettings& settings, std::string* error = nullptr);
  ~FrameWriter();
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  bool due(double t_s) const;
  // Renders the snapshot, writes the next numbered PNG, feeds the video; schedules the next.
  bool write(const Snapshot& snapshot, std::string* error = nullptr);
  // Closes the video pipe and waits for ffmpeg, and releases the GL context (write() fails
  // afterwards); false when ffmpeg failed. Idempotent.
  bool finish(std::string* error = nullptr);

  int frames_written() const { return frames_written_; }
  std::string frame_path(int index) const;  // DIR/frame_%06d.png
  const FrameSettings& settings() const { return settings_; }

 private:
  FrameWriter() = default;
  void release_context();
  FrameSettings settings_;
  std::unique_ptr<GlContext> context_;
  std::unique_ptr<SnapshotRenderer> renderer_;
  std::unique_ptr<PlotRenderer> plots_;  // draws the stamp and key
  std::FILE* video_ = nullptr;
  int frames_written_ = 0;
  double next_due_s_ = 0;
};

}  // namespace sievelab
