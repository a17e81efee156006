#include <cstdio>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include "app/gui/gui_keys.hpp"
#include "app/gui/gui_session.hpp"
#include "app/scene/scene_file.hpp"

namespace sievelab {
namespace {

GuiSession& session_of(GLFWwindow* window) { return *static_cast<GuiSession*>(glfwGetWindowUserPointer(window)); }

void on_key(GLFWwindow* window, int key, int /*scancode*/, int action, int mods) {
  if (action == GLFW_PRESS || action == GLFW_REPEAT) session_of(window).pending_keys.push_back({key, mods});
}

void cycle_colour(ColourBy& c) {
  c = c == ColourBy::size_class ? ColourBy::speed : c == ColourBy::speed ? ColourBy::height : ColourBy::size_class;
}

void apply(GuiSession& g, KeyAction action) {
  WindowState& w = g.ui;
  SimulationThread& sim = g.sim;
  switch (action) {
    case KeyAction::play_pause: sim.set_paused(!sim.paused()); w.replaying = false; break;
    case KeyAction::step_once: sim.set_paused(true); sim.push(StepOnce{1}); w.replaying = false; break;
    case KeyAction::step_period:
      sim.set_paused(true);
      sim.push(StepOnce{steps_per_period(sim.latest().status)});
      w.replaying = false;
      break;
    case KeyAction::reset: sim.push(Reset{}); w.replaying = false; break;
    case KeyAction::help: w.show_help = !w.show_help; break;
    case KeyAction::info: w.show_info = !w.show_info; break;
    case KeyAction::screenshot: w.screenshot_requested = true; break;
    case KeyAction::record: w.record_toggle_requested = true; break;
    case KeyAction::toggle_controls: w.visible.controls = !w.visible.controls; break;
    case KeyAction::toggle_plots: w.visible.plots = !w.visible.plots; break;
    case KeyAction::view_orbit: g.view.mode = ViewMode::orbit; break;
    case KeyAction::view_top: g.view.mode = ViewMode::top; break;
    case KeyAction::view_side: g.view.mode = ViewMode::side; break;
    case KeyAction::cycle_colour: cycle_colour(g.view.colour_by); break;
    case KeyAction::highlight_plugs: g.view.highlight_plugging = !g.view.highlight_plugging; break;
    case KeyAction::hide_particles: g.view.show_particles = !g.view.show_particles; break;
    case KeyAction::replay_back: replay_step(w, g.ring, sim, -1); break;
    case KeyAction::replay_forward: replay_step(w, g.ring, sim, +1); break;
    case KeyAction::replay_live: w.replaying = false; break;
    case KeyAction::reset_camera: g.view.orbit.reset(); break;
    case KeyAction::escape: w.show_help = false; w.replaying = false; break;
  }
}

void load_requested(GuiSession& g, const std::string& path) {
  try {
    g.sim.push(LoadScene{load_scene_file(path).scene});
    g.recent.add(path);
    g.panels.scene_path = path;
    g.panels.message = "loaded " + path;
    g.panels.message_is_error = false;
    std::printf("sievelab-gui: loaded %s\n", path.c_str());
  } catch (const std::exception& e) {
    ++g.load_failures;
    g.panels.message = e.what();
    g.panels.message_is_error = true;
    std::fprintf(stderr, "sievelab-gui: %s\n", e.what());
  }
  std::fflush(stdout);
}

}  // namespace

void deliver_drop(GLFWwindow* window, int count, const char** paths) {
  GuiSession& g = session_of(window);
  for (int i = 0; i < count; ++i) g.ui.load_requests.emplace_back(paths[i]);
}

void install_input_callbacks(GuiSession& session) {
  glfwSetWindowUserPointer(session.window, &session);
  glfwSetKeyCallback(session.window, on_key);
  glfwSetDropCallback(session.window, deliver_drop);
}

void handle_pending_input(GuiSession& g) {
  // Keys typed into a text field are the field's (ImGui's flag of the previous frame).
  const bool typing = ImGui::GetIO().WantTextInput;
  for (const auto& [key, mods] : g.pending_keys) {
    if (const auto action = action_for(key, mods); action && !typing) apply(g, *action);
  }
  g.pending_keys.clear();
  std::vector<std::string> loads;
  loads.swap(g.ui.load_requests);
  for (const std::string& path : loads) load_requested(g, path);
}

}  // namespace sievelab
