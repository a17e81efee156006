// The scripted mode (gui_options.hpp): runs the window to a given state without a user, for
// tests and for the README's pictures. It acts only as a user would: commands, the drop
// callback, key presses through the same handler as the keyboard's, and the replay bar's
// scrub (panels.hpp scrub_replay).
#include <chrono>
#include <cstdio>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "app/gui/gui_keys.hpp"
#include "app/gui/gui_session.hpp"
#include "app/gui/shown_dump.hpp"

namespace sievelab {
namespace {

// The run is where it was asked to be (or can go no further).
bool run_there(const SimFrame& frame, double run_for_s) {
  if (frame.sequence == 0) return false;
  const RunPhase phase = frame.status.phase;
  if (phase == RunPhase::stopped || phase == RunPhase::failed) return true;
  if (run_for_s <= 0) return phase == RunPhase::running || phase == RunPhase::paused;
  return phase == RunPhase::paused && frame.snapshot.t_s + 0.5 * frame.status.time_step.dt_s >= run_for_s;
}

// Each new run (the first, a dropped scene) is sent to --run-for, or first to --live-change's
// time; there the change is made and the run goes on.
void steer_run(GuiSession& g, const SimFrame& frame) {
  const GuiOptions& o = g.options;
  ScriptState& sc = g.script;
  if (o.run_for_s <= 0 || frame.sequence == 0) return;
  if (frame.status.run_id != sc.targeted_run) {
    sc.targeted_run = frame.status.run_id;
    sc.live_changed = false;
    g.sim.push(RunTo{o.live_t_s > 0 ? o.live_t_s : o.run_for_s});
  }
  if (o.live_t_s > 0 && !sc.live_changed && frame.status.phase == RunPhase::paused &&
      frame.snapshot.t_s + 0.5 * frame.status.time_step.dt_s >= o.live_t_s) {
    sc.live_changed = true;
    g.sim.push(SetVibration{o.live_frequency_hz, o.live_amplitude_mm * 1e-3});
    g.sim.push(RunTo{o.run_for_s});
  }
}

// --replay-check: appends what the window shows to the check's file.
void record_shown(GuiSession& g, const char* label) {
  if (append_shown_snapshot(g.options.replay_check_file, label, shown_snapshot(g), g.ui.replaying)) return;
  std::fprintf(stderr, "sievelab-gui: --replay-check: cannot write %s\n", g.options.replay_check_file.c_str());
  g.status = 1;
}

// --replay-check on the way: the first snapshot at or after T that the replay kept, while it
// is on screen (live: the newest frame, kept as it came in).
void mark_for_replay(GuiSession& g, const SimFrame& frame) {
  ScriptState& sc = g.script;
  const double t_s = frame.snapshot.t_s;
  if (g.options.replay_check_t_s <= 0 || sc.replay != ScriptState::Replay::waiting || frame.sequence == 0) return;
  if (g.ui.replaying || g.ring.empty() || t_s < g.options.replay_check_t_s || g.ring.newest_t_s() != t_s) return;
  record_shown(g, "mark");
  sc.replay_mark_t_s = t_s;
  sc.replay = ScriptState::Replay::marked;
}

// --replay-check at the run's end: back to the mark through the replay bar's slider, what is
// shown then, End (through the key handler), the live snapshot. True while it has work left.
bool check_replay(GuiSession& g, const SimFrame& frame) {
  using Replay = ScriptState::Replay;
  ScriptState& sc = g.script;
  if (g.options.replay_check_t_s <= 0 || sc.replay == Replay::done) return false;
  const auto next = [&](Replay r) {
    sc.replay = r;
    sc.frames_in_replay_stage = 0;
  };
  ++sc.frames_in_replay_stage;
  switch (sc.replay) {
    case Replay::waiting:
      std::fprintf(stderr, "sievelab-gui: --replay-check: no snapshot at or after t = %g s was kept before the end\n",
                   g.options.replay_check_t_s);
      g.status = 1;
      next(Replay::done);
      return false;
    case Replay::marked:
      scrub_replay(g.ui, g.ring, g.sim, g.ring.index_near(sc.replay_mark_t_s));
      next(Replay::scrubbed);
      return true;
    case Replay::scrubbed:  // a frame or two later, with the replayed bed drawn
      if (sc.frames_in_replay_stage < 2 || g.drawn_replay != g.ui.replay_index + 1) return true;
      record_shown(g, "scrubbed");
      g.pending_keys.push_back({GLFW_KEY_END, 0});
      next(Replay::leaving);
      return true;
    case Replay::leaving:
      if (sc.frames_in_replay_stage < 2 || g.ui.replaying || g.drawn_replay != 0 || g.drawn_sequence != frame.sequence)
        return true;
      record_shown(g, "live");
      next(Replay::done);
      return false;
    case Replay::done: break;
  }
  return false;
}

bool script_done(const GuiSession& g, const SimFrame& frame) {
  const GuiOptions& o = g.options;
  const ScriptState& sc = g.script;
  if (!o.drop.empty() && !(sc.dropped && frame.status.run_id > sc.run_before_drop)) return false;
  if (o.live_t_s > 0 && !sc.live_changed && frame.status.phase != RunPhase::stopped) return false;
  return run_there(frame, o.run_for_s);
}

void finish(GuiSession& g, const SimFrame& frame, int fb_w, int fb_h) {
  const GuiOptions& o = g.options;
  std::string error;
  if (!o.screenshot.empty() && !g.script.shot_taken) {
    g.script.shot_taken = true;
    if (write_window_png(fb_w, fb_h, o.screenshot, &error))
      std::printf("sievelab-gui: wrote %s (%dx%d)\n", o.screenshot.c_str(), fb_w, fb_h);
    else {
      std::fprintf(stderr, "sievelab-gui: screenshot: %s\n", error.c_str());
      g.status = 1;
    }
  }
  if (frame.status.phase == RunPhase::stopped && g.status == 0) g.status = 3;
  if (frame.status.phase == RunPhase::failed && g.status == 0) g.status = 2;
  if (o.quit) glfwSetWindowShouldClose(g.window, GLFW_TRUE);
}

}  // namespace

void scripted_frame(GuiSession& g, int fb_w, int fb_h) {
  const GuiOptions& o = g.options;
  if (!o.scripted()) return;
  ScriptState& sc = g.script;
  const SimFrame& frame = g.sim.latest();
  if (!o.drop.empty() && !sc.dropped && frame.sequence > 0) {
    sc.dropped = true;
    sc.run_before_drop = frame.status.run_id;
    const char* paths[] = {o.drop.c_str()};
    deliver_drop(g.window, 1, paths);  // what GLFW calls when a file is dropped on the window
  }
  if (sc.dropped && g.load_failures > 0 && !glfwWindowShouldClose(g.window)) {
    g.status = 2;  // the dropped file was refused (the reason is printed): bad input
    glfwSetWindowShouldClose(g.window, GLFW_TRUE);
    return;
  }
  steer_run(g, frame);
  mark_for_replay(g, frame);
  // A few frames after the run is there, so that the panels and the bed show its end; then
  // the keys, one a frame; then (the bed drawn up to date) the screenshot.
  if (sc.frames_since_done < 0 && script_done(g, frame)) sc.frames_since_done = 0;
  const bool bed_current = g.drawn_sequence == frame.sequence || g.drawn_replay > 0;
  if (sc.frames_since_done >= 0 && ++sc.frames_since_done >= 4 && bed_current) {
    if (check_replay(g, frame)) {
      // the keys and the screenshot come after the replay check
    } else if (sc.keys_pressed < o.press.size()) {
      int key = 0, mods = 0;
      parse_key_chord(o.press[sc.keys_pressed++], key, mods);  // checked by parse_gui_options
      g.pending_keys.push_back({key, mods});
      sc.frames_since_keys = 0;
    } else if (++sc.frames_since_keys >= 3 && run_there(frame, o.run_for_s)) {
      finish(g, frame, fb_w, fb_h);
    }
  }
  const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - g.start).count();
  if (o.timeout_s > 0 && elapsed_s > o.timeout_s && !glfwWindowShouldClose(g.window)) {
    std::fprintf(stderr, "sievelab-gui: scripted run timed out after %.0f s (phase %s, t = %.4f s)\n", o.timeout_s,
                 to_string(frame.status.phase), frame.snapshot.t_s);
    std::string error;
    if (!o.screenshot.empty() && !sc.shot_taken) write_window_png(fb_w, fb_h, o.screenshot, &error);
    g.status = 1;
    glfwSetWindowShouldClose(g.window, GLFW_TRUE);
  }
}

}  // namespace sievelab
