// The ImGui back end of the plots: draws the shared layout's primitives (render/plot_layout.hpp)
// with an ImDrawList, so that the window's live plots and the PNG plots of `sievelab` are the
// same picture.
#pragma once
#include <imgui.h>

#include "render/plot_layout.hpp"

namespace sievelab {

struct PlotFonts {
  ImFont* regular = nullptr;  // baked at PlotStyle::font_px
  ImFont* title = nullptr;    // baked at PlotStyle::title_font_px (may be the regular one)
};

// Text widths of these fonts, for layout_plot.
TextWidth imgui_text_width(const PlotFonts& fonts);

// Draws the primitives with their top-left corner at `origin` (screen pixels), clipped to the
// plot's own rectangle.
void draw_plot(ImDrawList& list, ImVec2 origin, const PlotPrimitives& plot, const PlotFonts& fonts);

}  // namespace sievelab
