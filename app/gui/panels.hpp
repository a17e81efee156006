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
#include "app/gui/run_history.hpp"
#include "app/gui/sim_thread.hpp"
#include "app/gui/window_layout.hpp"
#include "app/scene/presets.hpp"
#include "render/camera.hpp"
#include "render/colour_map.hpp"

namespace sievelab {

enum class ViewMode { orbit, top, side };

// How the 3D view is drawn; a change redraws it.
struct ViewSettings {
  ViewMode mode = ViewMode::orbit;
  ColourBy colour_by = ColourBy::size_class;
  bool show_column = true;
  int samples = 4;
  OrbitCamera orbit;
  bool operator==(const ViewSettings&) const = default;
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
  std::string screenshot_path = "sievelab-gui.png";
  std::string message;      // of the last load / save / screenshot
  bool message_is_error = false;
  bool screenshot_requested = false;
};

struct PanelContext {
  SimulationThread& sim;
  const SimFrame& frame;
  RunHistory& history;
  ViewSettings& view;
  PlotFonts fonts;
  WindowLayout layout;
  double ui_frames_per_s = 0;
};

// Copies the run's scene into the edit fields when a new run has started.
void sync_panel_state(PanelState& state, const SimFrame& frame);

void draw_controls_panel(PanelState& state, PanelContext& context);
void draw_toolbar(PanelState& state, PanelContext& context);
void draw_plot_panels(PanelContext& context);

}  // namespace sievelab
