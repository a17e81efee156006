// The window's command line:
//   sievelab-gui [--scene S] [--set k=v ...] [--size WxH] [--threads N] [--paused]
//                [--speed-limit R] [--view oblique|top|side] [--colour size|speed|height]
//                [--samples N] [--fps F] [--draw-cost C] [--min-fps F] [--output-dir D]
//                [--run-for T] [--screenshot out.png] [--quit] [--timeout S] [--press KEYS]
//                [--drop FILE] [--live-change T,F,A] [--replay-check T,FILE]
// Scripted mode (tests, reports): --run-for T runs to simulated time T and pauses there;
// --live-change T,F,A first runs to T, sets F (Hz) and A (mm) live, then runs on to --run-for;
// --drop FILE drops a scene file on the window at the first frame (the event GLFW would
// deliver); --press KEYS presses keys ("F1,ctrl+s", see gui_keys.hpp) one a frame once the
// run is there; --screenshot writes the whole window as a PNG after that (or at once without
// --run-for); --quit closes the window afterwards. --replay-check T,FILE appends to FILE
// (shown_dump.hpp) the snapshot shown when the first one the replay keeps at or after T is on
// screen ("mark"); at the run's end, before the keys, it scrubs the replay back to that one as
// the replay bar's slider does and appends what is then shown ("scrubbed"), leaves the replay
// with End and appends the live snapshot ("live").
#pragma once
#include <string>
#include <vector>

namespace sievelab {

struct GuiOptions {
  std::string scene = "default";     // a scene file or a preset name
  std::vector<std::string> sets;     // "section.key=value"
  int width_px = 1600, height_px = 1000;
  // Threads of the simulation (0: all cores). While a frame is drawn the steps run on one of
  // them (LoopControl::frame_drawing), so a software renderer has the others: a fork-join step
  // whose threads the renderer pushes off their cores waits at every barrier.
  int threads = 0;
  bool paused = false;
  bool no_bed_cache = false;         // settle every bed (app/cache/bed_cache.hpp)
  double speed_limit = 0;            // largest real-time factor; 0: none
  std::string view = "oblique";
  std::string colour = "size";
  int samples = 4;                   // multisampling of the 3D view
  double fps = 30;                   // the UI's frame cap
  // While the run steps, frames may cost it at most this fraction of its speed
  // (app/gui/frame_pacing.hpp): under llvmpipe a frame takes ~40 ms of a core, during which the
  // steps run on one.
  double draw_cost = 0.1;
  double min_fps = 10;               // ... but frames at least this often
  std::string output_dir = ".";      // numbered screenshots and recordings (sievelab-gui-NNNN.*)
  double run_for_s = -1;             // < 0: not scripted
  std::string screenshot;
  bool quit = false;
  double timeout_s = 0;              // scripted: give up after this much wall time (0: never)
  std::vector<std::string> press;    // scripted: key chords, pressed one a frame at the run's end
  std::string drop;                  // scripted: a scene file dropped at the first frame
  double live_t_s = -1, live_frequency_hz = 0, live_amplitude_mm = 0;  // scripted --live-change
  double replay_check_t_s = -1;      // scripted --replay-check T,FILE (< 0: none)
  std::string replay_check_file;
  bool scripted() const { return run_for_s > 0 || !screenshot.empty() || quit; }
};

// Parses argv into `out`. Returns -1 to go on, or the exit status to return at once (0 after
// --help or --version, 2 for a bad flag; the message is printed).
int parse_gui_options(int argc, char** argv, GuiOptions& out);

}  // namespace sievelab
