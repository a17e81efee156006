#include "app/gui/plot_draw.hpp"

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <variant>
#include <vector>

#include "render/gl_api.hpp"

namespace sievelab {
namespace {

ImU32 to_imgui(const PlotColour& c) { return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, c.a)); }

ImFont* font_for(const PlotFonts& fonts, float size_px) {
  if (fonts.title && fonts.regular && std::abs(size_px - fonts.title->FontSize) < std::abs(size_px - fonts.regular->FontSize))
    return fonts.title;
  return fonts.regular ? fonts.regular : ImGui::GetFont();
}

// A draw-list callback (ImGui's OpenGL back end calls it in its place in the list): fills the
// command's clip rectangle with the colour packed in its user data by a scissored clear, with
// the back end's own conversion of a clip rectangle to the framebuffer's scissor box. The back
// end sets the scissor box again for each of its own commands.
void clear_clip_rect(const ImDrawList*, const ImDrawCmd* cmd) {
  const ImDrawData* data = ImGui::GetDrawData();
  const ImVec2 offset = data->DisplayPos, scale = data->FramebufferScale;
  const float fb_h = data->DisplaySize.y * scale.y;
  const float x0 = (cmd->ClipRect.x - offset.x) * scale.x, y0 = (cmd->ClipRect.y - offset.y) * scale.y;
  const float x1 = (cmd->ClipRect.z - offset.x) * scale.x, y1 = (cmd->ClipRect.w - offset.y) * scale.y;
  if (x1 <= x0 || y1 <= y0) return;
  gl::Scissor(static_cast<int>(x0), static_cast<int>(fb_h - y1), static_cast<int>(x1 - x0), static_cast<int>(y1 - y0));
  const ImVec4 c = ImGui::ColorConvertU32ToFloat4(static_cast<ImU32>(reinterpret_cast<std::uintptr_t>(cmd->UserCallbackData)));
  gl::ClearColor(c.x, c.y, c.z, 1);
  gl::Clear(GL_COLOR_BUFFER_BIT);
}

// The plot's background: an opaque rectangle the size of the plot, filled by a clear instead
// of two triangles. Under a software renderer ImGui's shader samples its font texture for
// every pixel of a fill, and the two plots' backgrounds were half of all the pixels ImGui drew
// in a frame of the default window (450,000 of 944,000). A translucent background is drawn.
void fill_background(ImDrawList& list, ImVec2 origin, ImVec2 end, const PlotColour& colour) {
  if (colour.a < 1) {
    list.AddRectFilled(origin, end, to_imgui(colour));
    return;
  }
  list.AddCallback(clear_clip_rect, reinterpret_cast<void*>(static_cast<std::uintptr_t>(to_imgui(colour))));
}

}  // namespace

TextWidth imgui_text_width(const PlotFonts& fonts) {
  return [fonts](std::string_view text, float size_px) {
    const ImFont* font = font_for(fonts, size_px);
    return font->CalcTextSizeA(size_px, FLT_MAX, 0, text.data(), text.data() + text.size()).x;
  };
}

void draw_plot(ImDrawList& list, ImVec2 origin, const PlotPrimitives& plot, const PlotFonts& fonts) {
  const ImVec2 end(origin.x + plot.width_px, origin.y + plot.height_px);
  list.PushClipRect(origin, end, true);
  fill_background(list, origin, end, plot.background);
  const auto at = [&](float x, float y) { return ImVec2(origin.x + x, origin.y + y); };
  std::vector<ImVec2> points;
  for (const PlotItem& item : plot.items) {
    if (const auto* r = std::get_if<PlotRect>(&item)) {
      if (r->outline_px > 0) list.AddRect(at(r->x0, r->y0), at(r->x1, r->y1), to_imgui(r->colour), 0, 0, r->outline_px);
      else list.AddRectFilled(at(r->x0, r->y0), at(r->x1, r->y1), to_imgui(r->colour));
    } else if (const auto* line = std::get_if<PlotPolyline>(&item)) {
      points.clear();
      for (const auto& p : line->points_px) points.push_back(at(p[0], p[1]));
      // One quad per segment, not one polyline: ImGui's joined polyline folds at the sharp
      // reversals of a sampled curve (B(t) swings within a period), leaving a steep stretch
      // as dots.
      for (std::size_t k = 1; k < points.size(); ++k)
        list.AddLine(points[k - 1], points[k], to_imgui(line->colour), line->width_px);
    } else if (const auto* t = std::get_if<PlotText>(&item)) {
      ImFont* font = font_for(fonts, t->size_px);
      const char* begin = t->text.data();
      const char* stop = begin + t->text.size();
      const ImVec2 size = font->CalcTextSizeA(t->size_px, FLT_MAX, 0, begin, stop);
      float x = t->x_px, y = t->y_px;
      if (t->align == TextAlign::centre) x -= size.x / 2;
      else if (t->align == TextAlign::right) x -= size.x;
      if (t->baseline == TextBaseline::middle) y -= t->size_px / 2;
      else if (t->baseline == TextBaseline::bottom) y -= t->size_px;
      list.AddText(font, t->size_px, at(x, y), to_imgui(t->colour), begin, stop);
    }
  }
  list.PopClipRect();
}

}  // namespace sievelab
