#include "app/reproduce/reproduce_command.hpp"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app/commands/run_command.hpp"
#include "app/outputs/atomic_write.hpp"
#include "app/reproduce/findings_eval.hpp"
#include "app/scene/presets.hpp"
#include "app/scene/scene_file.hpp"
#include "app/sweep/sweep_command.hpp"

namespace sievelab {

namespace fs = std::filesystem;

namespace {

constexpr const char* kLabel = "sievelab reproduce";

std::vector<const Finding*> chosen_findings(const std::vector<std::string>& ids) {
  std::vector<const Finding*> out;
  if (ids.empty())
    for (const Finding& f : paper_findings()) out.push_back(&f);
  for (const std::string& id : ids) {
    const Finding* f = find_finding(id);
    if (!f) throw UsageError("unknown finding '" + id + "' (findings: " + finding_ids() + ")");
    out.push_back(f);
  }
  return out;
}

// Every preset's scene with the overrides, before anything runs (a bad --set is exit 2).
void check_scenes(const std::vector<std::string>& presets, const std::vector<std::string>& sets) {
  for (const std::string& p : presets) load_scene_file(resolve_scene_argument(p), sets);
}

std::string utc_now() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M UTC", std::gmtime(&t));
  return text;
}

// The finished runs of each preset, as DIR/sweep.json lists them.
RunsByPreset finished_runs(const fs::path& dir, std::map<std::string, int>& finished) {
  RunsByPreset runs;
  std::ifstream in(dir / "sweep.json");
  if (!in) return runs;
  const auto sweep = nlohmann::json::parse(in);
  for (const auto& point : sweep.at("points")) {
    const std::string name = point.at("name").get<std::string>();
    std::vector<RunData>& mine = runs[name];
    for (const auto& run : point.at("runs")) {
      SweepJob job;
      job.out_dir = (dir / run.at("dir").get<std::string>()).string();
      job.sets = run.at("overrides").get<std::vector<std::string>>();
      if (run_finished(job)) mine.push_back(read_run(job.out_dir));
    }
    finished[name] = static_cast<int>(mine.size());
  }
  return runs;
}

std::string command_text(const ReproduceOptions& o) {
  std::string out = "sievelab reproduce";
  for (const std::string& f : o.findings) out += " " + f;
  out += " --seeds " + std::to_string(o.seeds) + " -j " + std::to_string(o.parallel);
  for (const std::string& s : o.sets) out += " --set " + s;
  return out + " --out " + o.out_dir;
}

int write_tables(const ReproduceOptions& o, const std::vector<const Finding*>& findings) {
  const fs::path dir = fs::absolute(o.out_dir);
  FindingsReport report;
  report.command = command_text(o);
  report.sets = o.sets;
  report.seeds = o.seeds;
  report.generated_utc = utc_now();
  try {
    const RunsByPreset runs = finished_runs(dir, report.finished);
    for (const Finding* f : findings) {
      report.results.push_back(judge_finding(*f, runs));
      if (!o.quiet)
        std::printf("%s: %-9s %s\n", kLabel, f->id.c_str(), to_string(report.results.back().verdict));
    }
    write_file_atomically(dir / "findings.md", findings_markdown(report));
    write_file_atomically(dir / "findings.html", findings_html(report));
    write_file_atomically(dir / "findings.json", findings_json(report));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", kLabel, e.what());
    return 1;
  }
  if (!o.quiet) std::printf("%s: findings -> %s\n", kLabel, (dir / "findings.md").c_str());
  return kExitOk;
}

int list_findings(const std::vector<const Finding*>& findings) {
  for (const Finding* f : findings) {
    std::printf("%-9s %s: %s\n", f->id.c_str(), f->figure.c_str(), f->paper.c_str());
    for (const std::string& p : presets_of({f})) std::printf("          %s\n", p.c_str());
  }
  return kExitOk;
}

}  // namespace

int reproduce_command(const ReproduceOptions& o) {
  std::vector<const Finding*> findings;
  SweepPlan plan;
  try {
    findings = chosen_findings(o.findings);
    if (o.list) return list_findings(findings);
    if (o.seeds < 1) throw UsageError("--seeds must be at least 1 (got " + std::to_string(o.seeds) + ")");
    if (o.parallel < 1) throw UsageError("-j must be at least 1 (got " + std::to_string(o.parallel) + ")");
    if (o.out_dir.empty()) throw UsageError("expected --out DIR");
    const std::vector<std::string> presets = presets_of(findings);
    check_scenes(presets, o.sets);
    plan.points = scene_points(presets);
  } catch (const std::exception& e) {  // UsageError, SceneFileError
    std::fprintf(stderr, "%s: %s\n", kLabel, e.what());
    return kExitBadInput;
  }
  plan.label = kLabel;
  plan.user_sets = o.sets;
  plan.seeds = o.seeds;
  // --judge-only: the sweep's files (sweep.json, jobs.txt) written, nothing run
  const int ran = execute_sweep(plan, o.out_dir, o.parallel, o.judge_only, o.force && !o.judge_only,
                                o.quiet || o.judge_only);
  if (!fs::exists(fs::path(o.out_dir) / "sweep.json")) return ran;  // refused before any run
  const int written = write_tables(o, findings);
  return ran != kExitOk ? ran : written;
}

}  // namespace sievelab
