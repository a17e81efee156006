// `sievelab converge SCENE [--dt LIST] [--seeds N] [--skin LIST] --out DIR`: what a faster run
// costs in accuracy. Runs the scene on a ladder of time steps (and neighbour-list skins), each
// for time.duration_s after settling, and reports per run its wall time and its error against
// the finest run (app/commands/converge_study.hpp says which errors). Writes into DIR:
//   converge.csv  one row per (dt, skin): cost and errors (columns in kImpactHeader /
//                 kScreeningHeader);
//   runs.csv      one row per run (each seed of a screening scene);
//   curves.csv    screening: the seed-mean residue and blocking curves with their standard errors;
//   converge.png  the work-precision plot: error against wall (or CPU) time, log-log, one marker per
//                 (dt, skin), labelled with its dt; the noise floor (screening) or the energy
//                 warning threshold (impact) drawn as lines. Needs the off-screen renderer.
// Exit status as `run`: 2 for bad input; a run refused or stopped by a guard is a row that says
// so, not a failure of the study (the finest run must succeed, else 3).
#pragma once
#include <string>
#include <vector>

#include "app/sweep/sweep_grid.hpp"

namespace sievelab {

struct ConvergeOptions {
  std::string scene;
  std::vector<std::string> sets;
  std::vector<double> dts_s;       // empty: critical x {1, 1/2, 1/4, 1/8}
  int seeds = kDefaultSeeds;       // screening scenes: particles.seed, seed + 1, ...
  std::vector<double> skins;       // neighbour skin / smallest radius; empty: the engine's (0.4)
  int threads = 0;
  bool allow_unstable = false;     // run ladder steps above the critical one (they warn)
  bool force = false;
  bool quiet = false;
  bool plot_cpu_time = false;      // x of the plot: CPU seconds per run instead of wall seconds (a shared machine)
  std::string out_dir;
};

inline constexpr const char* kImpactHeader =
    "dt_s,skin,wall_time_s,cpu_time_s,steps,status,contact_duration_s,rebound_speed_mps,energy_residual,"
    "contact_duration_error,rebound_error,energy_error";
inline constexpr const char* kScreeningHeader =
    "dt_s,skin,seeds,wall_time_s,cpu_time_s,steps,status,final_residue_mean,residue_error_max,residue_error_rms,"
    "residue_floor_max,residue_floor_rms,blocked_error_max,blocked_error_rms,blocked_floor_max,blocked_floor_rms,"
    "energy_residual_max";

int converge_command(const ConvergeOptions& options);

}  // namespace sievelab
