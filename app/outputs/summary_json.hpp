// summary.json: what a run was and what it cost (DESIGN.md "Public contracts"), written at
// the end of every run - also of one stopped by a stability guard or by Ctrl-C.
#pragma once
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/sim/bed_bottom.hpp"
#include "core/sim/cycle_blocking.hpp"
#include "core/sim/simulation.hpp"
#include "core/sim/snapshot.hpp"

namespace sievelab {

struct RunSummary {
  std::string scene_name;
  std::string scene_source;             // the file the scene came from
  std::vector<std::string> overrides;   // the --set arguments, in order
  int threads = 0;
  double duration_s = 0;                // asked for (time.duration_s)
  double every_s = 0;
  // timing: the whole command, settling alone, and the vibration steps alone
  double wall_time_s = 0;
  double settle_wall_time_s = 0;
  bool bed_from_cache = false;          // the settled bed came from the cache (app/cache/bed_cache.hpp)
  double step_wall_time_s = 0;
  std::uint64_t steps = 0;              // steps of vibration (after settling)
  double sim_time_s = 0;                // simulated time reached
  std::uint64_t samples = 0;
  std::optional<int> frames_written;    // with --frames / --video
  std::optional<int> vtk_dumps;         // with --vtk
  // the simulation's state at the end (Simulation::state_hash, 16 hex digits): equal for a
  // resumed run and the run that never stopped
  std::string state_hash;
  std::uint64_t total_steps = 0;        // of vibration since t = 0, over every resumed part
  std::optional<double> resumed_from_t_s;  // --resume: where this part started
  bool state_saved = false;             // OUT/state.bin holds the state at sim_time_s
  std::optional<Sample> final_sample;
  std::optional<BlockingSummary> blocking;   // core/sim/cycle_blocking.hpp
  std::optional<BedBottomSummary> bed_bottom;  // core/sim/bed_bottom.hpp
  std::optional<TimeStepReport> time_step;
  std::optional<EnergyLedger> energy;
  // with --stage-times: the wall time of each stage of the vibration steps (core/sim/stage_times.hpp)
  std::optional<StageTimes> stage_times;
  std::vector<std::string> warnings;
  bool partial = false;                 // stopped before duration_s (guard or interrupt)
  std::string stopped;                  // cause; empty for a complete run
  std::optional<std::uint64_t> stopped_step;
  std::optional<long> stopped_particle;  // -1: no particle to blame

  double steps_per_second() const { return step_wall_time_s > 0 ? steps / step_wall_time_s : 0; }
  // simulated seconds per wall second of stepping (1 = real time)
  double real_time_factor() const { return step_wall_time_s > 0 ? sim_time_s / step_wall_time_s : 0; }
};

std::string summary_json_text(const RunSummary& summary);
// Written to a temporary file and renamed, so a reader never sees half a summary.
void write_summary(const std::filesystem::path& path, const RunSummary& summary);

}  // namespace sievelab
