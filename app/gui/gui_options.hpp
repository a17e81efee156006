// The window's command line:
//   sievelab-gui [--scene S] [--set k=v ...] [--size WxH] [--threads N] [--paused]
//                [--speed-limit R] [--view oblique|top|side] [--colour size|speed|height]
//                [--samples N] [--run-for T] [--screenshot out.png] [--quit] [--timeout S]
// Scripted mode (tests, reports): --run-for T runs to simulated time T and pauses there;
// --screenshot writes the whole window as a PNG once the run is there (or at once without
// --run-for); --quit closes the window afterwards.
#pragma once
#include <string>
#include <vector>

namespace sievelab {

struct GuiOptions {
  std::string scene = "default";     // a scene file or a preset name
  std::vector<std::string> sets;     // "section.key=value"
  int width_px = 1600, height_px = 1000;
  // Threads of the simulation. One by default: on this 2-core machine the other core draws
  // the window (llvmpipe), and a fork-join step whose threads get descheduled by the renderer
  // waits a scheduler slice at every barrier (measured: 60x slower than one thread).
  int threads = 1;
  bool paused = false;
  bool no_bed_cache = false;         // settle every bed (app/cache/bed_cache.hpp)
  double speed_limit = 0;            // largest real-time factor; 0: none
  std::string view = "oblique";
  std::string colour = "size";
  int samples = 4;                   // multisampling of the 3D view
  double fps = 30;                   // the UI's frame cap
  double run_for_s = -1;             // < 0: not scripted
  std::string screenshot;
  bool quit = false;
  double timeout_s = 0;              // scripted: give up after this much wall time (0: never)
};

// Parses argv into `out`. Returns -1 to go on, or the exit status to return at once (0 after
// --help or --version, 2 for a bad flag; the message is printed).
int parse_gui_options(int argc, char** argv, GuiOptions& out);

}  // namespace sievelab
