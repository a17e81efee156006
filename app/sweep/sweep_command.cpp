#include "app/sweep/sweep_command.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>

#include <nlohmann/json.hpp>

#include "app/outputs/atomic_write.hpp"
#include "app/outputs/output_folder.hpp"
#include "app/scene/presets.hpp"
#include "app/commands/run_command.hpp"
#include "app/scene/scene_file.hpp"
#include "app/sweep/sweep_aggregate.hpp"
#include "app/sweep/sweep_runner.hpp"

namespace sievelab {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace {

std::string log_file(const SweepJob& job) { return job.out_dir + ".log"; }

}  // namespace

bool run_finished(const SweepJob& job) {
  std::ifstream in(fs::path(job.out_dir) / "summary.json");
  if (!in) return false;
  try {
    const auto j = nlohmann::json::parse(in);
    return !j.value("partial", true) && j.value("overrides", std::vector<std::string>{}) == job.sets;
  } catch (const std::exception&) {
    return false;
  }
}

namespace {

// Whether a sweep's folder holds an earlier sweep (continued) or only this grid's point folders
// (a sweep.json lost, runs made by hand).
HoldsOurOutputs holds_sweep(const std::vector<SweepPoint>& points) {
  return [&points](const fs::path& dir) {
    if (fs::exists(dir / "sweep.json")) return true;
    const auto ours = [&](const fs::directory_entry& e) {
      const std::string name = e.path().filename().string();
      if (name == kLockFileName || name == kOutputRecordName || name == "aggregate.csv") return true;
      for (const SweepPoint& p : points)
        if (name == p.name || name == p.name + ".log") return true;
      return false;
    };
    return std::all_of(fs::directory_iterator(dir), fs::directory_iterator(), ours);
  };
}

ordered_json sweep_json(const SweepPlan& plan, const std::vector<SweepJob>& jobs, const std::vector<JobResult>& results,
                        const std::string& dir) {
  ordered_json j;
  j["sievelab_version"] = SIEVELAB_VERSION;
  j["scene"] = plan.scene;
  j["sets"] = plan.user_sets;
  j["seeds"] = plan.seeds;
  j["axes"] = ordered_json::array();
  for (const SweepAxis& a : plan.axes) j["axes"].push_back({{"key", a.key}, {"values", a.values}});
  j["points"] = ordered_json::array();
  for (std::size_t p = 0; p < plan.points.size(); ++p) {
    ordered_json point{{"name", plan.points[p].name}, {"scene", plan.points[p].scene}, {"sets", plan.points[p].sets}};
    point["runs"] = ordered_json::array();
    for (std::size_t k = 0; k < jobs.size(); ++k) {
      if (jobs[k].point != p) continue;
      const JobResult& r = results[k];
      point["runs"].push_back({{"seed", jobs[k].seed},
                               {"dir", fs::relative(jobs[k].out_dir, dir).string()},
                               {"overrides", jobs[k].sets},
                               {"status", r.describe()},
                               {"exit_code", r.exit_code},
                               {"command", shell_command(jobs[k].argv)}});
    }
    j["points"].push_back(point);
  }
  return j;
}

void write_text(const fs::path& path, const std::string& text, bool executable = false) {
  write_file_atomically(path, text, executable);
}

// Every point's scene resolved once with its overrides: a bad key or value stops the sweep
// before any run. Returns the first point's seed (the seeds count up from it).
std::uint64_t resolve_points(const SweepPlan& plan) {
  for (const SweepAxis& a : plan.axes)
    if (a.key == kSeedKey) throw UsageError("--vary " + a.key + ": the seeds are set by --seeds");
  std::uint64_t first_seed = 1;
  for (std::size_t i = 0; i < plan.points.size(); ++i) {
    std::vector<std::string> sets = plan.points[i].sets;
    sets.insert(sets.end(), plan.user_sets.begin(), plan.user_sets.end());
    const LoadedScene loaded = load_scene_file(resolve_scene_argument(plan.points[i].scene), sets);
    if (i == 0) first_seed = loaded.scene.particles.seed;
  }
  return first_seed;
}

void write_job_files(const fs::path& dir, const std::vector<SweepJob>& jobs) {
  std::string lines;
  for (const SweepJob& job : jobs) lines += shell_command(job.argv) + "\n";
  write_text(dir / "jobs.txt", lines);
  const std::string jobs_path = shell_quote(fs::absolute(dir / "jobs.txt").string());
  write_text(dir / "slurm.sh",
             "#!/bin/bash\n"
             "# One sievelab run per array task; line N+1 of jobs.txt is task N. Submit: sbatch slurm.sh\n"
             "#SBATCH --job-name=sievelab-sweep\n"
             "#SBATCH --array=0-" + std::to_string(jobs.size() - 1) + "\n"
             "#SBATCH --cpus-per-task=1\n"
             "#SBATCH --output=slurm-%A_%a.out\n"
             "set -euo pipefail\n"
             "line=$(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" " + jobs_path + ")\n"
             "eval \"$line\"\n", true);
}

}  // namespace

int aggregate_sweep(const std::string& dir_text, const std::string& label, bool quiet) {
  const fs::path dir(dir_text);
  ordered_json sweep;
  try {
    std::ifstream in(dir / "sweep.json");
    if (!in) {
      std::fprintf(stderr, "%s: %s: no sweep.json (not a sweep folder)\n", label.c_str(), dir.string().c_str());
      return kExitBadInput;
    }
    sweep = ordered_json::parse(in);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s/sweep.json: %s\n", label.c_str(), dir.string().c_str(), e.what());
    return kExitBadInput;
  }
  try {
    std::vector<PointCurve> curves;
    int used = 0, skipped = 0;
    for (const auto& point : sweep.at("points")) {
      std::vector<Timeseries> runs;
      for (const auto& run : point.at("runs")) {
        SweepJob job;
        job.out_dir = (dir / run.at("dir").get<std::string>()).string();
        job.sets = run.at("overrides").get<std::vector<std::string>>();
        if (!run_finished(job)) {  // only whole runs: a partial one would bias the late times
          ++skipped;
          continue;
        }
        runs.push_back(read_timeseries(fs::path(job.out_dir) / "timeseries.csv"));
        ++used;
      }
      curves.push_back(PointCurve{point.at("name").get<std::string>(), aggregate_seeds(runs)});
    }
    write_aggregate_csv(dir / "aggregate.csv", curves);
    if (!quiet)
      std::printf("%s: aggregate of %d finished run(s) -> %s%s\n", label.c_str(), used,
                  (dir / "aggregate.csv").string().c_str(),
                  skipped ? (" (" + std::to_string(skipped) + " unfinished left out)").c_str() : "");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", label.c_str(), e.what());
    return 1;
  }
  return kExitOk;
}

int execute_sweep(const SweepPlan& plan, const std::string& dir_text, int parallel, bool emit_jobs, bool force,
                  bool quiet) {
  const fs::path dir = fs::absolute(dir_text);
  JobSettings settings;
  std::optional<FileLock> lock;  // on dir, for the whole sweep
  try {
    if (plan.seeds < 1) throw UsageError("--seeds must be at least 1");
    if (parallel < 1) throw UsageError("-j must be at least 1");
    const std::uint64_t first_seed = resolve_points(plan);
    lock.emplace(claim_output_folder(dir, force, "sweep", holds_sweep(plan.points)));
    for (int k = 0; k < plan.seeds; ++k) settings.seeds.push_back(first_seed + k);
  } catch (const std::exception& e) {  // SceneFileError, UsageError
    std::fprintf(stderr, "%s: %s\n", plan.label.c_str(), e.what());
    return kExitBadInput;
  }
  settings.executable = own_executable();
  settings.sweep_dir = dir.string();
  settings.user_sets = plan.user_sets;
  settings.particles_of_first_seed = plan.particles_of_first_seed;
  std::vector<SweepPoint> points = plan.points;
  for (SweepPoint& p : points)  // a scene file is found from anywhere (jobs.txt, Slurm)
    if (fs::exists(p.scene)) p.scene = fs::absolute(p.scene).string();
  const std::vector<SweepJob> jobs = make_jobs(points, settings);
  try {  // every command must fit on one shell line (jobs.txt, slurm.sh, sweep.json)
    for (const SweepJob& job : jobs) shell_command(job.argv);
    shell_quote(dir.string());
  } catch (const UsageError& e) {
    std::fprintf(stderr, "%s: %s\n", plan.label.c_str(), e.what());
    return kExitBadInput;
  }
  std::vector<JobResult> results(jobs.size());
  try {
    write_text(dir / "sweep.json", sweep_json(plan, jobs, results, dir.string()).dump(2) + "\n");
    if (emit_jobs) {
      write_job_files(dir, jobs);
      if (!quiet)
        std::printf("%s: %zu runs in %s/jobs.txt. Run them with\n  parallel -j N < %s/jobs.txt\n"
                    "or on Slurm with\n  sbatch %s/slurm.sh\nthen aggregate with\n  sievelab sweep --aggregate %s\n",
                    plan.label.c_str(), jobs.size(), dir.c_str(), dir.c_str(), dir.c_str(), dir.c_str());
      return kExitOk;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", plan.label.c_str(), e.what());
    return 1;
  }
  if (!quiet)
    std::printf("%s: %zu point(s) x %d seed(s) = %zu runs, %d at a time -> %s\n", plan.label.c_str(),
                plan.points.size(), plan.seeds, jobs.size(), parallel, dir.c_str());
  RunnerSettings runner;
  runner.parallel = parallel;
  runner.quiet = quiet;
  runner.label = plan.label;
  runner.log_path = log_file;
  if (!force) runner.already_done = run_finished;
  bool interrupted = false;
  results = run_jobs(jobs, runner, interrupted);
  try {
    write_text(dir / "sweep.json", sweep_json(plan, jobs, results, dir.string()).dump(2) + "\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", plan.label.c_str(), e.what());
    return 1;
  }
  const int aggregated = aggregate_sweep(dir.string(), plan.label, quiet);
  int status = kExitOk;
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    const JobResult& r = results[k];
    if (r.state != JobResult::State::failed && r.state != JobResult::State::interrupted) continue;
    std::fprintf(stderr, "%s: %s: %s (see %s)\n", plan.label.c_str(), jobs[k].out_dir.c_str(), r.describe().c_str(),
                 log_file(jobs[k]).c_str());
    if (status == kExitOk) status = r.exit_code > 0 ? r.exit_code : 1;
  }
  if (interrupted) {
    std::fprintf(stderr, "%s: interrupted; the finished runs are kept in %s\n", plan.label.c_str(), dir.c_str());
    return kExitInterrupted;
  }
  return status != kExitOk ? status : aggregated;
}

int sweep_command(const SweepOptions& options) {
  if (!options.aggregate_dir.empty()) return aggregate_sweep(options.aggregate_dir, "sievelab sweep", options.quiet);
  SweepPlan plan;
  plan.scene = options.scene;
  try {
    if (options.scene.empty() || options.out_dir.empty())
      throw UsageError("expected SCENE and --out DIR (or --aggregate DIR)");
    for (const std::string& v : options.vary) plan.axes.push_back(parse_vary(v));
  } catch (const UsageError& e) {
    std::fprintf(stderr, "sievelab sweep: %s\n", e.what());
    return kExitBadInput;
  }
  plan.points = expand_grid(options.scene, plan.axes);
  plan.user_sets = options.sets;
  plan.seeds = options.seeds;
  return execute_sweep(plan, options.out_dir, options.parallel, options.emit_jobs, options.force, options.quiet);
}

}  // namespace sievelab
