#include "app/commands/converge_command.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <ctime>
#include <filesystem>
#include <optional>

#include "app/cache/bed_cache.hpp"
#include "app/commands/converge_rows.hpp"
#include "app/outputs/progress.hpp"
#include "app/outputs/csv_outputs.hpp"
#include "app/outputs/number_format.hpp"
#include "app/outputs/output_folder.hpp"
#include "app/scene/presets.hpp"
#include "app/commands/run_command.hpp"
#include "app/scene/scene_file.hpp"
#include "core/sim/energy.hpp"
#include "core/sim/simulation.hpp"

namespace sievelab {

namespace fs = std::filesystem;

namespace {

// An impact run takes milliseconds: its wall time is the fastest of this many.
constexpr int kImpactRepeats = 3;

double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

// The bed ready to vibrate: settled, or loaded from the settled-bed cache. A bed with its own
// skin settles itself (the cache's key knows nothing of the skin).
void prepare_bed(Simulation& sim, const Scene& scene, bool own_skin) {
  const std::filesystem::path cache = own_skin ? std::filesystem::path() : default_bed_cache_dir();
  BedCache(cache).settle(sim, scene);
}

// Vibrates to duration_s, sampling R and B every output.every_s and tracking the impact; the
// progress line shows the run's own simulated time.
void vibrate(Simulation& sim, const Scene& scene, bool impact, RunRecord& r, ProgressReporter& progress) {
  const double dt_s = scene.time.dt_s;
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
  progress.start();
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
    progress.update(sim.time_s(), sim.step_count() - first_step);
  }
  r.steps = sim.step_count() - first_step;
  progress.finish(sim.time_s(), r.steps);
  r.energy_residual = energy_balance(sim.energy()).relative;
  r.contact_duration_s = tracker.contact_duration_s();
  r.rebound_speed_mps = tracker.rebound_speed_mps(scene.gravity.g_mps2);
}

// One run of the ladder. Its wall and CPU time are those of the vibration only: settling (or
// loading the settled bed) is the same work at every rung and is left out.
RunRecord run_one(const Scene& base, double dt_s, std::optional<double> skin, std::uint64_t seed,
                  const ConvergeOptions& options, bool impact) {
  RunRecord r;
  r.dt_s = dt_s;
  r.seed = seed;
  Scene scene = base;
  scene.time.dt_s = dt_s;
  scene.time.dt_auto = false;
  scene.particles.seed = seed;
  std::optional<std::chrono::steady_clock::time_point> wall0;
  double cpu0 = 0;
  try {
    Simulation sim(scene, SimulationOptions{options.threads, options.allow_unstable, skin.value_or(0)});
    r.skin = sim.neighbour_skin_radii();
    prepare_bed(sim, scene, skin.has_value());
    // impact runs take milliseconds: no progress line for them
    ProgressReporter progress(choose_progress_mode(stdout, options.quiet || impact), stdout, scene.time.duration_s);
    wall0 = std::chrono::steady_clock::now();
    cpu0 = cpu_seconds();
    vibrate(sim, scene, impact, r, progress);
  } catch (const SceneError& e) {
    r.status = std::string("refused: ") + e.what();
  } catch (const StabilityError& e) {
    r.status = std::string(e.step() == 0 ? "refused: " : "stopped: ") + e.what();
  }
  if (wall0) {
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - *wall0).count();
    r.cpu_s = cpu_seconds() - cpu0;
  }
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


// The options and the scene; throws UsageError or SceneFileError.
LoadedScene check_options(const ConvergeOptions& options) {
  LoadedScene loaded = load_scene_file(resolve_scene_argument(options.scene), options.sets);
  if (options.seeds < 1) throw UsageError("--seeds must be at least 1");
  for (double dt : options.dts_s)
    if (!(dt > 0)) throw UsageError("--dt: every step must be > 0 s");
  for (double s : options.skins)
    if (!(s > 0)) throw UsageError("--skin: every skin must be > 0 (a fraction of the smallest radius)");
  const fs::path dir = options.out_dir;
  if (dir.empty()) throw UsageError("--out DIR is required");
  return loaded;
}

// --dt, or the default ladder below the scene's critical step, coarsest first; throws when
// the scene itself is refused (preflight).
std::vector<double> time_step_ladder(const Scene& scene, const ConvergeOptions& options) {
  std::vector<double> dts = options.dts_s;
  if (dts.empty()) {
    Scene probe = scene;
    probe.time.dt_auto = true;
    dts = default_dt_ladder(Simulation(probe, SimulationOptions{1, false}).time_step().critical_s);
  }
  std::sort(dts.begin(), dts.end(), std::greater<double>());
  return dts;
}

// Every (skin, dt) of the study, each run over its seeds.
std::vector<Row> run_ladder(const Scene& scene, const std::vector<double>& dts,
                            const std::vector<std::optional<double>>& skins, int seeds, bool impact,
                            const ConvergeOptions& options) {
  std::vector<Row> rows;
  for (std::size_t si = 0; si < skins.size(); ++si) {
    for (double dt : dts) {
      Row row;
      row.dt_s = dt;
      row.skin_index = si;
      row.skin = skins[si].value_or(NAN);
      for (int k = 0; k < seeds; ++k) {
        const std::uint64_t seed = scene.particles.seed + k;
        say(options, "  dt " + format_number(dt) + ", seed " + std::to_string(seed) + " ...");
        RunRecord r = run_one(scene, dt, skins[si], seed, options, impact);
        for (int repeat = 1; impact && repeat < kImpactRepeats && r.ok(); ++repeat) {
          // deterministic: the same numbers again; the fastest of the runs is its cost
          const RunRecord again = run_one(scene, dt, skins[si], seed, options, impact);
          r.wall_s = std::min(r.wall_s, again.wall_s);
          r.cpu_s = std::min(r.cpu_s, again.cpu_s);
        }
        if (r.ok()) row.skin = r.skin;
        char line[256];
        std::snprintf(line, sizeof line, "  dt %-9s skin %-5s seed %-3llu %9.3g s wall %9.3g s cpu  %s",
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
  return rows;
}

// The finest dt of the first skin; nullptr when there is none.
const Row* reference_row(const std::vector<Row>& rows) {
  const Row* reference = nullptr;
  for (const Row& r : rows)
    if (r.skin_index == 0 && (!reference || r.dt_s < reference->dt_s)) reference = &r;
  return reference;
}

void compare_with(std::vector<Row>& rows, const Row& reference, bool impact) {
  const Row ref = reference;  // rows holds it too
  for (Row& r : rows) {
    if (!r.ok) continue;
    r.residue_error = curve_error(r.residue, ref.residue);
    r.blocked_error = curve_error(r.blocked, ref.blocked);
    if (impact) {
      r.duration_error = relative_error(r.runs[0].contact_duration_s, ref.runs[0].contact_duration_s);
      r.rebound_error = relative_error(r.runs[0].rebound_speed_mps, ref.runs[0].rebound_speed_mps);
    }
  }
}

// The closing table: one line per row, the reference marked.
void print_table(const std::vector<Row>& rows, const Row* reference, bool impact, const ConvergeOptions& options) {
  for (const Row& r : rows) {
    char line[256];
    if (impact)
      std::snprintf(line, sizeof line, "dt %-9s %9.3g s  contact %-10s rebound %-10s energy %s",
                    format_number(r.dt_s).c_str(), r.wall_s, csv_number(r.duration_error).c_str(),
                    csv_number(r.rebound_error).c_str(), csv_number(r.energy_residual_max).c_str());
    else
      std::snprintf(line, sizeof line, "dt %-9s %9.3g s  residue max %-10s (floor %-10s) blocked max %-10s (floor %s)",
                    format_number(r.dt_s).c_str(), r.wall_s, csv_number(r.residue_error.max).c_str(),
                    csv_number(r.residue_error.floor_max).c_str(), csv_number(r.blocked_error.max).c_str(),
                    csv_number(r.blocked_error.floor_max).c_str());
    const std::string text = r.ok ? std::string(line) : "dt " + format_number(r.dt_s) + ": " + r.status;
    say(options, text + (&r == reference ? "  (reference)" : ""));
  }
}

}  // namespace

int converge_command(const ConvergeOptions& options) {
  LoadedScene loaded;
  std::vector<double> dts;
  std::optional<FileLock> lock;  // on --out, for the whole study
  try {
    loaded = check_options(options);
    lock.emplace(claim_output_folder(options.out_dir, options.force, "converge"));
    dts = time_step_ladder(loaded.scene, options);
  } catch (const std::exception& e) {  // SceneFileError, UsageError, the scene refused
    std::fprintf(stderr, "sievelab converge: %s\n", e.what());
    return kExitBadInput;
  }
  const fs::path dir = options.out_dir;
  const Scene& scene = loaded.scene;
  const bool impact = !scene.particle.empty();
  std::vector<std::optional<double>> skins(options.skins.begin(), options.skins.end());
  if (skins.empty()) skins.emplace_back(std::nullopt);
  const int seeds = impact ? 1 : options.seeds;
  say(options, "sievelab converge: " + scene.name + " (" + (impact ? "impact" : "screening") + ", " +
                   format_number(scene.time.duration_s) + " s" +
                   (impact ? "" : ", " + std::to_string(seeds) + " seeds") + "), " + std::to_string(dts.size()) +
                   " time steps x " + std::to_string(skins.size()) + " skins -> " + dir.string() +
                   "; times are of the vibration only (settling left out)");

  std::vector<Row> rows = run_ladder(scene, dts, skins, seeds, impact, options);
  const Row* reference = reference_row(rows);
  if (!reference || !reference->ok) {
    std::fprintf(stderr, "sievelab converge: the finest run did not complete (%s); nothing to compare with\n",
                 reference ? reference->status.c_str() : "no runs");
    return kExitStability;
  }
  compare_with(rows, *reference, impact);
  try {
    fs::create_directories(dir);
    write_csvs(dir, rows, impact, scene.output.every_s);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sievelab converge: %s\n", e.what());
    return 1;
  }
  std::string error;
  const std::string title = "Work-precision: " + scene.name + ", " + format_number(scene.time.duration_s) + " s" +
                            (impact ? "" : ", " + std::to_string(seeds) + " seeds");
  if (!write_converge_plot(rows, *reference, impact, options.plot_cpu_time, title, dir / "converge.png", &error))
    say(options, "sievelab converge: no converge.png: " + error);
  print_table(rows, reference, impact, options);
  return kExitOk;
}

}  // namespace sievelab
