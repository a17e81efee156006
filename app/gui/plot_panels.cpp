// The window's two live plots, R(t) and B(t): the shared plot layout (render/plot_layout.hpp)
// drawn with ImGui, the x axis fitted to the run, the legend under the plot (off the data) and
// the run's live changes of F and A marked.
#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>

#include <imgui.h>

#include "app/gui/panels.hpp"
#include "render/plot_presets.hpp"

namespace sievelab {
namespace {

// The x axis ends where the newest curve ends (at least 10 ms, so that t = 0 alone has a range).
void fit_time_axis(PlotSpec& spec) {
  double t_end_s = 0.01;
  for (const PlotSeries& series : spec.series)
    for (double x : series.xs)
      if (std::isfinite(x)) t_end_s = std::max(t_end_s, x);
  spec.x = {false, 0.0, t_end_s};
}

struct LegendRow {
  std::string text;
  PlotColour colour;
};

// The legend under the plot, off the data: previous runs as one grey entry, then the run in
// progress, one entry per segment between its live changes (the newest three) and the series
// the plot preset keeps in its legend (the blocking plot's key to its thin and faint lines).
std::vector<LegendRow> legend_rows(const PlotSpec& spec) {
  std::vector<LegendRow> rows;
  bool previous = false;
  for (const PlotSeries& s : spec.series) previous |= s.previous;
  std::vector<LegendRow> current;
  for (const PlotSeries& s : spec.series)
    if (!s.previous && s.in_legend) current.push_back({s.name, s.colour});
  const std::size_t first = current.size() > 3 ? current.size() - 3 : 0;
  if (previous) rows.push_back({"previous runs", PlotStyle{}.previous});
  rows.insert(rows.end(), current.begin() + static_cast<std::ptrdiff_t>(first), current.end());
  return rows;
}

// The label, shortened at its last ", " parts until it fits (the seed goes first, then the
// diameters): a legend line is never cut mid-word.
std::string fitted(std::string text, const ImFont* font, float width_px) {
  while (font->CalcTextSizeA(font->FontSize, FLT_MAX, 0, text.c_str()).x > width_px) {
    const std::size_t cut = text.rfind(", ");
    if (cut == std::string::npos) break;
    text.erase(cut);
  }
  return text;
}

void draw_legend(ImDrawList& list, const std::vector<LegendRow>& rows, ImVec2 origin, float width, float row_px,
                 const PlotFonts& fonts) {
  ImFont* font = fonts.regular ? fonts.regular : ImGui::GetFont();
  const float size = font->FontSize;
  list.AddRectFilled(origin, ImVec2(origin.x + width, origin.y + row_px * static_cast<float>(rows.size()) + 4),
                     IM_COL32(255, 255, 255, 255));
  list.PushClipRect(origin, ImVec2(origin.x + width - 6, origin.y + row_px * static_cast<float>(rows.size()) + 4), true);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const float y = origin.y + 2 + row_px * static_cast<float>(k);
    const ImU32 colour = ImGui::ColorConvertFloat4ToU32(ImVec4(rows[k].colour.r, rows[k].colour.g, rows[k].colour.b, 1));
    list.AddLine(ImVec2(origin.x + 14, y + row_px / 2), ImVec2(origin.x + 40, y + row_px / 2), colour, 3);
    const std::string text = fitted(rows[k].text, font, width - 46 - 10);
    list.AddText(font, size, ImVec2(origin.x + 46, y + (row_px - size) / 2), IM_COL32(26, 26, 30, 255), text.c_str());
  }
  list.PopClipRect();
}

// A live change of F or A: a vertical line at its time and the new values at the top of the
// plot area beside it (to its left near the right end), on a translucent ground.
void draw_change_marks(ImDrawList& list, ImVec2 origin, const PlotPrimitives& plot, const std::vector<ChangeMark>& marks,
                       const PlotFonts& fonts) {
  ImFont* font = fonts.regular ? fonts.regular : ImGui::GetFont();
  const PlotArea& a = plot.area;
  const ImU32 ink = IM_COL32(40, 40, 48, 255);
  for (std::size_t k = 0; k < marks.size(); ++k) {
    const float x = origin.x + a.x_to_px(marks[k].t_s);
    if (!(x >= origin.x + a.left && x <= origin.x + a.right)) continue;
    list.AddLine(ImVec2(x, origin.y + a.top), ImVec2(x, origin.y + a.bottom), ink, 1.5f);
    char text[64];
    std::snprintf(text, sizeof text, "F = %.3g Hz, A = %.3g mm", marks[k].frequency_hz, marks[k].amplitude_m * 1e3);
    const float w = font->CalcTextSizeA(font->FontSize, FLT_MAX, 0, text).x;
    const float tx = x + 4 + w < origin.x + a.right ? x + 4 : std::max(origin.x + a.left + 2, x - 4 - w);
    const float ty = origin.y + a.top + 3 + (font->FontSize + 3) * static_cast<float>(k % 2);
    list.AddRectFilled(ImVec2(tx - 2, ty), ImVec2(tx + w + 2, ty + font->FontSize + 1), IM_COL32(255, 255, 255, 170));
    list.AddText(font, font->FontSize, ImVec2(tx, ty), ink, text);
  }
}

}  // namespace

void draw_plot_panels(PanelContext& c) {
  if (!c.window.visible.plots) return;
  const std::vector<RunCurve> runs = c.history.curves();
  struct Plot {
    const PixelRect& rect;
    PlotSpec spec;
    const char* id;
  } plots[] = {{c.layout.residue_plot, residue_time_plot(runs), "##residue"},
               {c.layout.blocking_plot, blocking_time_plot(runs), "##blocking"}};
  PlotStyle style;
  if (c.fonts.regular) style.font_px = c.fonts.regular->FontSize;
  if (c.fonts.title) style.title_font_px = c.fonts.title->FontSize;
  for (Plot& p : plots) {
    fit_time_axis(p.spec);
    const std::vector<LegendRow> rows = legend_rows(p.spec);
    p.spec.legend = false;
    const float row_px = style.font_px + 5;
    const float legend_px = row_px * static_cast<float>(rows.size()) + 6;
    ImGui::SetNextWindowPos(ImVec2(p.rect.x0, p.rect.y0), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(p.rect.width(), p.rect.height()), ImGuiCond_Always);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0);
    ImGui::Begin(p.id, nullptr, kDockedPanel | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar);
    const float plot_h = std::max(60.0f, p.rect.height() - legend_px);
    const PlotPrimitives primitives = layout_plot(p.spec, p.rect.width(), plot_h, style, imgui_text_width(c.fonts));
    ImDrawList& list = *ImGui::GetWindowDrawList();
    const ImVec2 origin(p.rect.x0, p.rect.y0);
    draw_plot(list, origin, primitives, c.fonts);
    draw_change_marks(list, origin, primitives, c.history.marks(), c.fonts);
    draw_legend(list, rows, ImVec2(p.rect.x0, p.rect.y0 + plot_h), p.rect.width(), row_px, c.fonts);
    ImGui::End();
    ImGui::PopStyleVar(2);
  }
}

}  // namespace sievelab
