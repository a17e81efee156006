#include "app/gui/panels.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "app/outputs/settle_progress.hpp"
#include "app/scene/scene_file.hpp"
#include "render/plot_presets.hpp"

namespace sievelab {
namespace {

constexpr ImGuiWindowFlags kFixedWindow = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                          ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                                          ImGuiWindowFlags_NoBringToFrontOnFocus;
const MeshKind kMeshKinds[] = {MeshKind::woven, MeshKind::plate, MeshKind::bead, MeshKind::floor, MeshKind::none};
const char* const kMeshNames[] = {"woven", "plate", "bead", "floor", "none"};
const Arrangement kArrangements[] = {Arrangement::random, Arrangement::small_top, Arrangement::small_bottom};
const char* const kArrangementNames[] = {"random", "small on top", "small at the bottom"};
const ColourBy kColours[] = {ColourBy::size_class, ColourBy::speed, ColourBy::height};
const char* const kColourNames[] = {"size class", "speed", "height"};

void place(const PixelRect& r) {
  ImGui::SetNextWindowPos(ImVec2(r.x0, r.y0), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(r.width(), r.height()), ImGuiCond_Always);
}

template <class T, std::size_t N>
int index_of(const T (&values)[N], T v) {
  for (std::size_t i = 0; i < N; ++i)
    if (values[i] == v) return static_cast<int>(i);
  return 0;
}

void help_marker(const char* text) {
  ImGui::SameLine();
  ImGui::TextDisabled("(?)");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text);
}

void note(PanelState& s, std::string text, bool error) {
  s.message = std::move(text);
  s.message_is_error = error;
}

void scene_section(PanelState& s, PanelContext& c) {
  const Scene& scene = c.frame.status.scene;
  if (!ImGui::CollapsingHeader("Scene", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::Text("%s", scene.name.c_str());

  // The paper's presets (assets/scenes), one per figure or table.
  if (s.presets.empty()) s.presets = list_presets();
  if (!s.presets.empty()) {
    s.preset = std::clamp(s.preset, 0, static_cast<int>(s.presets.size()) - 1);
    ImGui::SetNextItemWidth(-80);
    if (ImGui::BeginCombo("##preset", s.presets[static_cast<std::size_t>(s.preset)].name.c_str())) {
      for (std::size_t i = 0; i < s.presets.size(); ++i) {
        if (ImGui::Selectable(s.presets[i].name.c_str(), static_cast<int>(i) == s.preset)) s.preset = static_cast<int>(i);
        if (ImGui::IsItemHovered() && !s.presets[i].description.empty()) ImGui::SetTooltip("%s", s.presets[i].description.c_str());
      }
      ImGui::EndCombo();
    }
    ImGui::SameLine();
    if (ImGui::Button("Load##preset")) {
      try {
        const Preset& p = s.presets[static_cast<std::size_t>(s.preset)];
        c.sim.push(LoadScene{load_scene_file(p.path).scene});
        note(s, "loaded preset " + p.name, false);
      } catch (const std::exception& e) {
        note(s, e.what(), true);
      }
    }
  }
  ImGui::SetNextItemWidth(-110);
  ImGui::InputText("##path", &s.scene_path);
  ImGui::SameLine();
  if (ImGui::Button("Load")) {
    try {
      c.sim.push(LoadScene{load_scene_file(s.scene_path).scene});
      note(s, "loaded " + s.scene_path, false);
    } catch (const std::exception& e) {
      note(s, e.what(), true);
    }
  }
  ImGui::SameLine();
  if (ImGui::Button("Save")) {
    try {
      save_scene(scene, s.scene_path);  // the run's scene, with the live vibration values
      note(s, "saved " + s.scene_path, false);
    } catch (const std::exception& e) {
      note(s, e.what(), true);
    }
  }

  // Edits rebuild the run (a reset), so numbers apply when the field is left, not per key.
  if (ImGui::Combo("mesh", &s.mesh_kind, kMeshNames, IM_ARRAYSIZE(kMeshNames)))
    c.sim.push(SetMeshKind{kMeshKinds[s.mesh_kind]});
  // The paper's size study (diameters as fractions of the aperture w) and Table 1's pair.
  const double w_mm = scene.mesh.aperture_m * 1e3;
  struct Pair { const char* name; double small_mm, large_mm; };
  const Pair pairs[] = {{"Table 1: 7.0 / 10.5 mm", 7.0, 10.5},
                        {"0.7w / 1.1w", 0.7 * w_mm, 1.1 * w_mm},
                        {"0.9w / 1.1w", 0.9 * w_mm, 1.1 * w_mm},
                        {"0.7w / 1.3w", 0.7 * w_mm, 1.3 * w_mm},
                        {"0.9w / 1.3w", 0.9 * w_mm, 1.3 * w_mm}};
  char current[64];
  std::snprintf(current, sizeof current, "%.2f / %.2f mm", s.small_mm, s.large_mm);
  if (ImGui::BeginCombo("size pair", current)) {
    for (const Pair& p : pairs) {
      char label[96];
      std::snprintf(label, sizeof label, "%s  (%.2f / %.2f mm)", p.name, p.small_mm, p.large_mm);
      if (ImGui::Selectable(label)) {
        s.small_mm = static_cast<float>(p.small_mm);
        s.large_mm = static_cast<float>(p.large_mm);
        c.sim.push(SetSizePair{p.small_mm * 1e-3, p.large_mm * 1e-3});
      }
    }
    ImGui::EndCombo();
  }
  ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x * 0.3f);
  ImGui::InputFloat("##small", &s.small_mm, 0, 0, "%.2f");
  const bool small_done = ImGui::IsItemDeactivatedAfterEdit();
  ImGui::SameLine();
  ImGui::InputFloat("small / large (mm)", &s.large_mm, 0, 0, "%.2f");
  if (small_done || ImGui::IsItemDeactivatedAfterEdit()) c.sim.push(SetSizePair{s.small_mm * 1e-3, s.large_mm * 1e-3});
  ImGui::InputInt("##nsmall", &s.small_count, 0);
  const bool counts_small_done = ImGui::IsItemDeactivatedAfterEdit();
  ImGui::SameLine();
  ImGui::InputInt("small / large count", &s.large_count, 0);
  if (counts_small_done || ImGui::IsItemDeactivatedAfterEdit()) c.sim.push(SetCounts{s.small_count, s.large_count});
  ImGui::PopItemWidth();
  if (ImGui::Combo("arrangement", &s.arrangement, kArrangementNames, IM_ARRAYSIZE(kArrangementNames)))
    c.sim.push(SetArrangement{kArrangements[s.arrangement]});
  ImGui::InputInt("##seed", &s.seed, 0);
  bool new_seed = ImGui::IsItemDeactivatedAfterEdit();
  ImGui::SameLine();
  if (ImGui::Button("next seed")) {
    ++s.seed;
    new_seed = true;
  }
  ImGui::SameLine();
  ImGui::TextUnformatted("seed");
  if (new_seed) c.sim.push(SetSeed{static_cast<std::uint64_t>(std::max(s.seed, 0))});
  if (!scene.particle.empty()) ImGui::TextDisabled("explicit particles: the counts do not apply");
}

void vibration_section(PanelState& s, PanelContext& c) {
  if (!ImGui::CollapsingHeader("Vibration and time step", ImGuiTreeNodeFlags_DefaultOpen)) return;
  // Live: each change goes to the running simulation, phase-continuous (core/sim/vibration.hpp).
  bool changed = ImGui::SliderFloat("frequency (Hz)", &s.frequency_hz, 5, 60, "%.1f");
  changed |= ImGui::SliderFloat("amplitude (mm)", &s.amplitude_mm, 0.1f, 5, "%.2f");
  if (changed) c.sim.push(SetVibration{s.frequency_hz, s.amplitude_mm * 1e-3});
  const double gamma = std::pow(2 * M_PI * s.frequency_hz, 2) * s.amplitude_mm * 1e-3 / 9.81;
  ImGui::TextDisabled("peak acceleration %.2f g", gamma);

  const TimeStepReport& ts = c.frame.status.time_step;
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.35f);
  ImGui::InputFloat("dt (us)", &s.dt_us, 0, 0, "%.3g");
  if (ImGui::IsItemDeactivatedAfterEdit()) c.sim.push(SetTimeStep{s.dt_us * 1e-6, false});
  ImGui::SameLine();
  if (ImGui::Checkbox("auto", &s.dt_auto)) c.sim.push(SetTimeStep{s.dt_us * 1e-6, s.dt_auto});
  help_marker("Changing dt rebuilds the run. 'auto' takes a safe fraction of the critical step.");
  if (ts.critical_s > 0) {
    const bool unsafe = ts.dt_s > ts.critical_s;
    ImGui::TextColored(unsafe ? ImVec4(0.8f, 0.1f, 0.1f, 1) : ImGui::GetStyleColorVec4(ImGuiCol_Text),
                       "dt %.3g us, critical %.3g us (%.0f%%)", ts.dt_s * 1e6, ts.critical_s * 1e6,
                       100 * ts.dt_s / ts.critical_s);
    ImGui::TextDisabled("Rayleigh %.3g us, Hertz contact %.3g us", ts.rayleigh_s * 1e6, ts.hertz_contact_s * 1e6);
  }
}

void view_section(PanelState& s, PanelContext& c) {
  (void)s;
  if (!ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen)) return;
  int mode = static_cast<int>(c.view.mode);
  ImGui::RadioButton("orbit", &mode, 0);
  ImGui::SameLine();
  ImGui::RadioButton("top: blocking map", &mode, 1);
  ImGui::SameLine();
  ImGui::RadioButton("side", &mode, 2);
  c.view.mode = static_cast<ViewMode>(mode);
  int colour = index_of(kColours, c.view.colour_by);
  if (ImGui::Combo("colour by", &colour, kColourNames, IM_ARRAYSIZE(kColourNames))) c.view.colour_by = kColours[colour];
  ImGui::Checkbox("column wall", &c.view.show_column);
  ImGui::SameLine();
  int samples = c.view.samples;
  ImGui::SetNextItemWidth(60);
  if (ImGui::Combo("MSAA", &samples, "0\0001\0002\0003\0004\0\0")) c.view.samples = samples;
  if (ImGui::Button("Reset camera")) c.view.orbit.reset();
  ImGui::SameLine();
  if (ImGui::Button("Clear previous runs")) c.history.clear_previous();
  ImGui::TextDisabled("left drag: orbit, right drag: pan, wheel: zoom");
}

}  // namespace

void sync_panel_state(PanelState& s, const SimFrame& frame) {
  if (frame.sequence == 0 || frame.status.run_id == s.synced_run_id) return;
  s.synced_run_id = frame.status.run_id;
  const Scene& scene = frame.status.scene;
  s.mesh_kind = index_of(kMeshKinds, scene.mesh.kind);
  s.arrangement = index_of(kArrangements, scene.particles.arrangement);
  s.small_mm = static_cast<float>(scene.particles.small_diameter_m * 1e3);
  s.large_mm = static_cast<float>(scene.particles.large_diameter_m * 1e3);
  s.small_count = scene.particles.small_count;
  s.large_count = scene.particles.large_count;
  s.seed = static_cast<int>(scene.particles.seed);
  s.dt_us = static_cast<float>(frame.status.time_step.dt_s * 1e6);
  s.dt_auto = scene.time.dt_auto;
  s.frequency_hz = static_cast<float>(scene.vibration.frequency_hz);
  s.amplitude_mm = static_cast<float>(scene.vibration.amplitude_m * 1e3);
  s.speed_limit = static_cast<float>(frame.status.max_real_time_factor);
}

void draw_controls_panel(PanelState& s, PanelContext& c) {
  place(c.layout.controls);
  ImGui::Begin("sievelab", nullptr, kFixedWindow);
  ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x * 0.55f);
  scene_section(s, c);
  vibration_section(s, c);
  view_section(s, c);
  ImGui::PopItemWidth();
  if (!s.message.empty()) {
    ImGui::Separator();
    ImGui::PushTextWrapPos(0);
    if (s.message_is_error) ImGui::TextColored(ImVec4(0.8f, 0.1f, 0.1f, 1), "%s", s.message.c_str());
    else ImGui::TextDisabled("%s", s.message.c_str());
    ImGui::PopTextWrapPos();
  }
  for (const std::string& w : c.frame.status.warnings) {
    ImGui::PushTextWrapPos(0);
    ImGui::TextColored(ImVec4(0.7f, 0.45f, 0.0f, 1), "warning: %s", w.c_str());
    ImGui::PopTextWrapPos();
  }
  ImGui::End();
}

void draw_toolbar(PanelState& s, PanelContext& c) {
  place(c.layout.toolbar);
  ImGui::Begin("Run", nullptr, kFixedWindow | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar);
  const SimStatus& st = c.frame.status;
  const bool paused = c.sim.paused();
  if (ImGui::Button(paused ? "Play" : "Pause")) c.sim.set_paused(!paused);
  ImGui::SameLine();
  if (ImGui::Button("Step")) {
    c.sim.set_paused(true);
    c.sim.push(StepOnce{1});
  }
  ImGui::SameLine();
  if (ImGui::Button("Reset")) c.sim.push(Reset{});
  ImGui::SameLine();
  ImGui::SetNextItemWidth(70);
  ImGui::InputFloat("##runto", &s.run_to_s, 0, 0, "%.3g");
  ImGui::SameLine();
  if (ImGui::Button("Run to t (s)")) c.sim.push(RunTo{s.run_to_s});
  ImGui::SameLine();
  ImGui::SetNextItemWidth(70);
  ImGui::InputFloat("max real-time factor", &s.speed_limit, 0, 0, "%.3g");
  if (ImGui::IsItemDeactivatedAfterEdit()) c.sim.push(SetSpeedLimit{std::max(0.0f, s.speed_limit)});
  help_marker("Speed limit: at most this many simulated seconds per wall second (0: none).");
  ImGui::SameLine();
  if (ImGui::Button("Screenshot")) s.screenshot_requested = true;

  const Snapshot& snap = c.frame.snapshot;
  const double run_rtf = st.run_wall_s > 0 ? st.run_sim_s / st.run_wall_s : 0;
  ImGui::Text("%-8s t = %.4f s   %.0f steps/s   real-time factor %.3g (run %.3g)   particles %d   blocked %d   "
              "run %llu   UI %.0f fps",
              to_string(st.phase), snap.t_s, st.steps_per_second, st.real_time_factor, run_rtf,
              static_cast<int>(snap.x_m.size()), snap.latest.blocked_apertures,
              static_cast<unsigned long long>(st.run_id), c.ui_frames_per_s);
  if (st.phase == RunPhase::settling) {  // its end is not known ahead: the worst case, and the fastest particle
    ImGui::TextUnformatted(settle_progress_text(st.settle, st.settle_wall_s).c_str());
    ImGui::SameLine();
    if (ImGui::Button("Cancel settling")) c.sim.cancel_settling();
  }
  if (!st.error.empty()) {
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(0.8f, 0.1f, 0.1f, 1), "%s", st.error.c_str());
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", st.error.c_str());
  }
  ImGui::End();
}

void draw_plot_panels(PanelContext& c) {
  const std::vector<RunCurve> runs = c.history.curves();
  const struct {
    const PixelRect& rect;
    PlotSpec spec;
    const char* id;
  } plots[] = {{c.layout.residue_plot, residue_time_plot(runs), "##residue"},
               {c.layout.blocking_plot, blocking_time_plot(runs), "##blocking"}};
  PlotStyle style;
  if (c.fonts.regular) style.font_px = c.fonts.regular->FontSize;
  if (c.fonts.title) style.title_font_px = c.fonts.title->FontSize;
  for (const auto& p : plots) {
    place(p.rect);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0);
    ImGui::Begin(p.id, nullptr, kFixedWindow | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar);
    const PlotPrimitives primitives = layout_plot(p.spec, p.rect.width(), p.rect.height(), style, imgui_text_width(c.fonts));
    draw_plot(*ImGui::GetWindowDrawList(), ImVec2(p.rect.x0, p.rect.y0), primitives, c.fonts);
    ImGui::End();
    ImGui::PopStyleVar(2);
  }
}

}  // namespace sievelab
