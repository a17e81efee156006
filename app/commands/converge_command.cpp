#include "app/commands/converge_command.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <ctime>
#include <filesystem>
#include <optional>

#include "app/commands/converge_study.hpp"
#include "app/outputs/csv_outputs.hpp"
#include "app/outputs/number_format.hpp"
#include "app/outputs/output_folder.hpp"
#include "app/scene/presets.hpp"
#include "app/commands/run_command.hpp"
#include "app/scene/scene_file.hpp"
#include "core/sim/energy.hpp"
#include "core/sim/simulation.hpp"
#include "core/sim/world.hpp"
#ifdef SIEVELAB_HAVE_RENDER
#include "render/gl_context.hpp"
#include "render/image.hpp"
#include "render/plot_renderer.hpp"
#include "render/plot_presets.hpp"
#endif

namespace sievelab {

namespace fs = std::filesystem;

namespace {

// One simulation of the study.
struct RunRecord {
  double dt_s = 0, skin = 0;
  std::uint64_t seed = 0;
  std::string status = "ok";  // "ok", "refused: ...", "stopped: ..."
  double wall_s = 0, cpu_s = 0;
  std::uint64_t steps = 0;
  std::vector<double> residue, blocked;  // at k * every_s
  double energy_residual = NAN;           // relative (core/sim/energy.hpp)
  double contact_duration_s = NAN, rebound_speed_mps = NAN;
  bool ok() const { return status == "ok"; }
};

// One (dt, skin) of the ladder: its runs (one per seed) and their comparison with the finest.
struct Row {
  double dt_s = 0, skin = 0;
  std::size_t skin_index = 0;  // in --skin order
  std::vector<RunRecord> runs;
  bool ok = true;
  std::string status = "ok";
  double wall_s = 0, cpu_s = 0;  // mean per run
  std::uint64_t steps = 0;
  CurveStats residue, blocked;
  CurveError residue_error, blocked_error;
  double energy_residual_max = NAN;  // largest |relative residual| of its runs
  double duration_error = NAN, rebound_error = NAN;
};

// An impact run takes milliseconds: its wall time is the fastest of this many.
constexpr int kImpactRepeats = 3;

double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

RunRecord run_one(const Scene& base, double dt_s, std::optional<double> skin, std::uint64_t seed,
                  const ConvergeOptions& options, bool impact) {
  RunRecord r;
  r.dt_s = dt_s;
  r.seed = seed;
  Scene scene = base;
  scene.time.dt_s = dt_s;
  scene.time.dt_auto = false;
  scene.particles.seed = seed;
  const auto wall0 = std::chrono::steady_clock::now();
  const double cpu0 = cpu_seconds();
  try {
    Simulation sim(scene, SimulationOptions{options.threads, options.allow_unstable});
    World& w = sim.world();
    double r_min = 1e300;
    for (double radius : w.state.particles.radius) r_min = std::min(r_min, radius);
    if (skin) {  // an accuracy knob only in name: the list is exact, the skin sets how often it is rebuilt
      w.state.neighbours.skin_m = *skin * r_min;
      rebuild_neighbours(w);
    }
    r.skin = w.state.neighbours.skin_m / r_min;
    sim.settle();
    const double every_s = scene.output.every_s, end_s = scene.time.duration_s - 0.5 * dt_s;
    const std::uint64_t first_step = sim.step_count();
    ImpactTracker tracker;
    auto velocity0 = [&] {
      for (const auto& row : sim.particle_rows())
        if (row.id == 0) return std::array<double, 3>{row.vx_mps, row.vy_mps, row.vz_mps};
      return std::array<double, 3>{NAN, NAN, NAN};
    };
    auto record = [&] {
      const Sample s = sim.sample();
      r.residue.push_back(s.residue);
      r.blocked.push_back(s.blocked_fraction);
    };
    record();
    if (impact) tracker.observe(sim.time_s(), sim.energy().elastic_j, velocity0());
    std::uint64_t next = 1;
    while (sim.time_s() < end_s) {
      sim.step();
      if (impact && !tracker.done()) {
        const double elastic = sim.energy().elastic_j;
        tracker.observe(sim.time_s(), elastic, elastic > 0 ? std::array<double, 3>{} : velocity0());
      }
      if (sim.time_s() >= next * every_s - 0.5 * dt_s) {
        record();
        next = static_cast<std::uint64_t>((sim.time_s() + 0.5 * dt_s) / every_s) + 1;
      }
    }
    r.steps = sim.step_count() - first_step;
    r.energy_residual = energy_balance(sim.energy()).relative;
    r.contact_duration_s = tracker.contact_duration_s();
    r.rebound_speed_mps = tracker.rebound_speed_mps(scene.gravity.g_mps2);
  } catch (const SceneError& e) {
    r.status = std::string("refused: ") + e.what();
  } catch (const StabilityError& e) {
    r.status = std::string(e.step() == 0 ? "refused: " : "stopped: ") + e.what();
  }
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  r.cpu_s = cpu_seconds() - cpu0;
  return r;
}

void summarise(Row& row) {
  std::vector<std::vector<double>> residues, blocked;
  row.wall_s = row.cpu_s = 0;
  for (const RunRecord& r : row.runs) {
    row.wall_s += r.wall_s / row.runs.size();
    row.cpu_s += r.cpu_s / row.runs.size();
    if (!r.ok()) {
      row.ok = false;
      if (row.status == "ok") row.status = r.status;
      continue;
    }
    row.steps = r.steps;
    residues.push_back(r.residue);
    blocked.push_back(r.blocked);
    const double e = std::abs(r.energy_residual);
    row.energy_residual_max = std::isnan(row.energy_residual_max) ? e : std::max(row.energy_residual_max, e);
  }
  row.residue = seed_statistics(residues);
  row.blocked = seed_statistics(blocked);
}

std::string csv_number(double x) { return std::isfinite(x) ? format_number(x) : ""; }
std::string csv_text(std::string s) {  // a status in one CSV field
  for (char& c : s)
    if (c == ',' || c == '\n' || c == '"') c = ';';
  return s;
}

#ifdef SIEVELAB_HAVE_RENDER
// The work-precision plot: one marker per row and error kind, its dt written beside it.
bool write_plot(const std::vector<Row>& rows, const Row& reference, bool impact, bool cpu_time,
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
#endif

void write_csvs(const fs::path& dir, const std::vector<Row>& rows, bool impact, double every_s) {
  for (const char* name : {"converge.csv", "runs.csv"}) fs::remove(dir / name);  // a --force study's, replaced
  CsvFile table(dir / "converge.csv", impact ? kImpactHeader : kScreeningHeader);
  for (const Row& r : rows) {
    std::string line = csv_number(r.dt_s) + "," + csv_number(r.skin) + ",";
    if (!impact) line += std::to_string(r.runs.size()) + ",";
    line += csv_number(r.wall_s) + "," + csv_number(r.cpu_s) + "," + std::to_string(r.steps) + "," +
            csv_text(r.status) + ",";
    if (impact) {
      const RunRecord& run = r.runs.front();
      line += csv_number(run.contact_duration_s) + "," + csv_number(run.rebound_speed_mps) + "," +
              csv_number(run.energy_residual) + "," + csv_number(r.duration_error) + "," +
              csv_number(r.rebound_error) + "," + csv_number(r.energy_residual_max);
    } else {
      const double final_residue = r.residue.mean.empty() ? NAN : r.residue.mean.back();
      const CurveError& e = r.residue_error;
      const CurveError& b = r.blocked_error;
      line += csv_number(final_residue) + "," + csv_number(e.max) + "," + csv_number(e.rms) + "," +
              csv_number(e.floor_max) + "," + csv_number(e.floor_rms) + "," + csv_number(b.max) + "," +
              csv_number(b.rms) + "," + csv_number(b.floor_max) + "," + csv_number(b.floor_rms) + "," +
              csv_number(r.energy_residual_max);
    }
    table.add_line(line);
  }
  CsvFile runs(dir / "runs.csv",
               "dt_s,skin,seed,status,wall_time_s,cpu_time_s,steps,final_residue,final_blocked_fraction,"
               "energy_residual,contact_duration_s,rebound_speed_mps");
  for (const Row& row : rows)
    for (const RunRecord& r : row.runs)
      runs.add_line(csv_number(r.dt_s) + "," + csv_number(r.skin) + "," + std::to_string(r.seed) + "," +
                    csv_text(r.status) + "," + csv_number(r.wall_s) + "," + csv_number(r.cpu_s) + "," +
                    std::to_string(r.steps) + "," + csv_number(r.residue.empty() ? NAN : r.residue.back()) + "," +
                    csv_number(r.blocked.empty() ? NAN : r.blocked.back()) + "," + csv_number(r.energy_residual) +
                    "," + csv_number(r.contact_duration_s) + "," + csv_number(r.rebound_speed_mps));
  if (impact) return;
  CsvFile curves(dir / "curves.csv", "dt_s,skin,t_s,residue_mean,residue_se,blocked_mean,blocked_se");
  for (const Row& r : rows)
    for (std::size_t k = 0; k < r.residue.mean.size(); ++k)
      curves.add_line(csv_number(r.dt_s) + "," + csv_number(r.skin) + "," + csv_number(k * every_s) + "," +
                      csv_number(r.residue.mean[k]) + "," + csv_number(r.residue.standard_error[k]) + "," +
                      csv_number(r.blocked.mean[k]) + "," + csv_number(r.blocked.standard_error[k]));
}

void say(const ConvergeOptions& o, const std::string& line) {
  if (!o.quiet) std::printf("%s\n", line.c_str()), std::fflush(stdout);
}

}  // namespace

int converge_command(const ConvergeOptions& options) {
  LoadedScene loaded;
  const fs::path dir = options.out_dir;
  std::optional<FileLock> lock;  // on dir, for the whole study
  try {
    loaded = load_scene_file(resolve_scene_argument(options.scene), options.sets);
    if (options.seeds < 1) throw UsageError("--seeds must be at least 1");
    for (double dt : options.dts_s)
      if (!(dt > 0)) throw UsageError("--dt: every step must be > 0 s");
    for (double s : options.skins)
      if (!(s > 0)) throw UsageError("--skin: every skin must be > 0 (a fraction of the smallest radius)");
    lock.emplace(claim_output_folder(dir, options.force, "converge"));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sievelab converge: %s\n", e.what());
    return kExitBadInput;
  }
  const Scene& scene = loaded.scene;
  const bool impact = !scene.particle.empty();

  std::vector<double> dts = options.dts_s;
  if (dts.empty()) {
    try {
      Scene probe = scene;
      probe.time.dt_auto = true;
      dts = default_dt_ladder(Simulation(probe, SimulationOptions{1, false}).time_step().critical_s);
    } catch (const std::exception& e) {  // the scene itself is refused (preflight)
      std::fprintf(stderr, "sievelab converge: %s\n", e.what());
      return kExitBadInput;
    }
  }
  std::sort(dts.begin(), dts.end(), std::greater<double>());
  std::vector<std::optional<double>> skins;
  for (double s : options.skins) skins.emplace_back(s);
  if (skins.empty()) skins.emplace_back(std::nullopt);
  const int seeds = impact ? 1 : options.seeds;
  say(options, "sievelab converge: " + scene.name + " (" + (impact ? "impact" : "screening") + ", " +
                   format_number(scene.time.duration_s) + " s" +
                   (impact ? "" : ", " + std::to_string(seeds) + " seeds") + "), " + std::to_string(dts.size()) +
                   " time steps x " + std::to_string(skins.size()) + " skins -> " + dir.string());

  std::vector<Row> rows;
  for (std::size_t si = 0; si < skins.size(); ++si) {
    const std::optional<double> skin = skins[si];
    for (double dt : dts) {
      Row row;
      row.dt_s = dt;
      row.skin_index = si;
      row.skin = skin.value_or(NAN);
      for (int k = 0; k < seeds; ++k) {
        RunRecord r = run_one(scene, dt, skin, scene.particles.seed + k, options, impact);
        for (int repeat = 1; impact && repeat < kImpactRepeats && r.ok(); ++repeat) {
          // deterministic: the same numbers again; the fastest of the runs is its cost
          const RunRecord again = run_one(scene, dt, skin, scene.particles.seed + k, options, impact);
          r.wall_s = std::min(r.wall_s, again.wall_s);
          r.cpu_s = std::min(r.cpu_s, again.cpu_s);
        }
        if (r.ok()) row.skin = r.skin;
        char line[256];
        std::snprintf(line, sizeof line, "  dt %-9s skin %-5s seed %-3llu %8.2f s wall %8.2f s cpu  %s",
                      format_number(dt).c_str(), format_number(r.skin).c_str(),
                      static_cast<unsigned long long>(r.seed), r.wall_s, r.cpu_s,
                      r.ok() ? ("energy residual " + format_number(r.energy_residual)).c_str() : r.status.c_str());
        say(options, line);
        row.runs.push_back(std::move(r));
      }
      summarise(row);
      rows.push_back(std::move(row));
    }
  }

  // the finest dt of the first skin is the reference
  const Row* reference = nullptr;
  for (const Row& r : rows)
    if (r.skin_index == 0 && (!reference || r.dt_s < reference->dt_s)) reference = &r;
  if (!reference || !reference->ok) {
    std::fprintf(stderr, "sievelab converge: the finest run did not complete (%s); nothing to compare with\n",
                 reference ? reference->status.c_str() : "no runs");
    return kExitStability;
  }
  for (Row& r : rows) {
    if (!r.ok) continue;
    r.residue_error = curve_error(r.residue, reference->residue);
    r.blocked_error = curve_error(r.blocked, reference->blocked);
    if (impact) {
      r.duration_error = relative_error(r.runs[0].contact_duration_s, reference->runs[0].contact_duration_s);
      r.rebound_error = relative_error(r.runs[0].rebound_speed_mps, reference->runs[0].rebound_speed_mps);
    }
  }

  try {
    fs::create_directories(dir);
    write_csvs(dir, rows, impact, scene.output.every_s);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sievelab converge: %s\n", e.what());
    return 1;
  }
#ifdef SIEVELAB_HAVE_RENDER
  std::string error;
  const std::string title = "Work-precision: " + scene.name + ", " + format_number(scene.time.duration_s) + " s" +
                            (impact ? "" : ", " + std::to_string(seeds) + " seeds");
  if (!write_plot(rows, *reference, impact, options.plot_cpu_time, title, dir / "converge.png", &error))
    std::fprintf(stderr, "sievelab converge: no plot: %s\n", error.c_str());
#else
  say(options, "sievelab converge: built without the renderer: no converge.png");
#endif
  for (const Row& r : rows) {
    char line[256];
    if (impact)
      std::snprintf(line, sizeof line, "dt %-9s %8.2f s  contact %-10s rebound %-10s energy %s",
                    format_number(r.dt_s).c_str(), r.wall_s, csv_number(r.duration_error).c_str(),
                    csv_number(r.rebound_error).c_str(), csv_number(r.energy_residual_max).c_str());
    else
      std::snprintf(line, sizeof line, "dt %-9s %8.2f s  residue max %-10s (floor %-10s) blocked max %-10s (floor %s)",
                    format_number(r.dt_s).c_str(), r.wall_s, csv_number(r.residue_error.max).c_str(),
                    csv_number(r.residue_error.floor_max).c_str(), csv_number(r.blocked_error.max).c_str(),
                    csv_number(r.blocked_error.floor_max).c_str());
    say(options, r.ok ? line : "dt " + format_number(r.dt_s) + ": " + r.status);
  }
  return kExitOk;
}

}  // namespace sievelab
