#include "app/commands/run_command.hpp"

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <optional>

#include "app/cache/bed_cache.hpp"
#include "app/outputs/csv_outputs.hpp"
#include "app/commands/interrupt_guard.hpp"
#include "app/outputs/number_format.hpp"
#include "app/scene/presets.hpp"
#include "app/outputs/progress.hpp"
#include "app/commands/run_resume.hpp"
#include "app/scene/scene_file.hpp"
#include "app/outputs/summary_json.hpp"
#include "app/outputs/vtk_writer.hpp"
#include "core/io/state_file.hpp"
#include "core/sim/energy.hpp"
#include "core/sim/sample_clock.hpp"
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

// An existing non-empty folder is never written into without --force; with it, only the files
// a run writes are replaced (nothing else in the folder is touched).
void check_out_dir(const fs::path& dir, bool force) {
  if (dir.empty()) throw UsageError("--out DIR is required");
  std::error_code ec;
  if (!fs::exists(dir, ec)) return;
  if (!fs::is_directory(dir, ec)) throw UsageError("--out " + dir.string() + ": exists and is not a folder");
  if (!fs::is_empty(dir, ec) && !force)
    throw UsageError("--out " + dir.string() + ": folder is not empty; refusing to overwrite it (use --force to "
                     "replace the outputs of a previous run there)");
}

void prepare_out_dir(const fs::path& dir) {
  fs::create_directories(dir);
  for (const std::string& name : run_output_files()) fs::remove(dir / name);
}

// The CSV files of a run, written sample by sample.
class RunOutputs {
 public:
  // append: continue the files of a resumed run (cut back to its state's time by the caller)
  // cycles.csv is written anew from the periods the simulation holds (a resumed run's state
  // carries them), then a line per period as each completes.
  RunOutputs(const fs::path& dir, bool particles, bool append, const Simulation& sim)
      : timeseries_(dir / "timeseries.csv", kTimeseriesHeader, append),
        blocking_(dir / "blocking.csv", kBlockingHeader, append),
        cycles_(dir / "cycles.csv", kCyclesHeader) {
    if (particles) particles_.emplace(dir / "particles.csv", kParticlesHeader, append && fs::exists(dir / "particles.csv"));
    record_cycles(sim);
  }

  void record_cycles(const Simulation& sim) {
    const std::vector<CycleSample>& cycles = sim.cycles();
    if (cycles.size() == cycles_written_) return;
    for (; cycles_written_ < cycles.size(); ++cycles_written_) cycles_.add_line(cycles_line(cycles[cycles_written_]));
    cycles_.flush();
  }

  Sample record(Simulation& sim) {  // sample() updates the blocking map first
    Sample s = sim.sample();
    timeseries_.add_line(timeseries_line(s));
    append_blocking(blocking_, s.t_s, sim.apertures());
    if (particles_) {
      append_particles(*particles_, s.t_s, sim.particle_rows());
      particles_->flush();
    }
    blocking_.flush();
    timeseries_.flush();
    return s;
  }

 private:
  CsvFile timeseries_;
  CsvFile blocking_;
  CsvFile cycles_;
  std::size_t cycles_written_ = 0;
  std::optional<CsvFile> particles_;
};

std::string stop_text(const StabilityError& e) {
  std::string text = "stopped at step " + std::to_string(e.step());
  text += e.particle_id() >= 0 ? ", particle " + std::to_string(e.particle_id()) : ", no single particle";
  return text + ": " + e.what();
}

void note_stop(RunSummary& summary, const StabilityError& e) {
  summary.partial = true;
  summary.stopped = e.what();
  summary.stopped_step = e.step();
  summary.stopped_particle = e.particle_id();
}

// What the loop writes besides the CSV files; any may be absent.
struct LoopOutputs {
  RunOutputs& csv;
  FrameSink* frames = nullptr;
  VtkSeries* vtk = nullptr;
  Schedule* checkpoints = nullptr;
  std::function<void()> save_state;  // OUT/state.bin now
};

// Vibrates to duration_s, sampling every every_s: at the first step at or past k * every_s
// (within half a step, so that a dt dividing every_s samples exactly on the grid), or
// phase-locked after it (core/sim/sample_clock.hpp). A resumed run has its samples up to now
// already on disk, and the clock goes on from the last of them. Returns false when interrupted (Ctrl-C).
// Throws StabilityError.
bool vibrate(Simulation& sim, const Scene& scene, LoopOutputs& out, RunSummary& summary, ProgressReporter& progress,
             bool resumed) {
  const double dt_s = sim.time_step().dt_s;
  const double every_s = scene.output.every_s;
  const double end_s = scene.time.duration_s - 0.5 * dt_s;
  const std::uint64_t first_step = sim.step_count();
  const auto step_start = Clock::now();
  progress.start();
  const auto account = [&] {
    summary.steps = sim.step_count() - first_step;
    summary.total_steps = sim.step_count();
    summary.sim_time_s = sim.time_s();
    summary.step_wall_time_s = seconds_since(step_start);
  };
  const auto record = [&] {
    summary.final_sample = out.csv.record(sim);
    ++summary.samples;
  };
  const auto pictures = [&] {  // after the sample: a frame shows this step's blocking map
    if (out.frames) out.frames->after_step(sim);
    if (out.vtk) out.vtk->after_step(sim);
  };
  if (!resumed) record();  // t = 0
  pictures();
  SampleClock clock(every_s, dt_s, scene.output.phase_locked, scene.output.phase_deg);
  const std::vector<Sample>& curve = sim.curve();
  clock.sampled_at(curve.empty() ? sim.time_s() : curve.back().t_s, sim.vibration_phase_rad());
  bool recorded_last = true;
  try {
    while (sim.time_s() < end_s) {
      if (g_interrupted.load()) {
        account();
        return false;
      }
      sim.step();
      recorded_last = false;
      out.csv.record_cycles(sim);
      if (clock.due(sim.time_s(), sim.vibration_phase_rad())) {
        record();
        recorded_last = true;
        clock.sampled_at(sim.time_s(), sim.vibration_phase_rad());
      }
      pictures();
      if (out.checkpoints && out.checkpoints->due(sim.time_s())) out.save_state();
      progress.update(sim.time_s(), sim.step_count() - first_step);
    }
  } catch (const StabilityError&) {
    account();  // the summary tells how far it got
    throw;
  }
  if (!recorded_last) record();  // the end, when duration_s is not a multiple of every_s (or off phase)
  account();
  progress.finish(sim.time_s(), summary.steps);
  return true;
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

// A resumed run's files cut back to the state's time (rows after it are computed again).
void cut_outputs_to(const fs::path& dir, double t_s) {
  for (const char* name : {"timeseries.csv", "blocking.csv", "particles.csv"}) drop_rows_after(dir / name, t_s);
}

}  // namespace

int run_command(const RunOptions& options) {
  const auto start = Clock::now();
  LoadedScene loaded;
  std::unique_ptr<FrameSink> frames;
  try {
    loaded = load_scene_file(resolve_scene_argument(options.scene), options.sets);
    check_frame_options(options.frames);
    check_run_flags(options);
    if (options.resume) check_resumable(options.out_dir);
    else check_out_dir(options.out_dir, options.force);
  } catch (const std::exception& e) {  // SceneFileError, UsageError
    std::fprintf(stderr, "sievelab run: %s\n", e.what());
    return kExitBadInput;
  }
  const fs::path dir = options.out_dir;
  const std::string identity = scene_identity(loaded.scene);
  RunSummary summary;
  fill_from_scene(summary, loaded, options);
  const auto finish = [&](int status) {
    summary.wall_time_s = seconds_since(start);
    try {
      write_summary(dir / "summary.json", summary);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "sievelab run: %s\n", e.what());
      return status == kExitOk ? 1 : status;
    }
    return status;
  };

  std::optional<Simulation> sim;
  try {
    SimulationOptions sim_options;
    sim_options.threads = options.threads;
    sim_options.allow_unstable = options.allow_unstable;
    sim.emplace(loaded.scene, sim_options);
  } catch (const SceneError& e) {  // the scene is valid TOML in range but the physics cannot run it
    std::fprintf(stderr, "sievelab run: %s: %s: %s\n", loaded.where(e.key()).c_str(), e.key().c_str(), e.what());
    return kExitBadInput;
  } catch (const StabilityError& e) {  // dt above the critical step
    std::fprintf(stderr, "sievelab run: %s\n", stop_text(e).c_str());
    if (options.resume) return kExitStability;  // the stopped run's files stay as they are
    note_stop(summary, e);
    std::error_code ec;
    fs::create_directories(dir, ec);
    return finish(kExitStability);
  }
  if (options.resume) {
    try {  // a refused state changes no file of the run
      sim->load_state(dir / kStateFileName, identity);
    } catch (const StateFileError& e) {
      std::fprintf(stderr, "sievelab run: cannot resume: %s; the files in %s are unchanged\n", e.what(),
                   dir.string().c_str());
      return kExitBadInput;
    }
    summary.resumed_from_t_s = sim->time_s();
    if (sim->time_s() >= loaded.scene.time.duration_s - 0.5 * sim->time_step().dt_s) {
      std::printf("sievelab run: the run in %s is complete (t = %s s); nothing to continue (a longer "
                  "--set time.duration_s goes on from there)\n", dir.string().c_str(), short_number(sim->time_s()).c_str());
      return kExitOk;
    }
  }
  fill_from_simulation(summary, *sim);
  std::unique_ptr<VtkSeries> vtk;
  try {
    const OutputSection& o = loaded.scene.output;
    frames = make_frame_sink(options.frames, o.every_s, options.out_dir,
                             o.phase_locked ? std::optional<double>(o.phase_deg) : std::nullopt);
  } catch (const UsageError& e) {  // e.g. no GL context could be made
    std::fprintf(stderr, "sievelab run: %s\n", e.what());
    return kExitBadInput;
  }
  for (const std::string& w : summary.warnings) std::fprintf(stderr, "sievelab run: warning: %s\n", w.c_str());

  ProgressReporter progress(choose_progress_mode(stdout, options.quiet), stdout, loaded.scene.time.duration_s);
  const TimeStepReport& ts = sim->time_step();
  progress.message("sievelab run: " + loaded.scene.name + " (" + loaded.source + "), dt " + short_number(ts.dt_s) +
                   " s (critical " + short_number(ts.critical_s) + " s), " + std::to_string(sim->particle_count()) +
                   " particles, " + std::to_string(sim->threads()) + " thread(s) -> " + dir.string() +
                   (options.resume ? " (resumed at t = " + short_number(sim->time_s()) + " s)" : ""));
  const auto save_state = [&] {
    sim->save_state(dir / kStateFileName, identity);
    summary.state_saved = true;
  };
  const auto account_state = [&] {  // the summary's record of the state it ends with
    summary.state_hash = format_hex64(sim->state_hash());
    summary.samples = sim->snapshot().curve.size();
    summary.blocking = sim->blocking_summary(kBlockingSummaryWindowS);
    summary.bed_bottom = summarise_bed_bottom(sim->curve());
  };
  InterruptGuard interrupt_guard(InterruptGuard::Second::kills);
  try {
    if (options.resume) cut_outputs_to(dir, sim->time_s());
    else prepare_out_dir(dir);
    RunOutputs outputs(dir, loaded.scene.output.particles, options.resume, *sim);
    if (!options.resume) {
      const auto settle_start = Clock::now();
      const BedCache::Settled bed = BedCache(options.bed_cache_dir).settle(*sim, loaded.scene, [&] {
        progress.message(options.bed_cache_dir.empty()
                             ? "sievelab run: settling the bed on the closed shutter"
                             : "sievelab run: settling the bed on the closed shutter (once per scene: later runs with "
                               "any vibration load it from the settled-bed cache)");
      });
      summary.bed_from_cache = bed.from_cache;
      if (!bed.note.empty()) std::fprintf(stderr, "sievelab run: note: %s\n", bed.note.c_str());
      summary.settle_wall_time_s = seconds_since(settle_start);
      if (bed.from_cache)
        progress.message("sievelab run: the settled bed from the cache (" + options.bed_cache_dir + ")");
      else if (bed.settled)
        progress.message("sievelab run: bed settled in " + short_number(summary.settle_wall_time_s) + " s" +
                         (bed.stored ? ", kept in the settled-bed cache" : ""));
      write_apertures(dir / "apertures.csv", sim->apertures());
      sim->track_cycles();  // t = 0: period 0 starts now
    }
    if (!options.vtk_dir.empty())
      vtk = std::make_unique<VtkSeries>(options.vtk_dir, options.vtk_every_s > 0 ? options.vtk_every_s : loaded.scene.output.every_s,
                                        sieve_drawing_of(*sim), options.resume ? sim->time_s() : -1.0);
    Schedule checkpoints(options.checkpoint_every_s, ts.dt_s, sim->time_s());
    LoopOutputs loop{outputs, frames.get(), vtk.get(), &checkpoints, save_state};
    const bool complete = vibrate(*sim, loaded.scene, loop, summary, progress, options.resume);
    save_state();  // at the end and on Ctrl-C: a complete or interrupted run can continue
    account_state();
    if (frames) {
      frames->finish();
      summary.frames_written = frames->frames_written();
    }
    if (vtk) summary.vtk_dumps = vtk->dumps();
    summary.energy = sim->energy();
    {
      char legend[160];
      std::snprintf(legend, sizeof legend, "%s, F = %g Hz, A = %g mm, seed %llu", loaded.scene.name.c_str(),
                    loaded.scene.vibration.frequency_hz, 1e3 * loaded.scene.vibration.amplitude_m,
                    static_cast<unsigned long long>(loaded.scene.particles.seed));
      std::string plot_error;
      if (!write_run_plots(*sim, dir.string(), legend, &plot_error) && !plot_error.empty())
        progress.message("sievelab run: no plots: " + plot_error);
    }
    if (!complete) {
      summary.partial = true;
      summary.stopped = "interrupted";
      progress.message("sievelab run: interrupted at t = " + short_number(sim->time_s()) +
                       " s; the outputs so far are in " + dir.string() + " (continue with --resume)");
      return finish(kExitInterrupted);
    }
  } catch (const StabilityError& e) {
    std::fprintf(stderr, "\nsievelab run: %s\n", stop_text(e).c_str());
    note_stop(summary, e);
    summary.energy = sim->energy();  // may hold the NaN that stopped it (written as null)
    return finish(kExitStability);
  } catch (const SceneError& e) {  // found only once the bed is built (settling)
    std::fprintf(stderr, "sievelab run: %s: %s: %s\n", loaded.where(e.key()).c_str(), e.key().c_str(), e.what());
    summary.partial = true;
    summary.stopped = e.what();
    finish(kExitBadInput);
    return kExitBadInput;
  } catch (const std::exception& e) {  // I/O: a full disk, a folder that vanished
    std::fprintf(stderr, "sievelab run: %s\n", e.what());
    summary.partial = true;
    summary.stopped = e.what();
    return finish(1);
  }
  char done[160];
  std::snprintf(done, sizeof done, "sievelab run: %llu steps in %.3g s (%.0f steps/s, rtf %.3g), final residue %.4g",
                static_cast<unsigned long long>(summary.steps), summary.step_wall_time_s, summary.steps_per_second(),
                summary.real_time_factor(), summary.final_sample ? summary.final_sample->residue : 1.0);
  progress.message(done);
  if (summary.energy) {  // the run's own error beside its cost (core/sim/energy.hpp: energy_balance)
    const EnergyBalance balance = energy_balance(*summary.energy);
    progress.message("sievelab run: " + balance.message + "; wall time " + short_number(seconds_since(start)) + " s");
    if (balance.warning) {
      std::fprintf(stderr, "sievelab run: warning: %s\n", balance.message.c_str());
      summary.warnings.push_back(balance.message);
    }
  }
  return finish(kExitOk);
}

}  // namespace sievelab
