#include "app/gui/gui_keys.hpp"

#include <algorithm>
#include <cctype>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace sievelab {

const std::vector<KeyBinding>& key_bindings() {
  static const std::vector<KeyBinding> table = {
      {GLFW_KEY_SPACE, 0, KeyAction::play_pause, "Space", "play / pause"},
      {GLFW_KEY_RIGHT, 0, KeyAction::step_once, "Right", "one time step (pauses)"},
      {GLFW_KEY_RIGHT, GLFW_MOD_SHIFT, KeyAction::step_period, "Shift+Right", "one vibration period 1/F (pauses)"},
      {GLFW_KEY_BACKSPACE, 0, KeyAction::reset, "Backspace", "reset: the same scene from t = 0"},
      {GLFW_KEY_F1, 0, KeyAction::help, "F1", "this help"},
      {GLFW_KEY_F2, 0, KeyAction::info, "F2", "info overlay: rates, energy, dt, timing"},
      {GLFW_KEY_S, GLFW_MOD_CONTROL, KeyAction::screenshot, "Ctrl+S", "screenshot sievelab-gui-NNNN.png (never overwrites)"},
      {GLFW_KEY_R, GLFW_MOD_CONTROL, KeyAction::record, "Ctrl+R", "start / stop recording (MP4 with ffmpeg, else PNGs)"},
      {GLFW_KEY_TAB, 0, KeyAction::toggle_controls, "Tab", "hide / show the control column"},
      {GLFW_KEY_TAB, GLFW_MOD_SHIFT, KeyAction::toggle_plots, "Shift+Tab", "hide / show the plots"},
      {GLFW_KEY_1, 0, KeyAction::view_orbit, "1", "oblique view (mouse orbit)"},
      {GLFW_KEY_2, 0, KeyAction::view_top, "2", "top view: the blocking map"},
      {GLFW_KEY_3, 0, KeyAction::view_side, "3", "side view (cut through the column)"},
      {GLFW_KEY_C, 0, KeyAction::cycle_colour, "C", "colour by size class / speed / height"},
      {GLFW_KEY_P, 0, KeyAction::highlight_plugs, "P", "highlight the particles plugging apertures"},
      {GLFW_KEY_H, 0, KeyAction::hide_particles, "H", "hide / show the particles (bare blocking map)"},
      {GLFW_KEY_LEFT, 0, KeyAction::replay_back, "Left", "replay: one recorded snapshot back (pauses)"},
      {GLFW_KEY_LEFT, GLFW_MOD_SHIFT, KeyAction::replay_forward, "Shift+Left", "replay: one snapshot forward"},
      {GLFW_KEY_END, 0, KeyAction::replay_live, "End", "leave the replay: back to the live bed"},
      {GLFW_KEY_HOME, 0, KeyAction::reset_camera, "Home", "reset the camera"},
      {GLFW_KEY_ESCAPE, 0, KeyAction::escape, "Esc", "close this help, leave the replay"},
  };
  return table;
}

const std::vector<MouseBinding>& mouse_bindings() {
  static const std::vector<MouseBinding> table = {
      {"left drag", "orbit the camera (3D view)"},
      {"right or middle drag", "pan"},
      {"wheel", "zoom"},
      {"drop a .toml file", "load that scene (it joins the recent files)"},
      {"drag the replay bar", "scrub through the recent snapshots"},
  };
  return table;
}

std::optional<KeyAction> action_for(int key, int mods) {
  mods &= GLFW_MOD_SHIFT | GLFW_MOD_CONTROL | GLFW_MOD_ALT | GLFW_MOD_SUPER;
  for (const KeyBinding& b : key_bindings())
    if (b.key == key && b.mods == mods) return b.action;
  return std::nullopt;
}

bool parse_key_chord(std::string_view text, int& key, int& mods) {
  std::string t(text);
  std::transform(t.begin(), t.end(), t.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  mods = 0;
  for (;;) {
    if (t.rfind("shift+", 0) == 0) mods |= GLFW_MOD_SHIFT, t.erase(0, 6);
    else if (t.rfind("ctrl+", 0) == 0) mods |= GLFW_MOD_CONTROL, t.erase(0, 5);
    else break;
  }
  static const struct { const char* name; int key; } named[] = {
      {"space", GLFW_KEY_SPACE}, {"right", GLFW_KEY_RIGHT}, {"left", GLFW_KEY_LEFT}, {"backspace", GLFW_KEY_BACKSPACE},
      {"tab", GLFW_KEY_TAB}, {"end", GLFW_KEY_END}, {"home", GLFW_KEY_HOME}, {"escape", GLFW_KEY_ESCAPE}};
  for (const auto& n : named)
    if (t == n.name) return key = n.key, true;
  if (t.size() >= 2 && t[0] == 'f' && std::all_of(t.begin() + 1, t.end(), ::isdigit)) {
    const int k = std::stoi(t.substr(1));
    if (k < 1 || k > 12) return false;
    key = GLFW_KEY_F1 + k - 1;
    return true;
  }
  if (t.size() == 1 && std::isalnum(static_cast<unsigned char>(t[0]))) {
    key = std::isdigit(static_cast<unsigned char>(t[0])) ? GLFW_KEY_0 + (t[0] - '0') : GLFW_KEY_A + (t[0] - 'a');
    return true;
  }
  return false;
}

}  // namespace sievelab
