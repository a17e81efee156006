#include "app/commands/run_command.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <malloc.h>
#include <optional>

#include "app/cache/bed_cache.hpp"
#include "app/outputs/output_folder.hpp"
#include "app/outputs/state_io.hpp"
#include "app/commands/interrupt_guard.hpp"
#include "app/commands/preflight_report.hpp"
#include "app/commands/run_loop.hpp"
#include "app/outputs/number_format.hpp"
#include "app/scene/presets.hpp"
#include "app/outputs/progress.hpp"
#include "app/outputs/settle_progress.hpp"
#include "app/commands/run_resume.hpp"
#include "app/scene/scene_file.hpp"
#include "app/outputs/summary_json.hpp"
#include "app/outputs/vtk_writer.hpp"
#include "app/outputs/written_files.hpp"
#include "core/io/binary_stream.hpp"
#include "core/sim/energy.hpp"
#include "core/sim/simulation.hpp"

namespace sievelab {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// summary.json's "last" blocking statistics: the periods ending in the run's last half second.
constexpr double kBlockingSummaryWindowS = 0.5;

const std::vector<std::string>& run_output_files() {
  static const std::vector<std::string> files{"timeseries.csv", "blocking.csv", "cycles.csv", "apertures.csv", "particles.csv",
                                              "summary.json", "residue.png", "blocking.png", "rel_velocity.png",
                                              kStateFileName};
  return files;
}

namespace {

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

void note_stop(RunSummary& summary, const StabilityError& e) {
  summary.partial = true;
  summary.stopped = e.what();
  summary.stopped_step = e.step();
  summary.stopped_particle = e.particle_id();
}

void fill_from_scene(RunSummary& summary, const LoadedScene& loaded, const RunOptions& options) {
  summary.scene_name = loaded.scene.name;
  summary.scene_source = loaded.source;
  summary.overrides = options.sets;
  summary.duration_s = loaded.scene.time.duration_s;
  summary.every_s = loaded.scene.output.every_s;
  summary.threads = options.threads;  // as asked; the simulation's count once it exists
}

std::string short_number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", x);
  return text;
}

void fill_from_simulation(RunSummary& summary, const Simulation& sim) {
  summary.threads = sim.threads();
  summary.time_step = sim.time_step();
  summary.warnings = sim.warnings();
}

// Flags that cannot go together with --resume, or are out of range; throws UsageError.
void check_run_flags(const RunOptions& o) {
  if (o.checkpoint_every_s < 0) throw UsageError("--checkpoint-every must be a positive number of simulated seconds");
  if (o.vtk_every_s < 0) throw UsageError("--vtk-every must be a positive number of simulated seconds");
  if (!o.resume) return;
  if (o.force) throw UsageError("--resume continues the run in --out; --force would replace it (use one of them)");
  if (o.frames.requested())
    throw UsageError("--resume does not continue PNG frames or a video (--frames, --video); --vtk dumps it does");
}

// What the stages of one run share.
struct Run {
  explicit Run(const RunOptions& o) : options(o), dir(o.out_dir) {}
  const RunOptions& options;
  const Clock::time_point start = Clock::now();
  fs::path dir;
  LoadedScene loaded;
  std::string identity;  // the state file's scene text (scene_identity)
  RunSummary summary;
  std::optional<FileLock> lock;  // on dir, from the folder's check to the end
  bool made_dir = false;         // dir did not exist before this run
  std::optional<Simulation> sim;
  std::unique_ptr<FrameSink> frames;
  std::unique_ptr<VtkSeries> vtk;

  // Writes summary.json; returns the exit status (1 when even that cannot be written).
  int finish(int status) {
    summary.wall_time_s = seconds_since(start);
    try {
      record_outputs(dir, {"summary.json"});
      write_summary(dir / "summary.json", summary);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "sievelab run: %s\n", e.what());
      return status == kExitOk ? kExitWriteFailed : status;
    }
    return status;
  }
  void save_state() {  // OUT/state.bin now
    record_outputs(dir, {kStateFileName});
    save_state_file(*sim, dir / kStateFileName, identity);
    summary.state_saved = true;
  }
  std::string where(const SceneError& e) const { return loaded.where(e.key()) + ": " + e.key() + ": " + e.what(); }
};

// Stage 1: the scene, the flags and the folder, which stays locked until the run ends. A new
// run's folder loses the outputs of the run before it (--force: only what the record lists).
// Throws SceneFileError, UsageError.
void open_run(Run& run) {
  const RunOptions& o = run.options;
  run.loaded = load_scene_file(resolve_scene_argument(o.scene), o.sets);
  check_frame_options(o.frames);
  check_run_flags(o);
  std::error_code ec;
  run.made_dir = !fs::exists(run.dir, ec);
  if (o.resume) {
    check_resumable(run.dir);
    run.lock.emplace(claim_output_folder(run.dir, false, "run", [](const fs::path&) { return true; }));
    check_resumable(run.dir);  // again, under the lock
    remove_stale_temporaries(run.dir, run_output_files());
  } else {
    run.lock.emplace(claim_output_folder(run.dir, o.force, "run"));
    remove_recorded_outputs(run.dir, run_output_files());
  }
  run.identity = scene_identity(run.loaded.scene);
  fill_from_scene(run.summary, run.loaded, o);
}

// A run refused before its first file leaves no folder behind: the one it made holds only the
// lock and the record of outputs.
void forget_new_folder(Run& run) {
  run.lock.reset();
  std::error_code ec;
  for (const char* name : {kLockFileName, kOutputRecordName}) fs::remove(run.dir / name, ec);
  fs::remove(run.dir, ec);  // only when empty
}

// Stage 2: the simulation (the bed built, not settled) after every pre-flight test that
// `check` runs too (app/commands/preflight_report.hpp); an exit status when it cannot run.
std::optional<int> make_simulation(Run& run) {
  SimulationOptions sim_options;
  sim_options.threads = run.options.threads;
  sim_options.allow_unstable = run.options.allow_unstable;
  BuiltSimulation built = build_simulation(run.loaded, sim_options, run.options.quiet);
  if (built.sim) {
    run.sim = std::move(built.sim);
    return std::nullopt;
  }
  std::fprintf(stderr, "sievelab run: %s\n", built.message.c_str());
  if (!built.stop || run.options.resume) {  // a resumed run's files stay as they are
    if (run.made_dir) forget_new_folder(run);
    return built.status;
  }
  note_stop(run.summary, *built.stop);
  return run.finish(built.status);
}

// Whether summary.json is a finished run's summary of the state with this hash.
bool summary_is_final(const fs::path& path, const std::string& state_hash) {
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return text.find("\"partial\": false") != std::string::npos &&
         text.find("\"state_hash\": \"" + state_hash + "\"") != std::string::npos;
}

// Stage 3 (--resume): the saved state, and the CSV files checked against it and cut back to
// its time; an exit status when there is nothing to continue or it cannot be.
std::optional<int> restore_run(Run& run) {
  Simulation& sim = *run.sim;
  try {  // a refused state changes no file of the run
    load_state_file(sim, run.dir / kStateFileName, run.identity);
    if (check_outputs_against_state(run.dir, sim.snapshot().curve, sim.time_s(), sim.time_step().dt_s))
      std::fprintf(stderr, "sievelab run: note: %s did not end at the saved state; rewritten from it\n",
                   (run.dir / "timeseries.csv").string().c_str());
  } catch (const StateFileError& e) {
    std::fprintf(stderr, "sievelab run: cannot resume: %s; the files in %s are unchanged\n", e.what(),
                 run.dir.string().c_str());
    return kExitBadInput;
  } catch (const UsageError& e) {  // a CSV file that does not end where the state does
    std::fprintf(stderr, "sievelab run: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {  // I/O
    std::fprintf(stderr, "sievelab run: cannot resume: %s\n", e.what());
    return 1;
  }
  run.summary.resumed_from_t_s = sim.time_s();
  // a run stopped between its last state and its summary.json is finished here (no step left)
  const bool at_end = sim.time_s() >= run.loaded.scene.time.duration_s - 0.5 * sim.time_step().dt_s;
  if (at_end && summary_is_final(run.dir / "summary.json", format_hex64(sim.state_hash()))) {
    std::printf("sievelab run: the run in %s is complete (t = %s s); nothing to continue (a longer "
                "--set time.duration_s goes on from there)\n", run.dir.string().c_str(), short_number(sim.time_s()).c_str());
    return kExitOk;
  }
  try {  // the rows after the state's time are computed again
    const double rows_t_s = round_to_resolution(sim.time_s(), sim.time_step().dt_s);  // as the rows have it
    for (const char* name : {"timeseries.csv", "blocking.csv", "particles.csv"}) drop_rows_after(run.dir / name, rows_t_s);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sievelab run: cannot resume: %s\n", e.what());
    return 1;
  }
  return std::nullopt;
}

// Stage 4: the frame sink and the opening lines; an exit status when no frames can be made.
std::optional<int> open_pictures(Run& run, ProgressReporter& progress) {
  const Scene& scene = run.loaded.scene;
  try {
    const OutputSection& o = scene.output;
    run.frames = make_frame_sink(run.options.frames, scene, run.options.out_dir,
                                 o.phase_locked ? std::optional<double>(o.phase_deg) : std::nullopt);
  } catch (const UsageError& e) {  // e.g. no GL context could be made
    std::fprintf(stderr, "sievelab run: %s\n", e.what());
    return kExitBadInput;
  }
  fill_from_simulation(run.summary, *run.sim);
  for (const std::string& w : run.summary.warnings) std::fprintf(stderr, "sievelab run: warning: %s\n", w.c_str());
  const Simulation& sim = *run.sim;
  const TimeStepReport& ts = sim.time_step();
  progress.message("sievelab run: " + scene.name + " (" + run.loaded.source + "), dt " + short_number(ts.dt_s) +
                   " s (critical " + short_number(ts.critical_s) + " s), " + std::to_string(sim.particle_count()) +
                   " particles, " + std::to_string(sim.threads()) + " thread(s) -> " + run.dir.string() +
                   (run.options.resume ? " (resumed at t = " + short_number(sim.time_s()) + " s)" : ""));
  if (const std::string dt = auto_time_step_text(ts); !dt.empty()) progress.message("sievelab run: " + dt);
  return std::nullopt;
}

// Stage 5 (a new run): the bed settled or found in the settled-bed cache, then apertures.csv;
// false when Ctrl-C or SIGTERM stopped settling (there is no t = 0 to continue from then).
bool settle_bed(Run& run, ProgressReporter& progress) {
  const std::string& cache_dir = run.options.bed_cache_dir;
  const auto settle_start = Clock::now();
  SettleReporter settle_line(choose_progress_mode(stderr, run.options.quiet), stderr);
  const BedCache::Settled bed = BedCache(cache_dir).settle(*run.sim, run.loaded.scene, [&] {
    progress.message(cache_dir.empty() ? "sievelab run: settling the bed on the closed shutter"
                                       : "sievelab run: settling the bed on the closed shutter (once per scene: later "
                                         "runs with any vibration load it from the settled-bed cache)");
  }, [&](const SettleProgress& p) {
    settle_line.update(p);
    return !g_interrupted.load();  // Ctrl-C and SIGTERM stop settling at the next step
  });
  settle_line.finish();
  RunSummary& summary = run.summary;
  if (bed.cancelled) {
    summary.partial = true;
    summary.stopped = "interrupted while settling";
    progress.message("sievelab run: interrupted while settling the bed (before t = 0): there is no state to "
                     "continue from; run again to settle it anew");
    return false;
  }
  summary.bed_from_cache = bed.from_cache;
  if (!bed.note.empty()) std::fprintf(stderr, "sievelab run: note: %s\n", bed.note.c_str());
  summary.settle_wall_time_s = seconds_since(settle_start);
  if (bed.from_cache)
    progress.message("sievelab run: the settled bed from the cache (" + cache_dir + ")");
  else if (bed.settled)
    progress.message("sievelab run: bed settled in " + short_number(summary.settle_wall_time_s) + " s" +
                     (bed.stored ? ", kept in the settled-bed cache" : ""));
  record_outputs(run.dir, {"apertures.csv"});
  write_apertures(run.dir / "apertures.csv", run.sim->apertures());
  run.sim->track_cycles();  // t = 0: period 0 starts now
  return true;
}

// Stage 6: vibrate to the end (or a Ctrl-C), then the state, the frames and the plots; false
// when interrupted. Throws StabilityError, WriteError.
bool vibrate_and_save(Run& run, RunOutputs& csv, ProgressReporter& progress) {
  Simulation& sim = *run.sim;
  const Scene& scene = run.loaded.scene;
  const RunOptions& o = run.options;
  if (!o.vtk_dir.empty())
    run.vtk = std::make_unique<VtkSeries>(o.vtk_dir, o.vtk_every_s > 0 ? o.vtk_every_s : scene.output.every_s,
                                          sieve_drawing_of(sim), o.resume ? sim.time_s() : -1.0);
  Schedule checkpoints(o.checkpoint_every_s, sim.time_step().dt_s, sim.time_s());
  LoopOutputs loop{csv, run.frames.get(), run.vtk.get(), &checkpoints, [&] { run.save_state(); }};
  if (o.stage_times) run.summary.stage_times = StageTimes{};
  const bool complete = vibrate(sim, scene, loop, run.summary, progress, o.resume);
  run.save_state();  // at the end and on Ctrl-C: a complete or interrupted run can continue
  RunSummary& summary = run.summary;
  summary.state_hash = format_hex64(sim.state_hash());
  summary.samples = sim.snapshot().curve.size();
  summary.blocking = sim.blocking_summary(kBlockingSummaryWindowS);
  summary.bed_bottom = summarise_bed_bottom(sim.curve());
  if (run.frames) {
    run.frames->finish();
    summary.frames_written = run.frames->frames_written();
  }
  if (run.vtk) summary.vtk_dumps = run.vtk->dumps();
  summary.energy = sim.energy();
  char legend[160];
  std::snprintf(legend, sizeof legend, "%s, F = %g Hz, A = %g mm, seed %llu", scene.name.c_str(),
                scene.vibration.frequency_hz, 1e3 * scene.vibration.amplitude_m,
                static_cast<unsigned long long>(scene.particles.seed));
  summary.sim_time_s = sim.time_s();
  const std::vector<Sample> curve = sim.snapshot().curve;
  const std::vector<CycleSample> cycles = sim.cycles();
  // The bed's memory goes before the plots load the GL stack (frame_hook.hpp: ~105 MB under
  // llvmpipe, most of it libLLVM's pages): the world, the state's scene text, and the freed heap
  // itself, which glibc would otherwise keep for the next allocation (malloc_trim).
  run.sim.reset();
  std::string().swap(run.identity);
  ::malloc_trim(0);
  std::string plot_error;
  record_outputs(run.dir, {"residue.png", "blocking.png", "rel_velocity.png"});
  if (!write_run_plots(curve, cycles, scene.time.duration_s, run.dir.string(), legend, &plot_error) && !plot_error.empty())
    progress.message("sievelab run: no plots: " + plot_error);
  return complete;
}

// Stage 7: the closing lines (steps, rates, the energy balance).
void report_done(Run& run, ProgressReporter& progress) {
  RunSummary& summary = run.summary;
  char done[160];
  std::snprintf(done, sizeof done, "sievelab run: %llu steps in %.3g s (%.0f steps/s, rtf %.3g), final residue %.4g",
                static_cast<unsigned long long>(summary.steps), summary.step_wall_time_s, summary.steps_per_second(),
                summary.real_time_factor(), summary.final_sample ? summary.final_sample->residue : 1.0);
  progress.message(done);
  if (!summary.energy) return;
  // the run's own error beside its cost (core/sim/energy.hpp: energy_balance)
  const EnergyBalance balance = energy_balance(*summary.energy);
  progress.message("sievelab run: " + balance.message + "; wall time " + short_number(seconds_since(run.start)) + " s");
  if (balance.warning) {
    std::fprintf(stderr, "sievelab run: warning: %s\n", balance.message.c_str());
    summary.warnings.push_back(balance.message);
  }
}

// The closing list of what the run wrote (app/outputs/written_files.hpp).
void list_written_files(const Run& run, ProgressReporter& progress) {
  const RunOptions& o = run.options;
  const fs::path frames_dir = !run.frames ? fs::path()
                              : o.frames.frames_dir.empty() ? run.dir / "frames" : fs::path(o.frames.frames_dir);
  for (const std::string& line : written_files_lines(run.dir, run_output_files(), {frames_dir, o.frames.video_file, o.vtk_dir}))
    progress.message("sievelab run: " + line);
}

}  // namespace

int run_command(const RunOptions& options) {
  // from the start: a signal while the bed is built or settles stops the run at its first step
  InterruptGuard interrupt_guard(InterruptGuard::Second::kills);
  Run run(options);
  try {
    open_run(run);
  } catch (const std::exception& e) {  // SceneFileError, UsageError
    std::fprintf(stderr, "sievelab run: %s\n", e.what());
    return kExitBadInput;
  }
  if (const auto status = make_simulation(run)) return *status;
  if (options.resume)
    if (const auto status = restore_run(run)) return *status;
  ProgressReporter progress(choose_progress_mode(stdout, options.quiet), stdout, run.loaded.scene.time.duration_s);
  if (const auto status = open_pictures(run, progress)) return *status;
  try {
    RunOutputs csv(run.dir, run.loaded.scene.output.particles, options.resume, *run.sim);
    if (!options.resume && !settle_bed(run, progress)) return run.finish(kExitInterrupted);
    if (!vibrate_and_save(run, csv, progress)) {
      run.summary.partial = true;
      run.summary.stopped = "interrupted";
      progress.message("sievelab run: interrupted at t = " + short_number(run.summary.sim_time_s) +
                       " s; the outputs so far are in " + run.dir.string() + " (continue with --resume)");
      return run.finish(kExitInterrupted);
    }
  } catch (const StabilityError& e) {
    std::fprintf(stderr, "\nsievelab run: %s\n", stop_text(e).c_str());
    if (run.summary.bed_from_cache)  // the bed it started from was not settled by this run
      std::fprintf(stderr, "sievelab run: the bed came from the settled-bed cache (%s): run with --no-bed-cache, or "
                   "delete that folder, to settle it anew\n", options.bed_cache_dir.c_str());
    note_stop(run.summary, e);
    if (run.sim) run.summary.energy = run.sim->energy();  // may hold the NaN that stopped it (written as null)
    return run.finish(kExitStability);
  } catch (const SceneError& e) {  // found only once the bed is built (settling)
    std::fprintf(stderr, "sievelab run: %s\n", run.where(e).c_str());
    run.summary.partial = true;
    run.summary.stopped = e.what();
    run.finish(kExitBadInput);
    return kExitBadInput;
  } catch (const std::exception& e) {  // I/O: a full disk, a folder that vanished
    std::fprintf(stderr, "sievelab run: %s\n", e.what());
    run.summary.partial = true;
    run.summary.stopped = e.what();
    return run.finish(kExitWriteFailed);
  }
  report_done(run, progress);
  const int status = run.finish(kExitOk);
  list_written_files(run, progress);
  return status;
}

}  // namespace sievelab

