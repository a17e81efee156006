#include "app/commands/converge_rows.hpp"

#include <algorithm>

#include "app/outputs/number_format.hpp"
#include "core/sim/energy.hpp"
#ifdef SIEVELAB_HAVE_RENDER
#include "render/gl_context.hpp"
#include "render/image.hpp"
#include "render/plot_presets.hpp"
#include "render/plot_renderer.hpp"
#endif

namespace sievelab {

namespace fs = std::filesystem;

#ifdef SIEVELAB_HAVE_RENDER
bool write_converge_plot(const std::vector<Row>& rows, const Row& reference, bool impact, bool cpu_time,
                         const std::string& title, const fs::path& path, std::string* error) {
  const auto cost = [cpu_time](const Row& r) { return cpu_time ? r.cpu_s : r.wall_s; };
  PlotSpec spec;
  spec.title = title;
  spec.x_label = cpu_time ? "CPU time per run (s)" : "wall time per run (s)";
  spec.y_label = impact ? "relative error" : "error of the seed mean (absolute)";
  spec.x.log = spec.y.log = true;
  double x_lo = 1e300, x_hi = 0;
  for (const Row& r : rows)
    if (r.ok) x_lo = std::min(x_lo, cost(r)), x_hi = std::max(x_hi, cost(r));
  if (!(x_hi > 0)) return true;
  spec.x.automatic = false;
  spec.x.min = std::pow(10.0, std::floor(std::log10(x_lo)));
  spec.x.max = std::pow(10.0, std::ceil(std::log10(x_hi * 1.0001)));
  auto series = [&](const std::string& name, int colour, auto value) {
    PlotSeries s{name, {}, {}, series_colour(colour)};
    s.markers = true;
    for (const Row& r : rows)
      if (r.ok) s.xs.push_back(cost(r)), s.ys.push_back(value(r));
    spec.series.push_back(s);
  };
  auto level = [&](const std::string& name, int colour, double y) {
    if (!(y > 0)) return;
    spec.series.push_back(PlotSeries{name, {spec.x.min, spec.x.max}, {y, y}, series_colour(colour)});
  };
  if (impact) {
    series("contact duration", 0, [](const Row& r) { return r.duration_error; });
    series("rebound speed", 1, [](const Row& r) { return r.rebound_error; });
    series("|energy residual|", 2, [](const Row& r) { return r.energy_residual_max; });
    level("energy warning threshold", 2, kEnergyWarningFraction);
  } else {
    series("residue, max over t", 0, [](const Row& r) { return r.residue_error.max; });
    series("residue, RMS over t", 1, [](const Row& r) { return r.residue_error.rms; });
    series("blocked, max over t", 2, [](const Row& r) { return r.blocked_error.max; });
    series("blocked, RMS over t", 3, [](const Row& r) { return r.blocked_error.rms; });
    // the floor of a difference of two seed means at the finest dt: sqrt(2) SE
    const CurveError rf = curve_error(reference.residue, reference.residue);
    const CurveError bf = curve_error(reference.blocked, reference.blocked);
    level("noise floor, residue max", 0, rf.floor_max);
    level("noise floor, residue RMS", 1, rf.floor_rms);
    level("noise floor, blocked max", 2, bf.floor_max);
    level("noise floor, blocked RMS", 3, bf.floor_rms);
  }
  std::unique_ptr<GlContext> context = create_offscreen_context(OffscreenBackend::automatic, error);
  if (!context) return false;
  std::unique_ptr<PlotRenderer> plots = PlotRenderer::create(error);
  if (!plots) return false;
  const PlotStyle style;
  PlotPrimitives p = layout_plot(spec, 1000, 640, style, plots->text_measure());
  for (const Row& r : rows) {  // "dt = 5e-06" beside the row's highest marker
    if (!r.ok) continue;
    double y_top = 0;
    for (const PlotSeries& s : spec.series)
      if (s.markers)
        for (std::size_t k = 0; k < s.xs.size(); ++k)
          if (s.xs[k] == cost(r) && std::isfinite(s.ys[k]) && s.ys[k] > y_top) y_top = s.ys[k];
    if (!(y_top > 0)) continue;
    PlotText label;
    label.text = "dt " + format_number(r.dt_s);
    label.x_px = p.area.x_to_px(cost(r)) + 0.6f * style.font_px;
    label.y_px = p.area.y_to_px(y_top);
    label.size_px = 0.8f * style.font_px;
    label.colour = style.text;
    label.baseline = TextBaseline::bottom;
    p.items.emplace_back(std::in_place_type<PlotText>, std::move(label));
  }
  {  // the finest run has no error of its own: a grey line at its cost
    const float x = p.area.x_to_px(cost(reference));
    const PlotColour grey{0.55f, 0.55f, 0.58f, 1};
    if (x >= p.area.left && x <= p.area.right) {
      p.items.emplace_back(std::in_place_type<PlotPolyline>,
                           PlotPolyline{{{x, p.area.top}, {x, p.area.bottom}}, grey, style.grid_width_px * 1.5f});
      PlotText label;
      label.text = "finest: dt " + format_number(reference.dt_s) + " (reference)";
      label.x_px = x - 0.4f * style.font_px;
      label.y_px = p.area.bottom - 0.4f * style.font_px;
      label.size_px = 0.8f * style.font_px;
      label.colour = grey;
      label.align = TextAlign::right;
      label.baseline = TextBaseline::bottom;
      p.items.emplace_back(std::in_place_type<PlotText>, std::move(label));
    }
  }
  RgbaImage image;
  return plots->render(p, image, error) && write_png(image, path.string(), error);
}
#else
bool write_converge_plot(const std::vector<Row>&, const Row&, bool, bool, const std::string&, const fs::path&,
                         std::string* error) {
  if (error) *error = "built without the renderer";
  return false;
}
#endif

}  // namespace sievelab
