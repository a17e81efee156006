#include "app/frame_hook.hpp"

#include <cstdio>

namespace sievelab {

void parse_frame_size(const std::string& text, int& width, int& height) {
  char tail = 0;
  if (std::sscanf(text.c_str(), "%dx%d%c", &width, &height, &tail) != 2 || width <= 0 || height <= 0 ||
      width > 16384 || height > 16384)
    throw UsageError("--size " + text + ": expected WIDTHxHEIGHT in pixels, e.g. 1280x720 (each 1 to 16384)");
}

std::unique_ptr<FrameSink> make_frame_sink(const FrameOptions& options, double default_every_s) {
  if (!options.requested()) return nullptr;
  int width = 0, height = 0;
  parse_frame_size(options.size, width, height);
  const double every_s = options.frame_every_s > 0 ? options.frame_every_s : default_every_s;
  if (!(every_s > 0)) throw UsageError("--frame-every must be > 0 s");
#if defined(SIEVELAB_HAVE_RENDER)
  // HOOK for the renderer: construct the frame writer of render/frame_writer.hpp from
  // (options.frames_dir, every_s, width, height, options.view, options.video_file) here and
  // return it wrapped in a FrameSink. Until it exists the flags are refused like below.
#endif
  throw UsageError(
      "--frames / --video need the off-screen renderer's frame writer, which this build of sievelab "
      "does not have (build with -DSIEVELAB_BUILD_RENDER=ON and OSMesa or EGL installed)");
}

}  // namespace sievelab
