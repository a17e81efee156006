// Plot layout shared by every plot back end: a PlotSpec (title, axis labels, ranges, named
// series) becomes a list of 2D primitives in pixels (origin top-left, y down): filled
// rectangles, polylines and anchored text. The off-screen GL back end (plot_renderer.hpp)
// and the window (ImDrawList) draw the same list, in order, so both show the same plot.
//
//   PlotSpec spec;  spec.title = "Residue";  spec.x_label = "time t (s)";  ...
//   spec.series.push_back({"run 1", ts, residues, series_colour(0)});
//   PlotPrimitives p = layout_plot(spec, 800, 500, PlotStyle{}, measure_text);
//   for (const PlotItem& item : p.items) std::visit(draw_it, item);
//   p.area.x_to_px(1.0)  // where x = 1 lies on the image
#pragma once
#include <array>
#include <cmath>
#include <functional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace sievelab {

struct PlotColour {
  float r = 0, g = 0, b = 0, a = 1;  // straight (not premultiplied) alpha, [0, 1]
};

struct PlotSeries {
  std::string name;
  std::vector<double> xs, ys;  // same length; non-finite points break the curve
  PlotColour colour;
  bool previous = false;       // an earlier run: drawn thin and behind, one legend entry for all
  bool markers = false;        // one square marker per point, no line (work-precision plots)
  float width_scale = 1;       // line width relative to the style's (a bold trend over a faint raw curve)
  bool in_legend = true;
};

struct AxisRange {
  bool automatic = true;       // from the data, widened to nice tick values
  double min = 0, max = 1;     // used when not automatic
  bool log = false;            // log10 scale, ticks at the decades; values <= 0 are not drawn
};

struct PlotSpec {
  std::string title, x_label, y_label;  // labels carry their units: "time t (s)"
  AxisRange x, y;
  std::vector<PlotSeries> series;
  bool legend = true;
};

struct PlotStyle {
  float font_px = 15, title_font_px = 19;
  float line_width_px = 2.0f, previous_line_width_px = 1.25f, axis_width_px = 1.25f, grid_width_px = 1.0f;
  float margin_px = 14, tick_length_px = 5;
  int target_tick_count = 6;
  PlotColour background{1, 1, 1, 1}, axis{0.15f, 0.15f, 0.18f, 1}, grid{0.88f, 0.89f, 0.91f, 1};
  PlotColour text{0.10f, 0.10f, 0.12f, 1}, previous{0.62f, 0.62f, 0.65f, 1};
  PlotColour legend_fill{1, 1, 1, 0.9f}, legend_frame{0.75f, 0.75f, 0.78f, 1};
};

enum class TextAlign { left, centre, right };   // x is the text's left end, middle, right end
enum class TextBaseline { top, middle, bottom };  // y is the top, middle, bottom of the em box

struct PlotRect {
  float x0, y0, x1, y1;        // corners, x0 < x1, y0 < y1
  PlotColour colour;
  float outline_px = 0;        // 0: filled; > 0: only the outline, this thick
};
struct PlotPolyline {
  std::vector<std::array<float, 2>> points_px;
  PlotColour colour;
  float width_px = 1;
};
struct PlotText {
  std::string text;            // UTF-8
  float x_px, y_px, size_px;   // anchor and em height
  PlotColour colour;
  TextAlign align = TextAlign::left;
  TextBaseline baseline = TextBaseline::top;
};
using PlotItem = std::variant<PlotRect, PlotPolyline, PlotText>;

// Where the data lie: the plot area in pixels and the data range it spans.
struct PlotArea {
  float left = 0, top = 0, right = 1, bottom = 1;
  double x_min = 0, x_max = 1, y_min = 0, y_max = 1;  // of log10(value) on a log axis
  bool x_log = false, y_log = false;
  float x_to_px(double x) const {
    if (x_log) x = x > 0 ? std::log10(x) : NAN;
    return left + static_cast<float>((x - x_min) / (x_max - x_min)) * (right - left);
  }
  float y_to_px(double y) const {
    if (y_log) y = y > 0 ? std::log10(y) : NAN;
    return bottom - static_cast<float>((y - y_min) / (y_max - y_min)) * (bottom - top);
  }
};

struct PlotPrimitives {
  float width_px = 0, height_px = 0;
  PlotColour background;
  std::vector<PlotItem> items;  // draw in this order
  PlotArea area;
};

// Width in pixels of `text` at em height size_px (the back end's font). Without one the
// layout assumes 0.56 em per character.
using TextWidth = std::function<float(std::string_view text, float size_px)>;
float approximate_text_width(std::string_view text, float size_px);

PlotPrimitives layout_plot(const PlotSpec& spec, float width_px, float height_px, const PlotStyle& style = {},
                           const TextWidth& text_width = {});

// "Nice numbers for graph labels" (P. Heckbert, Graphics Gems, 1990): ticks at multiples of
// 1, 2 or 5 x 10^k covering [lo, hi] with about `target` of them.
struct Ticks {
  double first = 0, last = 0, step = 1;  // first and last multiples of step covering [lo, hi]
  int decimals = 0;                      // digits after the point that show the step
};
Ticks nice_ticks(double lo, double hi, int target);
std::string format_tick(double value, int decimals);

}  // namespace sievelab
