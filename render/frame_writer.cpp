#include "render/frame_writer.hpp"

#include <csignal>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#if defined(__GLIBC__)
#include <malloc.h>
#endif
#include <sys/wait.h>
#include <unistd.h>

#include "core/sim/snapshot.hpp"
#include "render/plot_renderer.hpp"
#include "render/snapshot_renderer.hpp"

namespace sievelab {
namespace {

std::string shell_quote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

bool set_error(std::string* error, const std::string& why) {
  if (error) *error = why;
  return false;
}

}  // namespace

bool parse_frame_size(const std::string& text, int& width_px, int& height_px) {
  const std::size_t x = text.find('x');
  if (x == std::string::npos || x == 0 || x + 1 == text.size()) return false;
  int w = 0, h = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (i == x) continue;
    if (text[i] < '0' || text[i] > '9') return false;
    int& v = i < x ? w : h;
    v = v * 10 + (text[i] - '0');
    if (v > 16384) return false;
  }
  if (w < 1 || h < 1) return false;
  width_px = w;
  height_px = h;
  return true;
}

bool ffmpeg_on_path() {
  const char* path = std::getenv("PATH");
  if (!path) return false;
  std::stringstream dirs(path);
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const std::string candidate = (dir.empty() ? "." : dir) + "/ffmpeg";
    if (::access(candidate.c_str(), X_OK) == 0) return true;
  }
  return false;
}

std::unique_ptr<FrameWriter> FrameWriter::open(const FrameSettings& settings, std::string* error) {
  if (settings.directory.empty() || !(settings.every_s >= 0) || settings.width_px < 1 || settings.height_px < 1) {
    set_error(error, "frames: need a directory, every_s >= 0 and a size of at least 1x1");
    return nullptr;
  }
  std::error_code ec;
  std::filesystem::create_directories(settings.directory, ec);
  if (ec) {
    set_error(error, "frames: cannot create " + settings.directory + ": " + ec.message());
    return nullptr;
  }
  if (!settings.video_path.empty() && !ffmpeg_on_path()) {
    set_error(error, "--video needs ffmpeg on PATH");
    return nullptr;
  }
  std::unique_ptr<FrameWriter> w(new FrameWriter());
  w->settings_ = settings;
  w->context_ = create_offscreen_context(settings.backend, error);
  if (!w->context_) return nullptr;
  w->renderer_ = SnapshotRenderer::create(error);
  if (!w->renderer_) return nullptr;
  if (settings.annotation.any()) {
    w->plots_ = PlotRenderer::create(error);
    if (!w->plots_) return nullptr;
  }
  if (!settings.video_path.empty()) {
    std::signal(SIGPIPE, SIG_IGN);
    // Raw RGBA frames on stdin; yuv420p (what players expect) needs even sizes, hence the pad.
    std::ostringstream command;
    command << "ffmpeg -y -loglevel error -f rawvideo -pix_fmt rgba -s " << settings.width_px << "x"
            << settings.height_px << " -framerate " << settings.video_fps
            << " -i - -vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2' -c:v libx264 -pix_fmt yuv420p "
            << shell_quote(settings.video_path);
    w->video_ = ::popen(command.str().c_str(), "w");
    if (!w->video_) {
      set_error(error, "cannot start ffmpeg");
      return nullptr;
    }
  }
  return w;
}

FrameWriter::~FrameWriter() { finish(); }

void FrameWriter::release_context() {
  if (!context_) return;
  // GL objects go with their context current, then the context (and llvmpipe's memory).
  context_->make_current();
  renderer_.reset();
  plots_.reset();
  context_.reset();
#if defined(__GLIBC__)
  malloc_trim(0);  // llvmpipe's freed buffers back to the system before the run's plots make theirs
#endif
}

bool FrameWriter::due(double t_s) const {
  // A millionth of the interval absorbs the rounding of t = n dt.
  return frames_written_ == 0 || t_s >= next_due_s_ - 1e-6 * settings_.every_s;
}

std::string FrameWriter::frame_path(int index) const {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06d.png", index);
  return (std::filesystem::path(settings_.directory) / name).string();
}

bool FrameWriter::write(const Snapshot& snapshot, std::string* error) {
  if (!context_ || !context_->make_current()) return set_error(error, "frames: no GL context (finished?)");
  RenderOptions options;
  options.view = settings_.view;
  options.colour_by = settings_.colour_by;
  options.samples = settings_.samples;
  RgbaImage image;
  const bool drawn = plots_ ? render_annotated_frame(*renderer_, *plots_, snapshot, options, settings_.annotation,
                                                     settings_.width_px, settings_.height_px, image, error)
                            : renderer_->render(snapshot, options, settings_.width_px, settings_.height_px, image, error);
  if (!drawn) return false;
  if (!write_png(image, frame_path(frames_written_), error)) return false;
  if (video_ && std::fwrite(image.pixels.data(), 1, image.pixels.size(), video_) != image.pixels.size()) {
    return set_error(error, "frames: ffmpeg stopped taking frames");
  }
  ++frames_written_;
  // The next multiple of every_s after this snapshot (several may have passed since the last).
  const double every = settings_.every_s;
  next_due_s_ = every > 0 ? (std::floor(snapshot.t_s / every + 1e-6) + 1) * every : snapshot.t_s;
  return true;
}

bool FrameWriter::finish(std::string* error) {
  release_context();
  if (!video_) return true;
  const int status = ::pclose(video_);
  video_ = nullptr;
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    return set_error(error, "ffmpeg failed writing " + settings_.video_path);
  }
  return true;
}

}  // namespace sievelab
