#include "app/gui/bed_view.hpp"

#include <string>

#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include "app/gui/running_mean.hpp"
#include "app/gui/view_framebuffer.hpp"
#include "render/gl_api.hpp"

namespace sievelab {

bool stepping(const SimFrame& frame) {
  return frame.status.phase == RunPhase::running || frame.status.phase == RunPhase::settling;
}

RenderOptions render_options(const ViewSettings& view, const Snapshot& snapshot, int width, int height) {
  RenderOptions o;
  o.colour_by = view.colour_by;
  o.show_column = view.show_column;
  o.samples = view.samples;
  o.show_particles = view.show_particles;
  o.show_small = view.show_small;
  o.show_large = view.show_large;
  if (view.cut) o.cut_y_max_m = view.cut_y_mm * 1e-3f;
  o.highlight_plugging = view.highlight_plugging;
  switch (view.mode) {
    case ViewMode::orbit:
      o.view = ViewPreset::oblique;
      o.camera = view.orbit.camera(scene_extent(snapshot), static_cast<float>(width) / static_cast<float>(height));
      break;
    case ViewMode::top: o.view = ViewPreset::top; break;
    case ViewMode::side: o.view = ViewPreset::side; break;
  }
  return o;
}

namespace {

// A frame of a stepping run under a software renderer, neither a replay nor a picture (a
// screenshot's frame, a recording's): its bed is new nearly every frame, drawn without
// multisampling (4x costs as much again as the whole frame) and straight into the window at the
// view's place (present), not into the view's framebuffer and then copied (the copy, a textured
// quad over the whole view, took ~5 ms of a 1600x1000 window's frame under llvmpipe).
bool live_software_frame(const GuiSession& g, const SimFrame& frame, std::size_t replay) {
  const bool picture = g.ui.screenshot_requested || g.ui.record_toggle_requested || g.recorder.recording();
  return g.software_gl && stepping(frame) && replay == 0 && !picture;
}

std::size_t replay_shown(const GuiSession& g) { return g.ui.replaying && !g.ring.empty() ? g.ui.replay_index + 1 : 0; }

// Records what the bed drawn now shows; into_window: drawn into the window, not the view's
// framebuffer (which then no longer holds it).
void note_bed_drawn(GuiSession& g, std::uint64_t sequence, std::size_t replay, int w, int h, int samples, bool into_window,
                    double drawn_s) {
  smooth(g.times.draw_bed_s, drawn_s);
  g.drawn_sequence = sequence;
  g.drawn_replay = replay;
  g.drawn_view = g.view;
  g.drawn_w = w;
  g.drawn_h = h;
  g.drawn_samples = samples;
  g.bed_in_window = into_window;
}

// The bed into the view's framebuffer, drawn again only for a new snapshot, a new camera, a new
// size or new multisampling; the seconds its drawing took (0: not drawn).
double draw_bed_into_view_framebuffer(GuiSession& g, std::uint64_t sequence, std::size_t replay, int w, int h) {
  const int samples = g.view.samples;
  if (!g.bed_in_window && sequence == g.drawn_sequence && replay == g.drawn_replay && g.view == g.drawn_view &&
      w == g.drawn_w && h == g.drawn_h && samples == g.drawn_samples)
    return 0;
  std::string error;
  if (!g.view_fb->ensure(w, h, samples, &error)) return 0;
  const auto start = Clock::now();
  const Snapshot& shown = shown_snapshot(g);
  g.view_fb->bind_for_drawing();
  g.renderer->draw(shown, render_options(g.view, shown, w, h), w, h);
  g.view_fb->resolve();
  gl::Finish();  // so that the time below is the drawing's, not only its queueing
  const double drawn_s = seconds_since(start);
  note_bed_drawn(g, sequence, replay, w, h, samples, false, drawn_s);
  return drawn_s;
}

// The bed straight into the window (bound now) at the view's place; the seconds it took.
double draw_bed_into_window(GuiSession& g, const PixelRect& view, int fb_h, std::uint64_t sequence) {
  const int w = static_cast<int>(view.width()), h = static_cast<int>(view.height());
  const auto start = Clock::now();
  const Snapshot& shown = shown_snapshot(g);
  g.renderer->draw(shown, render_options(g.view, shown, w, h), w, h, static_cast<int>(view.x0),
                   fb_h - static_cast<int>(view.y0) - h);  // GL counts window rows from the bottom
  gl::Finish();
  const double drawn_s = seconds_since(start);
  note_bed_drawn(g, sequence, 0, w, h, 0, true, drawn_s);
  return drawn_s;
}

}  // namespace

double present(GuiSession& g, const WindowLayout& layout, int fb_w, int fb_h) {
  const SimFrame& frame = g.sim.latest();
  const PixelRect& view = layout.view3d;
  const int w = static_cast<int>(view.width()), h = static_cast<int>(view.height());
  const std::size_t replay = replay_shown(g);
  const bool bed = g.renderer && frame.sequence > 0 && w > 0 && h > 0;
  const bool into_window = bed && live_software_frame(g, frame, replay);
  double bed_s = 0;
  if (bed && !into_window) bed_s = draw_bed_into_view_framebuffer(g, frame.sequence, replay, w, h);
  gl::BindFramebuffer(GL_FRAMEBUFFER, 0);
  gl::Viewport(0, 0, fb_w, fb_h);
  gl::Disable(GL_SCISSOR_TEST);
  gl::ClearColor(kPanelBackgroundRgb[0] / 255.0f, kPanelBackgroundRgb[1] / 255.0f, kPanelBackgroundRgb[2] / 255.0f, 1);
  gl::Clear(GL_COLOR_BUFFER_BIT);
  if (into_window) bed_s = draw_bed_into_window(g, view, fb_h, frame.sequence);
  else if (g.drawn_sequence > 0 && !g.bed_in_window && w > 0)
    g.view_fb->present(static_cast<int>(view.x0), static_cast<int>(view.y0), fb_h);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  return bed_s;
}

}  // namespace sievelab
