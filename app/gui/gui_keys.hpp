// The window's keyboard and mouse: one table, read by the key handler, the F1 help overlay
// and the scripted mode's --press, so that what the help says is what the keys do.
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sievelab {

enum class KeyAction {
  play_pause, step_once, step_period, reset, help, screenshot, record, info, toggle_controls, toggle_plots,
  view_orbit, view_top, view_side, cycle_colour, highlight_plugs, hide_particles, replay_back, replay_forward,
  replay_live, reset_camera, escape,
};

struct KeyBinding {
  int key = 0;   // GLFW_KEY_*
  int mods = 0;  // GLFW_MOD_SHIFT / GLFW_MOD_CONTROL, exactly
  KeyAction action{};
  const char* keys;  // as the help shows it: "Shift+Right"
  const char* what;
};

const std::vector<KeyBinding>& key_bindings();
// What the mouse does in the 3D view: {"left drag", "orbit the camera"}, ...
struct MouseBinding {
  const char* gesture;
  const char* what;
};
const std::vector<MouseBinding>& mouse_bindings();

// The action of a key with exactly these modifiers (Caps/Num Lock ignored).
std::optional<KeyAction> action_for(int key, int mods);

// "F1", "space", "right", "shift+right", "ctrl+s", "backspace", "tab", "1" ...: a key and its
// modifiers, as the scripted mode's --press takes them. False for an unknown name.
bool parse_key_chord(std::string_view text, int& key, int& mods);

}  // namespace sievelab
