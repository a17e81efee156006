#include "app/gui/overlays.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include <imgui.h>

#include "app/gui/gui_keys.hpp"

namespace sievelab {
namespace {

constexpr ImGuiWindowFlags kOverlay = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                      ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                                      ImGuiWindowFlags_NoNav | ImGuiWindowFlags_AlwaysAutoResize;

ImU32 to_u32(const Eigen::Vector3f& c) { return ImGui::ColorConvertFloat4ToU32(ImVec4(c.x(), c.y(), c.z(), 1)); }

// One row of the info table: name, value, and a tooltip that says what it means.
void info_row(const char* name, const char* tip, const char* format, ...) IM_FMTARGS(3);
void info_row(const char* name, const char* tip, const char* format, ...) {
  ImGui::TableNextRow();
  ImGui::TableSetColumnIndex(0);
  ImGui::TextUnformatted(name);
  if (tip && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tip);
  ImGui::TableSetColumnIndex(1);
  va_list args;
  va_start(args, format);
  ImGui::TextV(format, args);
  va_end(args);
}

// The step's stages as the info overlay names them (core/sim/stage_times.hpp, in its order).
struct TimingLabel {
  const char* name;
  const char* tip;
};
constexpr TimingLabel kStageLabels[kStageCount] = {
    {"integration", "pass A: the first half kick and the drift of every particle (paper Eqs. 11-14)"},
    {"mesh motion", "the mesh and the column moved to t + dt"},
    {"neighbour list", "the Verlet list and its pair table, rebuilt when a particle has moved half the skin"},
    {"contacts: cross pairs", "pass B: particle-particle contacts of the pairs that cross from one block into another"},
    {"contacts: block, walls, mesh",
     "pass C: particle-particle contacts inside each block, the column, planes and mesh, gravity and the second "
     "half kick, fused in one loop over the particles (so not timed apart)"},
    {"diagnostics", "the sieve's tallies, the energy ledger check and the cycle-blocking observations"},
};
constexpr const char* kStageTimingTip =
    "Wall time of each stage of Simulation::step, taken by the thread that runs the step around each stage: a "
    "parallel pass's time includes the waits at its end-of-pass barrier. Means per step over the steps since "
    "the simulation thread's previous publication.";

// The right-hand column pair of the timing table: what the threads call besides the step.
struct CallTime {
  TimingLabel label;
  double seconds;
};

void timing_cell_text(int column, const TimingLabel& label) {
  ImGui::TableSetColumnIndex(column);
  ImGui::TextUnformatted(label.name);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", label.tip);
}

void timing_call_cells(const CallTime* call) {
  if (!call) return;
  timing_cell_text(4, call->label);
  ImGui::TableSetColumnIndex(5);
  ImGui::Text("%.3f", call->seconds * 1e3);
}

// One row: a stage (us per step, its share of the step and a bar of it) and, beside it, a call.
void timing_row(const TimingLabel& stage, double stage_s, double step_s, const CallTime* call) {
  ImGui::TableNextRow();
  timing_cell_text(0, stage);
  ImGui::TableSetColumnIndex(1);
  ImGui::Text("%.1f", stage_s * 1e6);
  const double share = step_s > 0 ? stage_s / step_s : 0;
  ImGui::TableSetColumnIndex(2);
  ImGui::Text("%.0f %%", 100 * share);
  ImGui::TableSetColumnIndex(3);
  const ImVec2 p = ImGui::GetCursorScreenPos();
  ImGui::GetWindowDrawList()->AddRectFilled(ImVec2(p.x, p.y + 3),
                                            ImVec2(p.x + std::max(50.0f * static_cast<float>(share), 1.0f), p.y + 13),
                                            IM_COL32(0, 114, 178, 255));
  ImGui::Dummy(ImVec2(50, 14));
  timing_call_cells(call);
}

// The timing view: the step's stages, us per step and % of the step (simulation thread), and
// beside them the other calls, ms per call (simulation thread) or per frame (UI thread).
void draw_timing_table(const SimStatus& st, const UiTimes& times) {
  double step_s = 0;
  for (double x : st.stage_mean_s) step_s += x;
  const CallTime calls[] = {
      {{"sample (blocking)", "simulation thread: a diagnostics sample that updates the blocking map"}, st.sample_wall_s},
      {{"snapshot copy", "simulation thread: the copy of a publication"}, st.snapshot_wall_s},
      {{"Simulation::step", "simulation thread: one whole step, smoothed over ~50 steps"}, st.step_wall_s},
      {{"draw bed", "UI thread: the bed drawn into the 3D view (when it is redrawn)"}, times.draw_bed_s},
      {{"UI frame", "UI thread: one frame's work (panels, overlays, bed, present), no pacing sleep"}, times.frame_s},
      {{"frame drawing", "UI thread: a frame from its events to the end of its swap; meanwhile the steps run on one "
                         "thread, and frames are spaced so as to cost the stepping at most --draw-cost of its speed"},
       times.draw_s},
      {{"step, one thread", "simulation thread: a step while a frame is drawn (on one thread), ~500 of them"},
       st.solo_step_wall_s},
      {{"step, all threads", "simulation thread: a step between frames (on all threads) once the pool is going, past the "
                          "first 100 after a frame, ~500 of them"},
       st.pooled_step_wall_s},
  };
  constexpr int kCalls = sizeof calls / sizeof calls[0];
  if (!ImGui::BeginTable("timing", 6, ImGuiTableFlags_SizingFixedFit)) return;
  ImGui::TableNextRow();
  ImGui::TableSetColumnIndex(0);
  ImGui::TextDisabled("step stages, mean of %llu", static_cast<unsigned long long>(st.stage_mean_steps));
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", kStageTimingTip);
  ImGui::TableSetColumnIndex(1);
  ImGui::TextDisabled("us");
  ImGui::TableSetColumnIndex(2);
  ImGui::TextDisabled("%%");
  ImGui::TableSetColumnIndex(4);
  ImGui::TextDisabled("per call");
  ImGui::TableSetColumnIndex(5);
  ImGui::TextDisabled("ms");
  for (int k = 0; k < kStageCount; ++k) timing_row(kStageLabels[k], st.stage_mean_s[k], step_s, k < kCalls ? &calls[k] : nullptr);
  timing_row({"step (sum)", kStageTimingTip}, step_s, step_s, kStageCount < kCalls ? &calls[kStageCount] : nullptr);
  for (int k = kStageCount + 1; k < kCalls; ++k) {  // calls beyond the stages' rows
    ImGui::TableNextRow();
    timing_call_cells(&calls[k]);
  }
  ImGui::EndTable();
}

}  // namespace

// The 3D view's window: no background (the bed is copied in underneath), the mouse camera,
// and a line of text over the picture.
void draw_view_window(const WindowLayout& layout, ViewSettings& view, const SimFrame& frame, const Snapshot& s) {
  const PixelRect& r = layout.view3d;
  ImGui::SetNextWindowPos(ImVec2(r.x0, r.y0), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(r.width(), r.height()), ImGuiCond_Always);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0);
  ImGui::Begin("##view", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoBackground | ImGuiWindowFlags_NoMove |
                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus);
  ImGui::SetCursorScreenPos(ImVec2(r.x0, r.y0));
  ImGui::InvisibleButton("##bed", ImVec2(r.width(), r.height()),
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                             ImGuiButtonFlags_MouseButtonMiddle);
  const ImGuiIO& io = ImGui::GetIO();
  const SceneExtent extent = scene_extent(frame.snapshot);
  if (ImGui::IsItemActive() && (io.MouseDelta.x != 0 || io.MouseDelta.y != 0)) {
    if (io.MouseDown[0]) {
      view.mode = ViewMode::orbit;
      view.orbit.orbit(io.MouseDelta.x, io.MouseDelta.y);
    } else if (io.MouseDown[1] || io.MouseDown[2]) {
      view.orbit.pan(io.MouseDelta.x, io.MouseDelta.y, r.height(), extent);
    }
  }
  if (ImGui::IsItemHovered() && io.MouseWheel != 0) view.orbit.zoom_by(io.MouseWheel);

  const SimStatus& st = frame.status;
  int countable = static_cast<int>(s.apertures.size()), blocked = 0;
  for (const ApertureState& a : s.apertures) blocked += a.blocked;
  char line[200];
  std::snprintf(line, sizeof line, "%s   t = %.3f s   %s   blocked %d of %d apertures", to_string(st.phase), s.t_s,
                to_string(st.scene.mesh.kind), blocked, countable);
  ImDrawList* list = ImGui::GetWindowDrawList();
  list->AddText(ImVec2(r.x0 + 10, r.y0 + 8), IM_COL32(30, 30, 40, 255), line);
  if (st.phase == RunPhase::settling || st.phase == RunPhase::building)
    list->AddText(ImVec2(r.x0 + 10, r.y0 + 28), IM_COL32(160, 60, 0, 255),
                  "settling the bed on the closed shutter (t = 0 when it opens)...");
  ImGui::End();
  ImGui::PopStyleVar(2);
}

int count_contacts(const Snapshot& s) {
  const std::size_t n = std::min({s.x_m.size(), s.y_m.size(), s.z_m.size(), s.radius_m.size()});
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return s.x_m[a] < s.x_m[b]; });
  float r_max = 0;
  for (std::size_t i = 0; i < n; ++i) r_max = std::max(r_max, s.radius_m[i]);
  int contacts = 0;
  for (std::size_t a = 0; a < n; ++a) {
    const std::uint32_t i = order[a];
    for (std::size_t b = a + 1; b < n; ++b) {
      const std::uint32_t j = order[b];
      if (s.x_m[j] - s.x_m[i] > s.radius_m[i] + r_max) break;
      const float dx = s.x_m[j] - s.x_m[i], dy = s.y_m[j] - s.y_m[i], dz = s.z_m[j] - s.z_m[i];
      const float reach = s.radius_m[i] + s.radius_m[j];
      contacts += dx * dx + dy * dy + dz * dz < reach * reach;
    }
  }
  return contacts;
}

void draw_help_overlay(WindowState& window, const WindowLayout& layout) {
  if (!window.show_help) return;
  const PixelRect& r = layout.view3d;
  ImGui::SetNextWindowPos(ImVec2(r.x0 + r.width() / 2, std::max(8.0f, r.y0 + 8)), ImGuiCond_Always, ImVec2(0.5f, 0));
  ImGui::SetNextWindowBgAlpha(1.0f);
  ImGui::Begin("Help", &window.show_help, (kOverlay & ~ImGuiWindowFlags_NoDecoration) | ImGuiWindowFlags_NoCollapse |
                                             ImGuiWindowFlags_NoResize);
  if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
    const auto row = [](const char* what_to_do, const char* what_it_does) {
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      ImGui::TextUnformatted(what_to_do);
      ImGui::TableSetColumnIndex(1);
      ImGui::TextUnformatted(what_it_does);
    };
    for (const KeyBinding& b : key_bindings()) row(b.keys, b.what);
    for (const MouseBinding& m : mouse_bindings()) row(m.gesture, m.what);
    ImGui::EndTable();
  }
  ImGui::End();
}

void draw_info_overlay(const PanelContext& c, const ShownSnapshot& shown, const UiTimes& times) {
  if (!c.window.show_info) return;
  const PixelRect& r = c.layout.view3d;
  const SimStatus& st = c.frame.status;
  const Snapshot& s = shown.snapshot;
  ImGui::SetNextWindowPos(ImVec2(r.x1 - 8, r.y0 + 30), ImGuiCond_Always, ImVec2(1, 0));
  ImGui::SetNextWindowBgAlpha(0.85f);
  ImGui::Begin("##info", nullptr, kOverlay);
  if (ImGui::BeginTable("info", 2, ImGuiTableFlags_SizingFixedFit)) {
    info_row("t", shown.replay ? "simulated time of the replayed snapshot" : "simulated time", "%.4f s%s", s.t_s,
             shown.replay ? " (replay)" : "");
    info_row("real-time factor",
             "simulated seconds per wall-clock second over the last half second of stepping: 1 is real time, "
             "0.01 means a simulated second takes 100 s",
             "%.3g", st.real_time_factor);
    info_row("steps/s", "time steps per wall-clock second", "%.0f", st.steps_per_second);
    info_row("UI fps", "frames of this window per second (capped by --fps)", "%.0f", c.ui_frames_per_s);
    info_row("particles left", "particles still above the mesh or on it", "%d", static_cast<int>(s.x_m.size()));
    info_row("contacts", "particle pairs overlapping in the snapshot shown", "%d", shown.contacts);
    const double rel = st.energy_scale_j > 0 ? st.energy_residual_j / st.energy_scale_j : 0;
    info_row("energy residual",
             "(E now - E at t = 0) - work in + dissipated: 0 for an exact integration; in % of the bed's energy",
             "%.3g J (%.2g %%)", st.energy_residual_j, 100 * rel);
    const TimeStepReport& ts = st.time_step;
    if (ts.critical_s > 0)
      info_row("dt / critical", "the time step against the smaller of the Rayleigh and Hertz-contact limits",
               "%.3g / %.3g us (%.0f %%)", ts.dt_s * 1e6, ts.critical_s * 1e6, 100 * ts.dt_s / ts.critical_s);
    ImGui::EndTable();
  }
  ImGui::Separator();
  draw_timing_table(st, times);
  ImGui::End();
}

// A colour bar of the renderer's scale (render/colour_map.hpp), 0 to `top` under its title.
void colour_bar(ImDrawList& list, const char* title, const char* top_format, float top) {
  ImGui::TextUnformatted(title);
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const int steps = 32;
  const float w = 160, h = 12;
  for (int k = 0; k < steps; ++k)
    list.AddRectFilled(ImVec2(p.x + w * k / steps, p.y), ImVec2(p.x + w * (k + 1) / steps + 0.5f, p.y + h),
                       to_u32(sequential_colour((k + 0.5f) / steps)));
  ImGui::Dummy(ImVec2(w, h));
  ImGui::Text("0");
  char text[32];
  std::snprintf(text, sizeof text, top_format, top);
  ImGui::SameLine(w - ImGui::CalcTextSize(text).x + ImGui::GetStyle().WindowPadding.x);
  ImGui::TextUnformatted(text);
}

void draw_colour_key(const PanelContext& c, const FrameScales& scales) {
  const PixelRect& r = c.layout.view3d;
  const Palette palette;
  const ViewSettings& v = c.view;
  ImGui::SetNextWindowPos(ImVec2(r.x0 + 8, r.y1 - (c.ring.size() >= 2 ? 48 : 8)), ImGuiCond_Always, ImVec2(0, 1));
  ImGui::SetNextWindowBgAlpha(0.85f);
  ImGui::Begin("##key", nullptr, kOverlay);
  ImDrawList& list = *ImGui::GetWindowDrawList();
  const auto swatch = [&](ImU32 colour, bool round, const char* text) {
    const ImVec2 p = ImGui::GetCursorScreenPos();
    if (round) list.AddCircleFilled(ImVec2(p.x + 7, p.y + 8), 6, colour);
    else list.AddRectFilled(ImVec2(p.x + 1, p.y + 2), ImVec2(p.x + 13, p.y + 14), colour);
    ImGui::Dummy(ImVec2(16, 16));
    ImGui::SameLine();
    ImGui::TextUnformatted(text);
  };
  char text[96];
  const ParticlesSection& particles = c.frame.status.scene.particles;
  if (v.colour_by == ColourBy::size_class) {
    std::snprintf(text, sizeof text, "small, %.3g mm", particles.small_diameter_m * 1e3);
    swatch(to_u32(palette.small_particle), true, text);
    std::snprintf(text, sizeof text, "large, %.3g mm", particles.large_diameter_m * 1e3);
    swatch(to_u32(palette.large_particle), true, text);
  } else if (v.colour_by == ColourBy::speed) {
    colour_bar(list, "speed (m/s)", "%.2g", scales.particle_max);
  } else {
    colour_bar(list, "height above the mesh (mm)", "%.0f", 1e3f * scales.particle_max);
  }
  // the apertures as the renderer paints them: by plug dwell in the top view's map, else red
  if (scales.dwell_map) {
    colour_bar(list, "blocked apertures: plug dwell (s)", "%.3g", scales.dwell_max_s);
    if (v.highlight_plugging) swatch(to_u32(palette.blocked_aperture), true, "plugging particle");
  } else {
    swatch(to_u32(palette.blocked_aperture), false, v.highlight_plugging ? "blocked aperture / its plug" : "blocked aperture");
  }
  ImGui::End();
}

}  // namespace sievelab
