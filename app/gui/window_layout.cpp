#include "app/gui/window_layout.hpp"

#include <algorithm>
#include <cmath>

namespace sievelab {

WindowLayout compute_window_layout(int width_px, int height_px, PanelVisibility visible) {
  const float w = static_cast<float>(width_px), h = static_cast<float>(height_px);
  const float left = visible.controls ? std::round(std::clamp(0.28f * w, 320.0f, 440.0f)) : 0.0f;
  const float bar = 64;
  const float view_bottom = visible.plots ? std::round(0.56f * (h - bar)) : h - bar;
  const float plots_top = view_bottom + bar;
  const float split = std::round(left + 0.5f * (w - left));
  WindowLayout l;
  l.controls = {0, 0, left, h};
  l.view3d = {left, 0, w, view_bottom};
  l.toolbar = {left, view_bottom, w, plots_top};
  if (visible.plots) {
    l.residue_plot = {left, plots_top, split, h};
    l.blocking_plot = {split, plots_top, w, h};
  } else {
    l.residue_plot = l.blocking_plot = {left, h, left, h};
  }
  return l;
}

}  // namespace sievelab
