#include "render/plot_layout.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>

namespace sievelab {
namespace {

// Heckbert's nicenum: a 1, 2 or 5 x 10^k near x (rounded) or not below it.
double nice_number(double x, bool round) {
  const double exponent = std::floor(std::log10(x));
  const double fraction = x / std::pow(10.0, exponent);
  double nice;
  if (round) nice = fraction < 1.5 ? 1 : fraction < 3 ? 2 : fraction < 7 ? 5 : 10;
  else nice = fraction <= 1 ? 1 : fraction <= 2 ? 2 : fraction <= 5 ? 5 : 10;
  return nice * std::pow(10.0, exponent);
}

struct Bounds {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  bool log = false;  // bounds of log10(v), positive values only
  void add(double v) {
    if (log) v = v > 0 ? std::log10(v) : NAN;
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
};

// The axis span and its ticks: automatic axes end on ticks, fixed ones where they are told.
struct Axis {
  double min = 0, max = 1;
  std::vector<double> ticks;
  int decimals = 0;
};

// A log axis spans whole decades of the data (or the fixed range, widened to decades) with a
// tick at each decade; axis.min/max and the ticks are log10 values.
Axis make_log_axis(const AxisRange& range, Bounds data) {
  Axis axis;
  double lo = data.lo, hi = data.hi;
  if (!range.automatic && range.min > 0 && range.max > range.min) lo = std::log10(range.min), hi = std::log10(range.max);
  if (!(lo <= hi)) lo = 0, hi = 1;
  axis.min = std::floor(lo + 1e-9);
  axis.max = std::max(std::ceil(hi - 1e-9), axis.min + 1);
  for (double v = axis.min; v <= axis.max + 1e-9; v += 1) axis.ticks.push_back(v);
  return axis;
}

// "0.01", "1", "100" within 1e-3..1e4, else "1e-05"
std::string format_decade(double exponent) {
  char text[32];
  const int k = static_cast<int>(std::lround(exponent));
  if (k >= -3 && k <= 4) std::snprintf(text, sizeof text, "%.*f", std::max(0, -k), std::pow(10.0, k));
  else std::snprintf(text, sizeof text, "1e%d", k);
  return text;
}

Axis make_axis(const AxisRange& range, Bounds data, int target) {
  if (range.log) return make_log_axis(range, data);
  Axis axis;
  double lo = range.min, hi = range.max;
  if (range.automatic) {
    if (!(data.lo <= data.hi)) data = {0, 1};
    lo = data.lo, hi = data.hi;
  }
  if (!(hi > lo)) {  // one value (or a reversed fixed range): open a span around it
    const double pad = lo != 0 ? 0.1 * std::abs(lo) : 0.5;
    lo -= pad, hi = lo + 2 * pad;
  }
  const Ticks t = nice_ticks(lo, hi, target);
  axis.min = range.automatic ? t.first : lo;
  axis.max = range.automatic ? t.last : hi;
  axis.decimals = t.decimals;
  const double tolerance = 1e-9 * t.step;
  for (int k = 0;; ++k) {
    const double v = t.first + k * t.step;
    if (v > axis.max + tolerance) break;
    if (v >= axis.min - tolerance) axis.ticks.push_back(std::abs(v) < tolerance ? 0.0 : v);
  }
  return axis;
}

PlotPolyline segment(float x0, float y0, float x1, float y1, PlotColour colour, float width_px) {
  return {{{x0, y0}, {x1, y1}}, colour, width_px};
}

// Liang-Barsky: the part t in [t0, t1] of a -> b inside the area; false when none is.
bool clip_segment(const PlotArea& area, const std::array<float, 2>& a, const std::array<float, 2>& b, float& t0,
                  float& t1) {
  t0 = 0, t1 = 1;
  const float dx = b[0] - a[0], dy = b[1] - a[1];
  const float p[4] = {-dx, dx, -dy, dy};
  const float q[4] = {a[0] - area.left, area.right - a[0], a[1] - area.top, area.bottom - a[1]};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0) {
      if (q[k] < 0) return false;
      continue;
    }
    const float t = q[k] / p[k];
    if (p[k] < 0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
  }
  return t0 <= t1;
}

// One filled square per point inside the plot area.
void add_markers(std::vector<PlotItem>& items, const PlotArea& area, const PlotSeries& s, PlotColour colour,
                 float size_px) {
  for (std::size_t i = 0; i < std::min(s.xs.size(), s.ys.size()); ++i) {
    const float x = area.x_to_px(s.xs[i]), y = area.y_to_px(s.ys[i]);
    if (!std::isfinite(x + y) || x < area.left || x > area.right || y < area.top || y > area.bottom) continue;
    items.push_back(PlotRect{x - 0.5f * size_px, y - 0.5f * size_px, x + 0.5f * size_px, y + 0.5f * size_px, colour, 0});
  }
}

// A polyline with many points per pixel column, thinned to what the column shows: in each run
// of points that fall in one column, the first, the lowest, the highest and the last, in their
// order. The line then covers the same pixels (each column's span from its lowest to its
// highest point, joined to the next column where it was), and a long live curve (100 samples
// per simulated second: 30,000 points after five minutes) costs the window a few thousand
// segments a frame, not tens of thousands. A polyline with at most four points per column it
// spans is left as it is.
void thin_to_columns(std::vector<std::array<float, 2>>& pts) {
  const auto column = [](const std::array<float, 2>& p) { return std::floor(p[0]); };
  float lo = pts.front()[0], hi = lo;
  for (const auto& p : pts) lo = std::min(lo, p[0]), hi = std::max(hi, p[0]);
  if (static_cast<double>(pts.size()) <= 4.0 * (std::floor(hi) - std::floor(lo) + 1)) return;
  std::vector<std::array<float, 2>> out;
  out.reserve(static_cast<std::size_t>(4 * (hi - lo + 2)));
  for (std::size_t i = 0; i < pts.size();) {
    std::size_t j = i, low = i, high = i;
    while (j < pts.size() && column(pts[j]) == column(pts[i])) {
      if (pts[j][1] < pts[low][1]) low = j;
      if (pts[j][1] > pts[high][1]) high = j;
      ++j;
    }
    std::size_t keep[4] = {i, std::min(low, high), std::max(low, high), j - 1};
    for (int k = 0; k < 4; ++k)
      if (k == 0 || keep[k] != keep[k - 1]) out.push_back(pts[keep[k]]);
    i = j;
  }
  pts = std::move(out);
}

// The series as polylines clipped to the plot area, broken at non-finite points, and thinned
// to the pixel columns (thin_to_columns).
void add_curve(std::vector<PlotItem>& items, const PlotArea& area, const PlotSeries& s, PlotColour colour,
               float width_px) {
  PlotPolyline current{{}, colour, width_px};
  auto flush = [&] {
    if (current.points_px.size() >= 2) {
      thin_to_columns(current.points_px);
      items.push_back(current);
    }
    current.points_px.clear();
  };
  const std::size_t n = std::min(s.xs.size(), s.ys.size());
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const std::array<float, 2> a{area.x_to_px(s.xs[i]), area.y_to_px(s.ys[i])};
    const std::array<float, 2> b{area.x_to_px(s.xs[i + 1]), area.y_to_px(s.ys[i + 1])};
    float t0, t1;
    if (!std::isfinite(a[0] + a[1] + b[0] + b[1]) || !clip_segment(area, a, b, t0, t1)) {
      flush();
      continue;
    }
    const std::array<float, 2> from{a[0] + t0 * (b[0] - a[0]), a[1] + t0 * (b[1] - a[1])};
    const std::array<float, 2> to{a[0] + t1 * (b[0] - a[0]), a[1] + t1 * (b[1] - a[1])};
    if (current.points_px.empty() || t0 > 0) {
      flush();
      current.points_px.push_back(from);
    }
    current.points_px.push_back(to);
    if (t1 < 1) flush();
  }
  flush();
}

struct LegendEntry {
  std::string name;
  PlotColour colour;
  float width_px;
  bool marker = false;
};

// The legend in the corner of the plot area that covers the fewest data points.
void add_legend(std::vector<PlotItem>& items, const PlotArea& area, const PlotSpec& spec, const PlotStyle& style,
                const std::vector<LegendEntry>& entries, const TextWidth& measure) {
  if (entries.empty()) return;
  const float pad = 0.5f * style.font_px, swatch = 1.6f * style.font_px, row = 1.35f * style.font_px;
  float name_width = 0;
  for (const LegendEntry& e : entries) name_width = std::max(name_width, measure(e.name, style.font_px));
  const float w = pad + swatch + pad + name_width + pad, h = pad + row * static_cast<float>(entries.size()) + pad / 2;
  const float inset = 8;
  int best_corner = 0;
  std::size_t best_count = std::numeric_limits<std::size_t>::max();
  for (int corner = 0; corner < 4; ++corner) {  // top-right, top-left, bottom-right, bottom-left
    const float x0 = corner % 2 == 0 ? area.right - inset - w : area.left + inset;
    const float y0 = corner < 2 ? area.top + inset : area.bottom - inset - h;
    std::size_t count = 0;
    for (const PlotSeries& s : spec.series) {
      for (std::size_t i = 0; i < std::min(s.xs.size(), s.ys.size()); ++i) {
        const float x = area.x_to_px(s.xs[i]), y = area.y_to_px(s.ys[i]);
        count += x >= x0 && x <= x0 + w && y >= y0 && y <= y0 + h;
      }
    }
    if (count < best_count) best_count = count, best_corner = corner;
  }
  const float x0 = best_corner % 2 == 0 ? area.right - inset - w : area.left + inset;
  const float y0 = best_corner < 2 ? area.top + inset : area.bottom - inset - h;
  items.push_back(PlotRect{x0, y0, x0 + w, y0 + h, style.legend_fill, 0});
  items.push_back(PlotRect{x0, y0, x0 + w, y0 + h, style.legend_frame, 1});
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const float y = y0 + pad + row * (static_cast<float>(k) + 0.5f);
    if (entries[k].marker) {
      const float c = x0 + pad + 0.5f * swatch, h = 0.3f * style.font_px;
      items.push_back(PlotRect{c - h, y - h, c + h, y + h, entries[k].colour, 0});
    } else {
      items.push_back(segment(x0 + pad, y, x0 + pad + swatch, y, entries[k].colour, entries[k].width_px));
    }
    items.push_back(PlotText{entries[k].name, x0 + 2 * pad + swatch, y, style.font_px, style.text, TextAlign::left,
                             TextBaseline::middle});
  }
}

}  // namespace

float approximate_text_width(std::string_view text, float size_px) {
  std::size_t glyphs = 0;
  for (unsigned char c : text) glyphs += (c & 0xC0) != 0x80;  // count UTF-8 lead bytes only
  return 0.56f * size_px * static_cast<float>(glyphs);
}

Ticks nice_ticks(double lo, double hi, int target) {
  Ticks t;
  if (!(hi > lo)) hi = lo + 1;
  const double range = nice_number(hi - lo, false);
  t.step = nice_number(range / std::max(1, target - 1), true);
  t.first = std::floor(lo / t.step + 1e-9) * t.step;
  t.last = std::ceil(hi / t.step - 1e-9) * t.step;
  t.decimals = std::max(0, -static_cast<int>(std::floor(std::log10(t.step) + 1e-9)));
  return t;
}

std::string format_tick(double value, int decimals) {
  if (std::abs(value) < 0.5 * std::pow(10.0, -decimals)) value = 0;  // no "-0.00"
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

PlotPrimitives layout_plot(const PlotSpec& spec, float width_px, float height_px, const PlotStyle& style,
                           const TextWidth& text_width) {
  const TextWidth measure = text_width ? text_width : TextWidth(approximate_text_width);
  PlotPrimitives out;
  out.width_px = width_px;
  out.height_px = height_px;
  out.background = style.background;

  Bounds xb, yb;
  xb.log = spec.x.log, yb.log = spec.y.log;
  for (const PlotSeries& s : spec.series) {
    for (double x : s.xs) xb.add(x);
    for (double y : s.ys) yb.add(y);
  }
  const Axis xa = make_axis(spec.x, xb, style.target_tick_count);
  const Axis ya = make_axis(spec.y, yb, style.target_tick_count);
  std::vector<std::string> y_labels;
  float y_label_width = 0;
  const auto tick_text = [](const Axis& a, bool log, double v) { return log ? format_decade(v) : format_tick(v, a.decimals); };
  for (double v : ya.ticks) {
    y_labels.push_back(tick_text(ya, spec.y.log, v));
    y_label_width = std::max(y_label_width, measure(y_labels.back(), style.font_px));
  }
  const std::string last_x = xa.ticks.empty() ? "" : tick_text(xa, spec.x.log, xa.ticks.back());

  const float f = style.font_px, tick = style.tick_length_px, m = style.margin_px;
  PlotArea& area = out.area;
  area.left = m + y_label_width + tick + 0.4f * f;
  area.top = m + (spec.title.empty() ? 0 : 1.4f * style.title_font_px) + (spec.y_label.empty() ? 0 : 1.4f * f) + 0.5f * f;
  area.right = width_px - m - std::max(0.5f * measure(last_x, f), 0.5f * f);
  area.bottom = height_px - m - (spec.x_label.empty() ? 0 : 1.5f * f) - 1.3f * f - tick;
  area.x_min = xa.min, area.x_max = xa.max, area.y_min = ya.min, area.y_max = ya.max;
  area.x_log = spec.x.log, area.y_log = spec.y.log;
  // grid and ticks are at axis values (log10 on a log axis); to pixels without the log
  PlotArea linear = area;
  linear.x_log = linear.y_log = false;
  std::vector<PlotItem>& items = out.items;

  // Grid, then the curves (earlier runs behind), then the frame, ticks and labels over them.
  for (double v : xa.ticks) items.push_back(segment(linear.x_to_px(v), area.top, linear.x_to_px(v), area.bottom, style.grid, style.grid_width_px));
  for (double v : ya.ticks) items.push_back(segment(area.left, linear.y_to_px(v), area.right, linear.y_to_px(v), style.grid, style.grid_width_px));
  std::vector<LegendEntry> legend;
  bool any_previous = false;
  for (const PlotSeries& s : spec.series) {
    if (s.previous) add_curve(items, area, s, style.previous, style.previous_line_width_px), any_previous = true;
  }
  for (const PlotSeries& s : spec.series) {
    if (s.previous) continue;
    if (s.markers) add_markers(items, area, s, s.colour, 0.6f * style.font_px);
    else add_curve(items, area, s, s.colour, s.width_scale * style.line_width_px);
    if (s.in_legend) legend.push_back({s.name, s.colour, s.width_scale * style.line_width_px, s.markers});
  }
  if (any_previous) legend.push_back({"previous runs", style.previous, style.previous_line_width_px});

  items.push_back(PlotRect{area.left, area.top, area.right, area.bottom, style.axis, style.axis_width_px});
  for (double v : xa.ticks) {
    const float x = linear.x_to_px(v);
    items.push_back(segment(x, area.bottom, x, area.bottom + tick, style.axis, style.axis_width_px));
    items.push_back(PlotText{tick_text(xa, spec.x.log, v), x, area.bottom + tick + 0.2f * f, f, style.text,
                             TextAlign::centre, TextBaseline::top});
  }
  for (std::size_t k = 0; k < ya.ticks.size(); ++k) {
    const float y = linear.y_to_px(ya.ticks[k]);
    items.push_back(segment(area.left - tick, y, area.left, y, style.axis, style.axis_width_px));
    items.push_back(PlotText{y_labels[k], area.left - tick - 0.25f * f, y, f, style.text, TextAlign::right,
                             TextBaseline::middle});
  }
  if (!spec.x_label.empty()) {
    items.push_back(PlotText{spec.x_label, 0.5f * (area.left + area.right), height_px - m, f, style.text,
                             TextAlign::centre, TextBaseline::bottom});
  }
  if (!spec.y_label.empty()) {  // above the axis, not rotated: every back end can draw it
    items.push_back(PlotText{spec.y_label, m, area.top - 0.5f * f, f, style.text, TextAlign::left, TextBaseline::bottom});
  }
  if (!spec.title.empty()) {
    items.push_back(PlotText{spec.title, 0.5f * (area.left + area.right), m, style.title_font_px, style.text,
                             TextAlign::centre, TextBaseline::top});
  }
  if (spec.legend) add_legend(items, area, spec, style, legend, measure);
  return out;
}

}  // namespace sievelab
