#include "app/gui/panels.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "app/outputs/settle_progress.hpp"
#include "app/scene/scene_file.hpp"
#include "render/plot_presets.hpp"

namespace sievelab {
namespace {

// the replay bar lies over the 3D view: it keeps a background
constexpr ImGuiWindowFlags kOverViewPanel = kDockedPanel & ~ImGuiWindowFlags_NoBackground;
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

// The scene files opened before (newest first): choosing one loads it.
void recent_files_combo(PanelContext& c) {
  const std::vector<std::string>& recent = c.recent.entries();
  if (recent.empty()) return;
  ImGui::SetNextItemWidth(-1);
  if (ImGui::BeginCombo("##recent", "recent files...")) {
    for (const std::string& path : recent)
      if (ImGui::Selectable(path.c_str())) c.window.load_requests.push_back(path);
    ImGui::EndCombo();
  }
}

void scene_section(PanelState& s, PanelContext& c) {
  const Scene& scene = c.frame.status.scene;
  if (!ImGui::CollapsingHeader("Scene", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::TextWrapped("%s", scene.name.c_str());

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
  if (ImGui::Button("Load")) c.window.load_requests.push_back(s.scene_path);
  ImGui::SameLine();
  if (ImGui::Button("Save")) {
    try {
      save_scene(scene, s.scene_path);  // the run's scene, with the live vibration values
      note(s, "saved " + s.scene_path, false);
    } catch (const std::exception& e) {
      note(s, e.what(), true);
    }
  }

  recent_files_combo(c);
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
  // Label above, two fields side by side: fits the narrowest column (320 px).
  ImGui::TextUnformatted("diameters small / large (mm)");
  ImGui::PushItemWidth((ImGui::GetContentRegionAvail().x - ImGui::GetStyle().ItemSpacing.x) / 2);
  ImGui::InputFloat("##small", &s.small_mm, 0, 0, "%.2f");
  const bool small_done = ImGui::IsItemDeactivatedAfterEdit();
  ImGui::SameLine();
  ImGui::InputFloat("##large", &s.large_mm, 0, 0, "%.2f");
  if (small_done || ImGui::IsItemDeactivatedAfterEdit()) c.sim.push(SetSizePair{s.small_mm * 1e-3, s.large_mm * 1e-3});
  ImGui::TextUnformatted("counts small / large");
  ImGui::InputInt("##nsmall", &s.small_count, 0);
  const bool counts_small_done = ImGui::IsItemDeactivatedAfterEdit();
  ImGui::SameLine();
  ImGui::InputInt("##nlarge", &s.large_count, 0);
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
  help_marker("Changing dt rebuilds the run. 'auto' takes the largest round dt at which the scene's own impacts "
              "keep their restitution, duration and tangential rebound (docs/choosing_dt.md).");
  if (ts.critical_s > 0) {
    const bool unsafe = ts.dt_s > ts.critical_s && !ts.dt_auto;  // "auto" is bounded by its own measurement
    ImGui::TextColored(unsafe ? ImVec4(0.8f, 0.1f, 0.1f, 1) : ImGui::GetStyleColorVec4(ImGuiCol_Text),
                       "dt %.3g us, critical %.3g us (%.0f%%)", ts.dt_s * 1e6, ts.critical_s * 1e6,
                       100 * ts.dt_s / ts.critical_s);
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("Rayleigh %.3g us, Hertz contact %.3g us", ts.rayleigh_s * 1e6, ts.hertz_contact_s * 1e6);
    if (ts.dt_auto)
      ImGui::TextWrapped("auto: restitution error %.2g, duration %.2g%%; bound by %s", ts.auto_step.restitution_error,
                         100 * ts.auto_step.duration_error, ts.auto_step.binding.c_str());
    ImGui::PopStyleColor();
  }
}

void view_section(PanelContext& c) {
  if (!ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ViewSettings& v = c.view;
  int mode = static_cast<int>(v.mode);
  ImGui::RadioButton("orbit", &mode, 0);
  ImGui::SameLine();
  ImGui::RadioButton("top (map)", &mode, 1);
  ImGui::SameLine();
  ImGui::RadioButton("side", &mode, 2);
  v.mode = static_cast<ViewMode>(mode);
  int colour = index_of(kColours, v.colour_by);
  if (ImGui::Combo("colour by", &colour, kColourNames, IM_ARRAYSIZE(kColourNames))) v.colour_by = kColours[colour];
  ImGui::Checkbox("particles", &v.show_particles);
  ImGui::SameLine();
  ImGui::Checkbox("small", &v.show_small);
  ImGui::SameLine();
  ImGui::Checkbox("large", &v.show_large);
  ImGui::Checkbox("highlight plugs", &v.highlight_plugging);
  help_marker("The particles that block an aperture now, in the blocked-aperture red (P).");
  ImGui::Checkbox("cut at y (mm)", &v.cut);
  if (v.cut) {
    const float r_mm = static_cast<float>(c.frame.snapshot.column_diameter_m * 500);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(-1);
    ImGui::SliderFloat("##cut", &v.cut_y_mm, -r_mm, r_mm, "%.0f");
  }
  ImGui::Checkbox("column wall", &v.show_column);
  ImGui::SameLine();
  int samples = v.samples;
  ImGui::SetNextItemWidth(60);
  if (ImGui::Combo("MSAA", &samples, "0\0001\0002\0003\0004\0\0")) v.samples = samples;
  if (ImGui::Button("Reset camera")) v.orbit.reset();
  ImGui::SameLine();
  if (ImGui::Button("Clear old runs")) c.history.clear_previous();
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("Left drag: orbit, right drag: pan, wheel: zoom. F1: all keys. Tab hides this column.");
  ImGui::PopStyleColor();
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
  ImGui::Begin("sievelab", nullptr, kDockedPanel);
  ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x * 0.55f);
  scene_section(s, c);
  vibration_section(s, c);
  view_section(c);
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

int steps_per_period(const SimStatus& st) {
  const double f_hz = st.scene.vibration.frequency_hz, dt_s = st.time_step.dt_s;
  if (!(f_hz > 0) || !(dt_s > 0)) return 1;
  return std::max(1, static_cast<int>(std::lround(1 / (f_hz * dt_s))));
}

void replay_step(WindowState& w, const SnapshotRing& ring, SimulationThread& sim, int delta) {
  if (ring.empty()) return;
  if (!w.replaying) {
    w.replaying = true;
    sim.set_paused(true);  // a plug forms in the snapshots kept so far: hold the run still
    w.replay_index = ring.size() - 1;
  }
  const long k = static_cast<long>(w.replay_index) + delta;
  w.replay_index = static_cast<std::size_t>(std::clamp(k, 0L, static_cast<long>(ring.size()) - 1));
}

void scrub_replay(WindowState& w, const SnapshotRing& ring, SimulationThread& sim, std::size_t index) {
  if (ring.empty()) return;
  replay_step(w, ring, sim, 0);
  w.replay_index = std::min(index, ring.size() - 1);
}

void draw_toolbar(PanelState& s, PanelContext& c) {
  place(c.layout.toolbar);
  ImGui::Begin("Run", nullptr, kDockedPanel | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar);
  const SimStatus& st = c.frame.status;
  const bool paused = c.sim.paused();
  if (ImGui::Button(paused ? "Play" : "Pause", ImVec2(56, 0))) {
    c.sim.set_paused(!paused);
    c.window.replaying = false;
  }
  ImGui::SameLine();
  if (ImGui::Button("Step")) {
    c.sim.set_paused(true);
    c.sim.push(StepOnce{1});
  }
  ImGui::SameLine();
  if (ImGui::Button("Period")) {
    c.sim.set_paused(true);
    c.sim.push(StepOnce{steps_per_period(st)});
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("one vibration period 1/F: %d steps (Shift+Right)", steps_per_period(st));
  ImGui::SameLine();
  if (ImGui::Button("Reset")) c.sim.push(Reset{});
  ImGui::SameLine();
  ImGui::SetNextItemWidth(56);
  ImGui::InputFloat("##runto", &s.run_to_s, 0, 0, "%.3g");
  ImGui::SameLine();
  if (ImGui::Button("Run to t (s)")) c.sim.push(RunTo{s.run_to_s});
  ImGui::SameLine();
  if (ImGui::Button("Shot")) c.window.screenshot_requested = true;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("screenshot sievelab-gui-NNNN.png (Ctrl+S)");
  ImGui::SameLine();
  if (ImGui::Button(c.window.recording ? "Stop rec" : "Record")) c.window.record_toggle_requested = true;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("record the window (Ctrl+R): MP4 with ffmpeg, else a PNG folder");

  ImGui::SetNextItemWidth(56);
  ImGui::InputFloat("max real-time factor", &s.speed_limit, 0, 0, "%.3g");
  if (ImGui::IsItemDeactivatedAfterEdit()) c.sim.push(SetSpeedLimit{std::max(0.0f, s.speed_limit)});
  help_marker("Speed limit: at most this many simulated seconds per wall second (0: none).");
  ImGui::SameLine();
  ImGui::Checkbox("info (F2)", &c.window.show_info);
  ImGui::SameLine();
  ImGui::Checkbox("help (F1)", &c.window.show_help);
  if (c.window.recording) {
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(0.8f, 0.1f, 0.1f, 1), "REC");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", c.window.recording_target.c_str());
  }
  if (st.phase == RunPhase::settling) {
    ImGui::SameLine();  // its end is not known ahead: the worst case, and the fastest particle
    ImGui::TextUnformatted(settle_progress_text(st.settle, st.settle_wall_s).c_str());
    ImGui::SameLine();
    if (ImGui::Button("Cancel settling")) c.sim.cancel_settling();
  }
  if (!st.error.empty()) {
    ImGui::SameLine();
    ImGui::PushTextWrapPos(0);
    ImGui::TextColored(ImVec4(0.8f, 0.1f, 0.1f, 1), "error (hover)");
    ImGui::PopTextWrapPos();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", st.error.c_str());
  }
  ImGui::End();
}

void draw_replay_bar(PanelContext& c) {
  const SnapshotRing& ring = c.ring;
  if (ring.size() < 2) return;
  const PixelRect& r = c.layout.view3d;
  const float h = 34;
  ImGui::SetNextWindowPos(ImVec2(r.x0 + 8, r.y1 - h - 6), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(r.width() - 16, h), ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(0.85f);
  ImGui::Begin("##replay", nullptr, kOverViewPanel | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar);
  WindowState& w = c.window;
  if (ImGui::Button(w.replaying ? "Live" : "Replay", ImVec2(56, 0))) {
    if (w.replaying) w.replaying = false;
    else replay_step(w, ring, c.sim, 0);
  }
  ImGui::SameLine();
  int index = static_cast<int>(w.replaying ? std::min(w.replay_index, ring.size() - 1) : ring.size() - 1);
  const double shown_t_s = ring.at(static_cast<std::size_t>(index)).t_s;
  char label[96];
  std::snprintf(label, sizeof label, "t = %.3f s (%.2f s back)", shown_t_s, ring.newest_t_s() - shown_t_s);
  ImGui::SetNextItemWidth(std::max(80.0f, ImGui::GetContentRegionAvail().x - 150));
  if (ImGui::SliderInt("##scrub", &index, 0, static_cast<int>(ring.size()) - 1, label))
    scrub_replay(w, ring, c.sim, static_cast<std::size_t>(index));
  ImGui::SameLine();
  ImGui::TextDisabled("%zu kept, %.1f/%.0f MB", ring.size(), static_cast<double>(ring.bytes()) / (1 << 20),
                      static_cast<double>(ring.budget_bytes()) / (1 << 20));
  ImGui::End();
}

}  // namespace sievelab
