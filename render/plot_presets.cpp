#include "render/plot_presets.hpp"

namespace sievelab {
namespace {

template <class Value>
PlotSpec time_plot(const std::vector<RunCurve>& runs, std::string title, std::string y_label, Value value) {
  PlotSpec spec;
  spec.title = std::move(title);
  spec.x_label = "time t (s)";
  spec.y_label = std::move(y_label);
  int colour = 0;
  for (const RunCurve& run : runs) {
    PlotSeries s;
    s.name = run.name;
    s.previous = run.previous;
    s.colour = run.previous ? PlotColour{0.6f, 0.6f, 0.6f, 1} : series_colour(colour++);
    for (const Sample& sample : run.samples) {
      s.xs.push_back(sample.t_s);
      s.ys.push_back(value(sample));
    }
    spec.series.push_back(std::move(s));
  }
  return spec;
}

}  // namespace

PlotColour series_colour(int k) {
  // Okabe & Ito (2008), "Color Universal Design", without black and yellow (weak on white).
  static const PlotColour colours[] = {{0.000f, 0.447f, 0.698f, 1}, {0.835f, 0.369f, 0.000f, 1},
                                       {0.000f, 0.620f, 0.451f, 1}, {0.800f, 0.475f, 0.655f, 1},
                                       {0.337f, 0.706f, 0.914f, 1}, {0.902f, 0.624f, 0.000f, 1}};
  constexpr int n = sizeof colours / sizeof colours[0];
  return colours[((k % n) + n) % n];
}

void end_time_axis_at(PlotSpec& spec, double end_s) {
  if (end_s > 0) spec.x = {false, 0.0, end_s};
}

PlotSpec residue_time_plot(const std::vector<RunCurve>& runs, const std::string& title) {
  PlotSpec spec = time_plot(runs, title, "residue R (-)", [](const Sample& s) { return s.residue; });
  spec.y = {false, 0.0, 1.0};
  return spec;
}

PlotSpec blocking_time_plot(const std::vector<RunCurve>& runs, const std::string& title) {
  PlotSpec spec = time_plot(runs, title, "blocked apertures B (%)", [](const Sample& s) { return 100 * s.blocked_fraction; });
  std::vector<PlotSeries> out;
  bool first = true;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    PlotSeries sampled = std::move(spec.series[k]);
    const RunCurve& run = runs[k];
    if (run.cycles.empty()) {
      out.push_back(std::move(sampled));
      continue;
    }
    // each period's statistics at its middle
    PlotSeries mean, max;
    for (const CycleSample& c : run.cycles) {
      const double t = 0.5 * (c.t_start_s + c.t_end_s);
      mean.xs.push_back(t);
      mean.ys.push_back(100 * c.blocked_mean);
      max.xs.push_back(t);
      max.ys.push_back(100 * c.blocked_max);
    }
    mean.colour = max.colour = sampled.colour;
    mean.previous = max.previous = sampled.previous;
    mean.name = run.name + (run.previous ? "" : ": mean over each period");
    mean.width_scale = 1.75f;
    max.name = "period max (thin), sampled B (faint)";
    max.width_scale = 0.75f;
    max.in_legend = first && !run.previous;
    sampled.colour.a = 0.3f;
    sampled.width_scale = 0.6f;
    sampled.in_legend = false;
    if (!run.previous) {
      first = false;
      out.push_back(std::move(sampled));
      out.push_back(std::move(max));
    }
    out.push_back(std::move(mean));
  }
  spec.series = std::move(out);
  return spec;
}

PlotSpec relative_velocity_plot(const std::vector<RunCurve>& runs, const std::string& title) {
  return time_plot(runs, title, "v_large - v_small (m/s)", [](const Sample& s) { return s.rel_velocity_mps; });
}

}  // namespace sievelab
