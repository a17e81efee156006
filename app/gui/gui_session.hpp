// Everything one window keeps while it runs, passed to the stages of its frame (gui_app.cpp:
// take the newest frame, input, panels, the bed, present, pictures, the scripted mode). The
// UI thread owns all of it; the run is reached only through `sim` (commands, pause, frames).
#pragma once
#include <array>
#include <chrono>
#include <cstdint>
#include <memory>
#include <vector>

#include "app/gui/gui_options.hpp"
#include "app/gui/overlays.hpp"
#include "app/gui/panels.hpp"
#include "app/gui/recent_files.hpp"
#include "app/gui/snapshot_ring.hpp"
#include "app/gui/view_framebuffer.hpp"
#include "app/gui/window_recorder.hpp"
#include "render/snapshot_renderer.hpp"

struct GLFWwindow;

namespace sievelab {

// Where the scripted mode is (gui_options.hpp).
struct ScriptState {
  std::uint64_t targeted_run = 0;  // the run its "run to" was set for
  bool dropped = false;            // the --drop event was delivered
  std::uint64_t run_before_drop = 0;
  bool live_changed = false;       // the --live-change was applied
  int frames_since_done = -1;
  std::size_t keys_pressed = 0;
  int frames_since_keys = 0;
  bool shot_taken = false;
  // --replay-check: where it is, the time of the snapshot it marked, frames in the stage so far
  enum class Replay : std::uint8_t { waiting, marked, scrubbed, leaving, done } replay = Replay::waiting;
  double replay_mark_t_s = 0;
  int frames_in_replay_stage = 0;
};

// The frames drawn while the run stepped, for the summary line at exit: their rate and their
// mean drawing time (the smoothed readouts of the overlay mix in paused frames).
struct SteppingFrames {
  int count = 0;
  double draw_sum_s = 0, bed_sum_s = 0;
  std::chrono::steady_clock::time_point first, last;
  // draw_s: the frame from its events to its swap; bed_s: the bed's drawing within it (0 when
  // the bed was not drawn again)
  void add(std::chrono::steady_clock::time_point now, double draw_s, double bed_s) {
    if (count++ == 0) first = now;
    last = now;
    draw_sum_s += draw_s;
    bed_sum_s += bed_s;
  }
  double frames_per_s() const {
    const double span_s = std::chrono::duration<double>(last - first).count();
    return count > 1 && span_s > 0 ? (count - 1) / span_s : 0;
  }
  double mean_draw_s() const { return count ? draw_sum_s / count : 0; }
  double mean_bed_s() const { return count ? bed_sum_s / count : 0; }
};

struct GuiSession {
  GuiSession(const GuiOptions& o, GLFWwindow* w, SimulationThread& s) : options(o), window(w), sim(s) {}
  const GuiOptions& options;
  GLFWwindow* window;
  SimulationThread& sim;
  std::unique_ptr<SnapshotRenderer> renderer;
  std::unique_ptr<ViewFramebuffer> view_fb;
  PlotFonts fonts;
  PanelState panels;
  WindowState ui;
  RunHistory history;
  SnapshotRing ring;
  RecentFiles recent{RecentFiles::default_store()};
  WindowRecorder recorder;
  ViewSettings view, drawn_view;
  std::uint64_t drawn_sequence = 0;  // of the bed drawn last (0: none yet)
  std::size_t drawn_replay = 0;      // its ring index + 1 when a replayed one, else 0
  int drawn_w = 0, drawn_h = 0, drawn_samples = -1;
  bool bed_in_window = false;        // drawn into the window (bed_view.cpp, live_software_frame), not the view's framebuffer
  bool software_gl = false;  // the window's renderer draws on the CPU (render/gl_context.hpp)
  std::vector<std::array<int, 2>> pending_keys;  // {GLFW key, mods}, from the callback or the script
  int contacts = 0;
  std::uint64_t contacts_of = ~std::uint64_t{0};  // the shown snapshot's key they were counted for
  UiTimes times;
  double ui_fps = 0;
  SteppingFrames stepping_frames;
  ScriptState script;
  int load_failures = 0;  // scene files refused (dropped, recent, typed)
  int status = 0;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_frame = start;
};

// gui_app.cpp: the snapshot the 3D view and the overlays show (the replayed one or the newest).
const Snapshot& shown_snapshot(const GuiSession& session);

// gui_input.cpp: the GLFW callbacks (keys, drops) and what they do.
void install_input_callbacks(GuiSession& session);  // before ImGui's, which chain to them
void deliver_drop(GLFWwindow* window, int count, const char** paths);  // the drop callback
void handle_pending_input(GuiSession& session);      // keys and scene loads of this frame

// gui_script.cpp: one frame of the scripted mode (after the frame is drawn, before the swap).
void scripted_frame(GuiSession& session, int fb_w, int fb_h);

}  // namespace sievelab
