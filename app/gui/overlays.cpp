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

// A bar of the timing view: width in proportion to the dearest entry, the time beside it.
void timing_bar(const char* name, double seconds, double largest_s) {
  ImGui::TextUnformatted(name);
  ImGui::SameLine(150);
  const float w = 120.0f * static_cast<float>(largest_s > 0 ? seconds / largest_s : 0);
  const ImVec2 p = ImGui::GetCursorScreenPos();
  ImGui::GetWindowDrawList()->AddRectFilled(ImVec2(p.x, p.y + 3), ImVec2(p.x + std::max(w, 1.0f), p.y + 13),
                                            IM_COL32(0, 114, 178, 255));
  ImGui::Dummy(ImVec2(124, 14));
  ImGui::SameLine();
  ImGui::Text("%7.3f ms", seconds * 1e3);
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
  ImGui::TextDisabled("time per call (simulation thread | UI thread)");
  const double largest = std::max({st.step_wall_s, st.sample_wall_s, st.snapshot_wall_s, times.draw_bed_s, times.frame_s});
  timing_bar("step", st.step_wall_s, largest);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Simulation::step: neighbour list, contacts, mesh and integration together (the core keeps no "
                      "per-stage clock)");
  timing_bar("sample (blocking)", st.sample_wall_s, largest);
  timing_bar("snapshot copy", st.snapshot_wall_s, largest);
  timing_bar("draw bed", times.draw_bed_s, largest);
  timing_bar("UI frame", times.frame_s, largest);
  ImGui::End();
}

void draw_colour_key(const PanelContext& c, const Snapshot& s) {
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
  } else {
    // the renderer's scale: 0 to the snapshot's largest value (snapshot_renderer.cpp)
    float top = 0;
    const float mesh_top = static_cast<float>((std::isfinite(s.mesh.top_z_m) ? s.mesh.top_z_m : 0.0) + s.mesh_z_m);
    for (std::size_t i = 0; i < s.x_m.size(); ++i)
      top = std::max(top, v.colour_by == ColourBy::speed ? (i < s.speed_mps.size() ? s.speed_mps[i] : 0.0f)
                                                         : 1e3f * (s.z_m[i] - mesh_top));
    ImGui::TextUnformatted(v.colour_by == ColourBy::speed ? "speed (m/s)" : "height above the mesh (mm)");
    const ImVec2 p = ImGui::GetCursorScreenPos();
    const int steps = 32;
    const float w = 160, h = 12;
    for (int k = 0; k < steps; ++k)
      list.AddRectFilled(ImVec2(p.x + w * k / steps, p.y), ImVec2(p.x + w * (k + 1) / steps + 0.5f, p.y + h),
                         to_u32(sequential_colour((k + 0.5f) / steps)));
    ImGui::Dummy(ImVec2(w, h));
    ImGui::Text("0");
    std::snprintf(text, sizeof text, v.colour_by == ColourBy::speed ? "%.2g" : "%.0f", top);
    ImGui::SameLine(w - ImGui::CalcTextSize(text).x + ImGui::GetStyle().WindowPadding.x);
    ImGui::TextUnformatted(text);
  }
  swatch(to_u32(palette.blocked_aperture), false, v.highlight_plugging ? "blocked aperture / its plug" : "blocked aperture");
  ImGui::End();
}

}  // namespace sievelab
