#include "app/commands/run_loop.hpp"

#include <chrono>

#include "app/commands/interrupt_guard.hpp"
#include "app/outputs/number_format.hpp"
#include "app/outputs/output_folder.hpp"
#include "core/sim/sample_clock.hpp"

namespace sievelab {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

fs::path RunOutputs::recorded(const fs::path& dir, const std::string& name) {
  record_outputs(dir, {name});
  return dir / name;
}

fs::path RunOutputs::rewritten(const fs::path& dir, const std::string& name) {
  fs::remove(dir / name);  // a resumed run writes it anew, whole, from the state
  return recorded(dir, name);
}

RunOutputs::RunOutputs(const fs::path& dir, bool particles, bool append, const Simulation& sim)
    : timeseries_(recorded(dir, "timeseries.csv"), kTimeseriesHeader, append),
      blocking_(recorded(dir, "blocking.csv"), kBlockingHeader, append),
      cycles_(rewritten(dir, "cycles.csv"), kCyclesHeader) {
  record_cycles(sim);
  if (!particles) return;
  const bool continued = append && fs::exists(dir / "particles.csv");
  particles_.emplace(recorded(dir, "particles.csv"), kParticlesHeader, continued);
}

void RunOutputs::record_cycles(const Simulation& sim) {
  const std::vector<CycleSample>& cycles = sim.cycles();
  if (cycles.size() == cycles_written_) return;
  for (; cycles_written_ < cycles.size(); ++cycles_written_) cycles_.add_line(cycles_line(cycles[cycles_written_]));
  cycles_.flush();
}

Sample RunOutputs::record(Simulation& sim) {
  Sample s = sim.sample();
  s.t_s = round_to_resolution(s.t_s, sim.time_step().dt_s);  // on the step grid: 0.03, not 0.029999999999998948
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
    summary.step_wall_time_s = std::chrono::duration<double>(Clock::now() - step_start).count();
    if (summary.stage_times) summary.stage_times = sim.stage_times();
  };
  if (summary.stage_times) {  // asked for (--stage-times): the vibration steps of this part only
    sim.reset_stage_times();
    sim.time_stages(true);
  }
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
  // the sampling clock: the time grid, or phase-locked after it (core/sim/sample_clock.hpp); a
  // resumed run's clock goes on from its last sample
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
  if (!recorded_last) record();  // the end, when duration_s is not a multiple of every_s
  account();
  progress.finish(sim.time_s(), summary.steps);
  return true;
}

}  // namespace sievelab
