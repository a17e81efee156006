// Where the window's parts lie, in pixels from the top-left of the framebuffer: a pure
// function of the window size, shared by the window and its screenshot test (which checks
// that each region shows what it should).
#pragma once
#include <array>
#include <cstdint>

namespace sievelab {

// The panels' background (ImGui's light style WindowBg, set explicitly so that the screenshot
// test can look for it), sRGB 8-bit.
inline constexpr std::array<std::uint8_t, 3> kPanelBackgroundRgb{240, 240, 240};

struct PixelRect {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  float width() const { return x1 - x0; }
  float height() const { return y1 - y0; }
};

struct WindowLayout {
  PixelRect controls;       // left column: scene, vibration, time step, view
  PixelRect view3d;         // the bed, drawn by the shared renderer
  PixelRect toolbar;        // run controls and statistics, under the 3D view
  PixelRect residue_plot;   // R(t), previous runs grey
  PixelRect blocking_plot;  // B(t), previous runs grey
};

// The panels the user has hidden (Tab: the control column, Shift+Tab: the plots).
struct PanelVisibility {
  bool controls = true;
  bool plots = true;
};

// Column of controls 28% of the width (320-440 px); on the right the 3D view over a 64 px
// toolbar over the two plots side by side (the plots take 44% of the height below the bar).
// A hidden panel's rectangle is empty and the 3D view takes its place.
WindowLayout compute_window_layout(int width_px, int height_px, PanelVisibility visible = {});

}  // namespace sievelab
