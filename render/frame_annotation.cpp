#include "render/frame_annotation.hpp"

#include <algorithm>
#include <cstdio>
#include <tuple>

#include "core/sim/snapshot.hpp"
#include "render/plot_renderer.hpp"

namespace sievelab {
namespace {

std::string printed(const char* format, double x) {
  char text[64];
  std::snprintf(text, sizeof text, format, x);
  return text;
}

PlotColour plot_colour(const Eigen::Vector3f& c, float a = 1) { return {c.x(), c.y(), c.z(), a}; }

// One line of the key: a swatch or a colour bar, and its text.
struct KeyLine {
  enum Kind { swatch, bar } kind = swatch;
  PlotColour colour;
  std::string text;               // swatch: beside it; bar: its title (with units)
  float bar_max = 0, bar_scale = 1;  // bar: data range [0, bar_max], labels in units of bar_scale
  const char* bar_format = "%.2g";
};

// The diameter of the first particle of a class, mm (NaN when there is none).
double class_diameter_mm(const Snapshot& s, SizeClass c) {
  for (std::size_t i = 0; i < std::min(s.size_class.size(), s.radius_m.size()); ++i)
    if (s.size_class[i] == c) return 2e3 * s.radius_m[i];
  return NAN;
}

std::vector<KeyLine> key_lines(const Snapshot& s, const RenderOptions& o) {
  const FrameScales scales = SnapshotRenderer::scales_for(s, o);
  std::vector<KeyLine> lines;
  switch (o.colour_by) {
    case ColourBy::size_class:
      for (const auto& [c, colour, name] : {std::tuple{SizeClass::small, o.palette.small_particle, "small"},
                                           std::tuple{SizeClass::large, o.palette.large_particle, "large"}}) {
        const double d = class_diameter_mm(s, c);
        if (std::isfinite(d)) lines.push_back({KeyLine::swatch, plot_colour(colour), std::string(name) + ", d = " +
                                                                                         printed("%.3g", d) + " mm"});
      }
      break;
    case ColourBy::speed:
      lines.push_back({KeyLine::bar, {}, "particle speed (m/s)", scales.particle_max, 1, "%.2g"});
      break;
    case ColourBy::height:
      lines.push_back({KeyLine::bar, {}, "height above the mesh (mm)", scales.particle_max, 1e3f, "%.3g"});
      break;
  }
  if (!s.apertures.empty()) {
    int blocked = 0;
    for (const ApertureState& a : s.apertures) blocked += a.blocked ? 1 : 0;
    const std::string count = std::to_string(blocked) + " of " + std::to_string(s.apertures.size());
    if (scales.dwell_map)
      lines.push_back({KeyLine::bar, {}, "blocked apertures (" + count + "): plug dwell (s)", scales.dwell_max_s, 1,
                       "%.3g"});
    else
      lines.push_back({KeyLine::swatch, plot_colour(o.palette.blocked_aperture), "blocked aperture (" + count + ")"});
  }
  return lines;
}

struct Layer {
  PlotPrimitives p;
  PlotStyle style;
  TextWidth width;
  void rect(float x0, float y0, float x1, float y1, PlotColour c, float outline = 0) {
    p.items.emplace_back(std::in_place_type<PlotRect>, PlotRect{x0, y0, x1, y1, c, outline});
  }
  void text(std::string t, float x, float y, float size, TextAlign align = TextAlign::left) {
    PlotText item{std::move(t), x, y, size, style.text, align, TextBaseline::top};
    p.items.emplace_back(std::in_place_type<PlotText>, std::move(item));
  }
  void panel(float x0, float y0, float x1, float y1) {
    rect(x0, y0, x1, y1, style.legend_fill);
    rect(x0, y0, x1, y1, style.legend_frame, 1);
  }
};

void add_stamp(Layer& l, const std::string& text, float font) {
  const float pad = 0.5f * font, x = l.style.margin_px, y = l.style.margin_px;
  l.panel(x, y, x + l.width(text, font) + 2 * pad, y + font + 2 * pad);
  l.text(text, x + pad, y + pad, font);
}

void add_key(Layer& l, const std::vector<KeyLine>& lines, float font, float height_px) {
  const float pad = 0.5f * font, row = 1.5f * font, swatch = font, bar_w = 10 * font;
  float inner_w = 0, inner_h = 0;
  for (const KeyLine& k : lines) {
    if (k.kind == KeyLine::swatch) {
      inner_w = std::max(inner_w, swatch + pad + l.width(k.text, font)), inner_h += row;
    } else {
      inner_w = std::max({inner_w, bar_w, l.width(k.text, font)}), inner_h += 3.3f * font;
    }
  }
  const float x0 = l.style.margin_px, y1 = height_px - l.style.margin_px, y0 = y1 - inner_h - 2 * pad;
  l.panel(x0, y0, x0 + inner_w + 2 * pad, y1);
  float y = y0 + pad;
  const float x = x0 + pad;
  for (const KeyLine& k : lines) {
    if (k.kind == KeyLine::swatch) {
      l.rect(x, y + 0.1f * font, x + swatch, y + 1.1f * font, k.colour);
      l.text(k.text, x + swatch + pad, y + 0.1f * font, font);
      y += row;
      continue;
    }
    l.text(k.text, x, y, font);
    const float by = y + 1.25f * font, bh = 0.8f * font;
    constexpr int kStrips = 64;  // the colour scale of colour_map.hpp, drawn in strips
    for (int i = 0; i < kStrips; ++i) {
      const float t = (i + 0.5f) / kStrips;
      l.rect(x + bar_w * i / kStrips, by, x + bar_w * (i + 1) / kStrips + 0.5f, by + bh,
             plot_colour(sequential_colour(t)));
    }
    l.rect(x, by, x + bar_w, by + bh, l.style.legend_frame, 1);
    const float small = 0.85f * font;
    l.text("0", x, by + bh + 0.15f * font, small);
    l.text(printed(k.bar_format, k.bar_max * k.bar_scale), x + bar_w, by + bh + 0.15f * font, small, TextAlign::right);
    y += 3.3f * font;
  }
}

}  // namespace

std::string frame_stamp_text(const Snapshot& s, const FrameLabels& labels) {
  std::string text = "t = " + printed("%.3f", s.t_s) + " s";
  if (std::isfinite(labels.frequency_hz)) text += "   F = " + printed("%.4g", labels.frequency_hz) + " Hz";
  if (std::isfinite(labels.amplitude_m)) text += "   A = " + printed("%.4g", 1e3 * labels.amplitude_m) + " mm";
  text += "   " + (labels.mesh.empty() ? std::string(to_string(s.mesh.kind)) : labels.mesh) + " mesh";
  return text;
}

PlotPrimitives layout_frame_annotation(const Snapshot& s, const RenderOptions& o, const FrameAnnotation& a,
                                       int width_px, int height_px, const TextWidth& text_width) {
  Layer l;
  l.p.width_px = static_cast<float>(width_px);
  l.p.height_px = static_cast<float>(height_px);
  l.p.background = {0, 0, 0, 0};
  l.width = text_width ? text_width : TextWidth(approximate_text_width);
  // Text about 1/45 of the frame's height (16 px at 720), never below 11 px.
  const float font = std::max(11.0f, std::round(static_cast<float>(height_px) / 45));
  if (a.stamp) add_stamp(l, frame_stamp_text(s, a.labels), font);
  if (a.key) {
    const std::vector<KeyLine> lines = key_lines(s, o);
    if (!lines.empty()) add_key(l, lines, font, static_cast<float>(height_px));
  }
  return l.p;
}

void composite_over(RgbaImage& frame, const RgbaImage& layer) {
  if (frame.width != layer.width || frame.height != layer.height) return;
  for (std::size_t i = 0; i + 3 < frame.pixels.size(); i += 4) {
    const int keep = 255 - layer.pixels[i + 3];
    for (int c = 0; c < 3; ++c)
      frame.pixels[i + c] = static_cast<std::uint8_t>(
          std::min(255, layer.pixels[i + c] + (frame.pixels[i + c] * keep + 127) / 255));
  }
}

bool render_annotated_frame(SnapshotRenderer& bed, PlotRenderer& plots, const Snapshot& snapshot,
                            const RenderOptions& options, const FrameAnnotation& annotation, int width_px,
                            int height_px, RgbaImage& out, std::string* error) {
  if (!bed.render(snapshot, options, width_px, height_px, out, error)) return false;
  if (!annotation.any()) return true;
  RgbaImage layer;
  const PlotPrimitives p =
      layout_frame_annotation(snapshot, options, annotation, width_px, height_px, plots.text_measure());
  // No multisampling: the layer is boxes and text, and a second multisampled frame-sized
  // target would cost tens of MB at 1280x720 under llvmpipe.
  if (!plots.render(p, layer, error, 0)) return false;
  composite_over(out, layer);
  return true;
}

}  // namespace sievelab
