// What the tests of the real window (under Xvfb, scripted mode) share: running sievelab-gui
// with arguments and reading its log, and counting pixels of a screenshot by a predicate.
#pragma once
#include <array>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "app/gui/window_layout.hpp"
#include "render/image.hpp"

namespace sievelab::window_test {

inline bool on_path(const char* program) {
  std::string command = "command -v ";
  command.append(program).append(" >/dev/null 2>&1");
  return std::system(command.c_str()) == 0;
}

// A display to run the window on: the session's, or xvfb-run's.
inline bool have_display() { return std::getenv("DISPLAY") != nullptr || on_path("xvfb-run"); }

struct WindowRun {
  int status = -1;
  std::string command, output;
};

// Runs sievelab-gui with these arguments (shell-quoted by the caller) in `dir`, its output to
// dir/log_name; XDG_CONFIG_HOME is dir (the recent-files list stays out of the user's home).
inline WindowRun run_window(const std::filesystem::path& dir, const std::string& arguments,
                            const std::string& log_name = "window.log") {
  std::filesystem::create_directories(dir);
  const std::filesystem::path log = dir / log_name;
  std::ostringstream command;
  command << "cd '" << dir.string() << "' && XDG_CONFIG_HOME='" << dir.string() << "' ";
  if (!std::getenv("DISPLAY")) command << "xvfb-run -a -s '-screen 0 1600x1000x24' ";
  command << "'" << SIEVELAB_GUI_EXE << "' " << arguments << " --quit --timeout 600 > '" << log.string() << "' 2>&1";
  WindowRun run;
  run.command = command.str();
  run.status = std::system(run.command.c_str());
  std::ifstream in(log);
  run.output.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return run;
}

// 100 spheres placed loose and not settled (settling a bed costs minutes here): they fall onto
// the woven mesh and the first small ones pass it within 0.3 s.
inline const char* kSmallBed =
    "--scene default --set particles.large_count=60 --set particles.small_count=40 --set particles.settle=false";

inline bool equals_rgb(const std::array<std::uint8_t, 4>& px, int r, int g, int b, int tolerance) {
  return std::abs(px[0] - r) <= tolerance && std::abs(px[1] - g) <= tolerance && std::abs(px[2] - b) <= tolerance;
}

// Text: ImGui's light style writes it black, the plots near-black; nothing else the window
// draws on its panels is this dark in all three channels (widgets, borders and scroll bars are
// mid or light grey and blue).
inline bool ink(const std::array<std::uint8_t, 4>& px) { return px[0] < 110 && px[1] < 110 && px[2] < 110; }

template <class Pred>
long count_in(const RgbaImage& image, const PixelRect& rect, Pred pred) {
  long n = 0;
  for (int y = static_cast<int>(rect.y0); y < static_cast<int>(rect.y1) && y < image.height; ++y)
    for (int x = static_cast<int>(rect.x0); x < static_cast<int>(rect.x1) && x < image.width; ++x) n += pred(image.at(x, y));
  return n;
}

}  // namespace sievelab::window_test
