// The window's ImGui panels: the control column (scene, vibration, time step, view), the
// toolbar (run controls and statistics) and the two live plots. They read the newest SimFrame
// only and change the run only through commands (and the pause atomic) of the simulation
// thread.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "app/gui/orbit_camera.hpp"
#include "app/gui/plot_draw.hpp"
#include "app/gui/recent_files.hpp"
#include "app/gui/run_history.hpp"
#include "app/gui/sim_thread.hpp"
#include "app/gui/snapshot_ring.hpp"
#include "app/gui/window_layout.hpp"
#include "app/scene/presets.hpp"
#include "render/camera.hpp"
#include "render/colour_map.hpp"

namespace sievelab {

// The panels docked around the 3D view: fixed in place, and with no background of their own,
// since present() clears the window to their colour (kPanelBackgroundRgb) before ImGui draws;
// under llvmpipe the backgrounds of the side column and the plots cost ~6 ms of every frame.
inline constexpr ImGuiWindowFlags kDockedPanel = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                                 ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                                                 ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoBackground;

enum class ViewMode { orbit, top, side };

// How the 3D view is drawn; a change redraws it.
struct ViewSettings {
  ViewMode mode = ViewMode::orbit;
  ColourBy colour_by = ColourBy::size_class;
  bool show_column = true;
  int samples = 4;
  OrbitCamera orbit;
  // particle filters (render/snapshot_renderer.hpp RenderOptions)
  bool show_particles = true, show_small = true, show_large = true;
  bool cut = false;
  float cut_y_mm = 0;            // with cut: the spheres with y <= this are drawn
  bool highlight_plugging = false;
  bool operator==(const ViewSettings&) const = default;
};

// The window's own switches (not the run's): overlays, hidden panels, requests of this frame,
// the replay position.
struct WindowState {
  bool show_help = false, show_info = true;
  PanelVisibility visible;
  bool screenshot_requested = false;  // the next numbered sievelab-gui-NNNN.png
  bool record_toggle_requested = false;
  bool recording = false;
  std::string recording_target;
  bool replaying = false;
  std::size_t replay_index = 0;       // into the ring, while replaying
  std::vector<std::string> load_requests;  // scene files to load (dropped, recent, typed)
};

// What the panels keep between frames: the edit fields, which follow the run's scene whenever
// a new run starts, and the messages of load/save.
struct PanelState {
  std::uint64_t synced_run_id = 0;
  int mesh_kind = 0, arrangement = 0;
  float small_mm = 7, large_mm = 10.5f;
  int small_count = 0, large_count = 0, seed = 1;
  float dt_us = 10;
  bool dt_auto = false;
  float frequency_hz = 28, amplitude_mm = 1.5f;
  float speed_limit = 0, run_to_s = 0.5f;
  std::vector<Preset> presets;
  int preset = 0;
  std::string scene_path = "scene.toml";
  std::string message;      // of the last load / save / screenshot
  bool message_is_error = false;
};

struct PanelContext {
  SimulationThread& sim;
  const SimFrame& frame;
  RunHistory& history;
  ViewSettings& view;
  WindowState& window;
  const SnapshotRing& ring;
  RecentFiles& recent;
  PlotFonts fonts;
  WindowLayout layout;
  double ui_frames_per_s = 0;
};

// Steps in one vibration period 1/F at the run's dt (Shift+Right), at least 1.
int steps_per_period(const SimStatus& status);
// Moves the replay `delta` kept snapshots on (negative: back), clamped to the ring; a replay
// that is not on yet starts at the newest kept one and pauses the run.
void replay_step(WindowState& window, const SnapshotRing& ring, SimulationThread& sim, int delta);
// What dragging the replay bar's slider to `index` does (the scripted mode does the same).
void scrub_replay(WindowState& window, const SnapshotRing& ring, SimulationThread& sim, std::size_t index);

// Copies the run's scene into the edit fields when a new run has started.
void sync_panel_state(PanelState& state, const SimFrame& frame);

void draw_controls_panel(PanelState& state, PanelContext& context);
void draw_toolbar(PanelState& state, PanelContext& context);
void draw_plot_panels(PanelContext& context);
// The replay bar along the bottom of the 3D view: drag back through the ring.
void draw_replay_bar(PanelContext& context);

}  // namespace sievelab
