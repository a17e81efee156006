#include "app/report/report_figures.hpp"

#include <algorithm>
#include <cmath>

#include "core/sim/snapshot.hpp"
#if defined(SIEVELAB_HAVE_RENDER)
#include "render/frame_annotation.hpp"
#include "render/gl_context.hpp"
#include "render/plot_presets.hpp"
#include "render/plot_renderer.hpp"
#include "render/snapshot_renderer.hpp"
#endif

namespace sievelab {

bool report_can_render() {
#if defined(SIEVELAB_HAVE_RENDER)
  return true;
#else
  return false;
#endif
}

#if defined(SIEVELAB_HAVE_RENDER)

// Sizes that keep each PNG well under 200 KB.
constexpr int kPlotWidthPx = 900, kPlotHeightPx = 560;
constexpr int kObliqueWidthPx = 800, kObliqueHeightPx = 450;
constexpr int kTopWidthPx = 800, kTopHeightPx = 450;  // room for the key beside the disc

bool write_band_plot(const std::vector<PointCurve>& curves, BandQuantity quantity, const std::string& title,
                     const std::string& path, std::string* error) {
  const bool blocked = quantity == BandQuantity::blocked_percent;
  // The means drawn as `run` draws its curves (render/plot_presets.hpp), then a band behind each.
  std::vector<RunCurve> means;
  for (const PointCurve& c : curves) {
    RunCurve run{c.point, {}, false, {}};
    for (const AggregateRow& r : c.rows) {
      Sample s;
      s.t_s = r.t_s;
      s.residue = r.residue.mean;
      s.blocked_fraction = r.blocked_fraction.mean;
      run.samples.push_back(s);
    }
    means.push_back(std::move(run));
  }
  const PlotSpec preset = blocked ? blocking_time_plot(means, title) : residue_time_plot(means, title);
  PlotSpec spec = preset;
  spec.y_label += ", seed mean +- s.d.";
  spec.series.clear();
  const double scale = blocked ? 100.0 : 1.0;
  for (std::size_t k = 0; k < curves.size(); ++k) {
    PlotColour light = preset.series[k].colour;
    light.a = 0.28f;
    // One vertical stroke per sample (a polyline broken by NaN): the plot layout has lines and
    // no filled areas, and at 2 s / 0.01 s the strokes close up into a band.
    PlotSeries band{curves[k].point + " +- s.d.", {}, {}, light};
    for (const AggregateRow& r : curves[k].rows) {
      const MeanStd& m = blocked ? r.blocked_fraction : r.residue;
      if (!std::isfinite(m.std)) continue;
      band.xs.insert(band.xs.end(), {r.t_s, r.t_s, NAN});
      band.ys.insert(band.ys.end(), {scale * (m.mean - m.std), scale * (m.mean + m.std), NAN});
    }
    if (!band.xs.empty()) spec.series.push_back(std::move(band));
    spec.series.push_back(preset.series[k]);
  }
  if (blocked) spec.y = {false, 0.0, 100.0};
  double end_s = 0;  // the axis ends where the runs did
  for (const PointCurve& c : curves)
    if (!c.rows.empty()) end_s = std::max(end_s, c.rows.back().t_s);
  end_time_axis_at(spec, end_s);
  return write_plot_png(spec, kPlotWidthPx, kPlotHeightPx, path, error);
}

bool write_bed_frames(const Snapshot& snapshot, const BedFrameNotes& notes, const std::string& oblique_path,
                      const std::string& top_path, std::string* error) {
  auto context = create_offscreen_context(OffscreenBackend::automatic, error);
  if (!context) return false;
  auto renderer = SnapshotRenderer::create(error);
  auto plots = PlotRenderer::create(error);
  if (!renderer || !plots) return false;
  FrameAnnotation annotation;
  annotation.stamp = notes.stamp;
  annotation.key = notes.key;
  annotation.labels = {notes.frequency_hz, notes.amplitude_m, notes.mesh};
  RenderOptions oblique;
  oblique.view = ViewPreset::oblique;
  RenderOptions top = oblique;
  top.view = ViewPreset::top;
  RgbaImage image;
  const bool ok =
      render_annotated_frame(*renderer, *plots, snapshot, oblique, annotation, kObliqueWidthPx, kObliqueHeightPx,
                             image, error) &&
      write_png(image, oblique_path, error) &&
      render_annotated_frame(*renderer, *plots, snapshot, top, annotation, kTopWidthPx, kTopHeightPx, image, error) &&
      write_png(image, top_path, error);
  renderer.reset();  // their GL objects go with the context still current
  plots.reset();
  return ok;
}

#else

bool write_band_plot(const std::vector<PointCurve>&, BandQuantity, const std::string&, const std::string&,
                     std::string* error) {
  if (error) *error = "this build has no renderer";
  return false;
}

bool write_bed_frames(const Snapshot&, const BedFrameNotes&, const std::string&, const std::string&, std::string* error) {
  if (error) *error = "this build has no renderer";
  return false;
}

#endif

}  // namespace sievelab
