#include "app/report/report_command.hpp"

#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <optional>
#include <nlohmann/json.hpp>

#include "app/outputs/atomic_write.hpp"
#include "app/outputs/number_format.hpp"
#include "app/outputs/output_folder.hpp"
#include "app/scene/presets.hpp"
#include "app/report/report_figures.hpp"
#include "app/report/report_html.hpp"
#include "app/report/report_labels.hpp"
#include "app/report/report_snapshot.hpp"
#include "app/commands/run_command.hpp"
#include "app/scene/scene_file.hpp"
#include "app/scene/scene_keys.hpp"
#include "app/sweep/sweep_command.hpp"
#include "core/sim/snapshot.hpp"

namespace sievelab {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kLabel = "sievelab report";

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  return text;
}

std::string value_text(const KeyValue& value) {
  if (const auto* b = std::get_if<bool>(&value)) return *b ? "true" : "false";
  if (const auto* i = std::get_if<std::int64_t>(&value)) return std::to_string(*i);
  if (const auto* d = std::get_if<double>(&value)) return format_number(*d);
  return std::get<std::string>(value);
}

double number_or_nan(const json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : NAN;
}

ReportRun read_run(const json& entry, const fs::path& sweep_dir) {
  ReportRun r;
  r.seed = entry.at("seed").get<std::uint64_t>();
  r.status = entry.value("status", "");
  std::ifstream in(sweep_dir / entry.at("dir").get<std::string>() / "summary.json");
  if (!in) {
    if (r.status == "pending") r.status = "not run";
    return r;
  }
  try {
    const json s = json::parse(in);
    r.finished = !s.value("partial", true);
    if (r.status == "pending") r.status = r.finished ? "ok" : "partial";
    r.wall_time_s = number_or_nan(s, "wall_time_s");
    r.step_wall_time_s = number_or_nan(s, "step_wall_time_s");
    r.steps_per_second = number_or_nan(s, "steps_per_second");
    r.real_time_factor = number_or_nan(s, "real_time_factor");
    r.dt_s = number_or_nan(s, "dt_s");
    if (s.contains("critical_time_step") && s["critical_time_step"].is_object())
      r.critical_s = number_or_nan(s["critical_time_step"], "critical_s");
    r.threads = s.value("threads", 0);
  } catch (const std::exception& e) {
    r.status += std::string(" (summary.json: ") + e.what() + ")";
  }
  return r;
}

std::string preset_description(const std::string& scene) {
  for (const Preset& p : list_presets())
    if (p.name == scene || p.path == fs::path(scene)) return p.description;
  return "";
}

// Everything of one point but its pictures.
ReportPoint read_point(const json& point, const json& sweep, const fs::path& sweep_dir, LoadedScene& loaded,
                       std::vector<std::string>& notes) {
  ReportPoint p;
  p.name = point.at("name").get<std::string>();
  p.scene = point.at("scene").get<std::string>();
  p.sets = point.at("sets").get<std::vector<std::string>>();
  p.label = point_label(p.sets, p.name);
  // A sweep's points share one scene: each is told apart by its own values.
  p.description = p.sets.empty() ? preset_description(p.scene) : p.scene + " with " + p.label;
  for (const std::string& s : sweep.at("sets").get<std::vector<std::string>>()) p.sets.push_back(s);
  for (const auto& run : point.at("runs")) p.runs.push_back(read_run(run, sweep_dir));
  try {
    loaded = load_scene_file(resolve_scene_argument(p.scene), p.sets);
    p.parameters.emplace_back("name", loaded.scene.name);
    for (const SceneKey& key : scene_keys())
      if (key.path != kSeedKey) p.parameters.emplace_back(key.path, value_text(key.get(loaded.scene)));
    p.parameters.emplace_back(kSeedKey, "one per run (see the runs)");
  } catch (const std::exception& e) {
    notes.push_back(p.name + ": its scene cannot be read now: " + e.what());
  }
  return p;
}

// The frames of the first finished run of the point (from its state.bin, else particles.csv).
void draw_frames(ReportPoint& p, const json& point, const LoadedScene& loaded, const fs::path& sweep_dir,
                 const fs::path& out, const ReportOptions& options) {
  p.frame_note = "no run of this point finished";
  for (std::size_t k = 0; k < p.runs.size(); ++k) {
    const fs::path run_dir = sweep_dir / point.at("runs")[k].at("dir").get<std::string>();
    if (!p.runs[k].finished) continue;
    Scene scene = loaded.scene;
    scene.particles.seed = p.runs[k].seed;
    Snapshot snapshot;
    std::string why;
    if (!final_snapshot(scene, run_dir, snapshot, &why)) {
      p.frame_note = why;
      continue;
    }
    const BedFrameNotes notes{options.stamp, options.key, scene.vibration.frequency_hz, scene.vibration.amplitude_m,
                              to_string(scene.mesh.kind)};
    const std::string oblique = p.name + "_oblique.png", top = p.name + "_top.png";
    if (!write_bed_frames(snapshot, notes, (out / oblique).string(), (out / top).string(), &why)) {
      p.frame_note = "rendering failed: " + why;
      return;
    }
    p.oblique_png = oblique;
    p.top_png = top;
    char note[96];
    std::snprintf(note, sizeof note, "seed %llu at t = %.3g s", static_cast<unsigned long long>(p.runs[k].seed),
                  snapshot.t_s);
    p.frame_note = note;
    return;
  }
}

std::string grid_words(const json& sweep) {
  std::string text = std::to_string(sweep.at("points").size()) + " point(s) x " +
                     std::to_string(sweep.value("seeds", 0)) + " seed(s)";
  for (const auto& a : sweep.at("axes")) {
    std::string values;
    for (const auto& v : a.at("values")) values += (values.empty() ? "" : ", ") + v.get<std::string>();
    text += "; " + a.at("key").get<std::string>() + " = " + values;
  }
  return text + ".";
}

// The PNGs the page shows, read back to be embedded in it.
void embed_images(ReportData& data, const fs::path& out) {
  std::vector<std::string> names{data.residue_png, data.blocking_png};
  for (const ReportPoint& p : data.points) names.insert(names.end(), {p.oblique_png, p.top_png});
  for (const std::string& name : names) {
    if (name.empty()) continue;
    std::ifstream in(out / name, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad() || bytes.empty()) data.notes.push_back(name + ": cannot be read back to embed it");
    else data.images[name] = std::move(bytes);
  }
}

int write_report(const fs::path& sweep_dir, const fs::path& out, const std::string& source,
                 const ReportOptions& options) {
  const bool quiet = options.quiet;
  if (const int status = aggregate_sweep(sweep_dir.string(), kLabel, true); status != kExitOk) return status;
  ReportData data;
  data.source = source;
  data.generated_utc = utc_now();
  json sweep;
  try {
    std::ifstream in(sweep_dir / "sweep.json");
    sweep = json::parse(in);
    data.curves = read_aggregate_csv(sweep_dir / "aggregate.csv");
    data.command = grid_words(sweep);
    fs::create_directories(out);
    for (const char* f : {"aggregate.csv", "sweep.json"})
      if (fs::absolute(sweep_dir) != fs::absolute(out))
        fs::copy_file(sweep_dir / f, out / f, fs::copy_options::overwrite_existing);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s: %s\n", kLabel, sweep_dir.string().c_str(), e.what());
    return 1;
  }
  const std::string scene = sweep.value("scene", "");
  data.title = "sievelab report: " + (scene.empty() ? source : scene);
  for (const auto& point : sweep.at("points")) {
    LoadedScene loaded;
    ReportPoint p = read_point(point, sweep, sweep_dir, loaded, data.notes);
    if (!p.parameters.empty()) draw_frames(p, point, loaded, sweep_dir, out, options);
    if (!quiet) std::printf("%s: %s: frames: %s\n", kLabel, p.name.c_str(), p.frame_note.c_str());
    data.points.push_back(std::move(p));
  }
  std::string error;
  std::vector<PointCurve> labelled = data.curves;  // the legends in words: "F = 20 Hz", not "frequency_hz=20"
  for (PointCurve& c : labelled)
    for (const ReportPoint& p : data.points)
      if (p.name == c.point) c.point = p.label;
  if (write_band_plot(labelled, BandQuantity::residue, "Residue of small particles", (out / "residue.png").string(),
                      &error))
    data.residue_png = "residue.png";
  else
    data.notes.push_back("residue plot: " + error);
  if (write_band_plot(labelled, BandQuantity::blocked_percent, "Mesh blocking (cf. the paper's Fig. 13)",
                      (out / "blocking.png").string(), &error))
    data.blocking_png = "blocking.png";
  else
    data.notes.push_back("blocking plot: " + error);
  for (const ReportPoint& p : data.points)
    for (const ReportRun& r : p.runs)
      if (!r.finished) data.notes.push_back(p.name + " seed " + std::to_string(r.seed) + ": " + r.status +
                                            " (left out of the curves)");
  embed_images(data, out);
  try {
    write_file_atomically(out / "index.html", report_html(data));
  } catch (const WriteError& e) {
    std::fprintf(stderr, "%s: %s\n", kLabel, e.what());
    return 1;
  }
  if (!quiet) std::printf("%s: %s\n", kLabel, (out / "index.html").string().c_str());
  return kExitOk;
}

}  // namespace

std::vector<std::string> report_scenes(const std::string& source) {
  if (fs::is_regular_file(source) || find_preset(source)) return {source};
  std::vector<std::string> scenes;
  for (const Preset& p : list_presets())
    if (p.name.rfind(source + "_", 0) == 0) scenes.push_back(p.name);
  return scenes;
}

int report_command(const ReportOptions& options) {
  if (!report_can_render()) {
    std::fprintf(stderr, "%s: needs the off-screen renderer, which this build of sievelab does not have (build with "
                 "-DSIEVELAB_BUILD_RENDER=ON and OSMesa or EGL installed)\n", kLabel);
    return kExitBadInput;
  }
  const fs::path out(options.out_dir);
  std::optional<FileLock> lock;  // on out, for the whole report
  const auto claim = [&] {
    try {
      lock.emplace(claim_output_folder(out, options.force, "report", [](const fs::path& dir) {
        return fs::exists(dir / "index.html") || fs::exists(dir / "runs");
      }));
      return true;
    } catch (const UsageError& e) {
      std::fprintf(stderr, "%s: %s\n", kLabel, e.what());
      return false;
    }
  };
  if (fs::is_directory(options.source) && fs::exists(fs::path(options.source) / "sweep.json"))
    return claim() ? write_report(options.source, out, options.source, options) : kExitBadInput;
  const std::vector<std::string> scenes = report_scenes(options.source);
  if (scenes.empty()) {
    std::fprintf(stderr, "%s: %s: not a sweep folder (no sweep.json), a figure (no preset %s_*) or a preset/scene "
                 "(see `sievelab presets`)\n", kLabel, options.source.c_str(), options.source.c_str());
    return kExitBadInput;
  }
  if (!claim()) return kExitBadInput;
  SweepPlan plan;
  plan.label = kLabel;
  plan.scene = options.source;
  plan.points = scene_points(scenes);
  plan.user_sets = options.sets;
  plan.seeds = options.seeds;
  plan.particles_of_first_seed = false;  // the frames come from each run's state.bin
  const fs::path runs = out / "runs";
  const int status = execute_sweep(plan, runs.string(), options.parallel, false, options.force, options.quiet);
  if (status == kExitInterrupted || !fs::exists(runs / "aggregate.csv")) return status;
  const int written = write_report(runs, out, options.source, options);
  return status != kExitOk ? status : written;  // a failed run is in the report, and in the status
}

}  // namespace sievelab
