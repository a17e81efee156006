// `sievelab sweep SCENE --vary KEY=V1,V2,... [--vary ...] --seeds N -j N --out DIR`: the
// Cartesian grid of the --vary axes times N seeds (particles.seed = the scene's seed, +1, ...),
// each point-seed a child `sievelab run` (--threads 1 --quiet) into DIR/<point>/seed-<n>/, its
// output in DIR/<point>/seed-<n>.log. Every point's scene is resolved before anything runs
// (exit 2 naming the key). Writes DIR/sweep.json (the grid and each run's status) and
// DIR/aggregate.csv (sweep_aggregate.hpp).
// --emit-jobs writes DIR/jobs.txt (one command per line) and DIR/slurm.sh instead of running;
// afterwards `sievelab sweep --aggregate DIR` writes aggregate.csv from the finished runs.
// Running the same sweep again into DIR runs only what is not finished yet (a run is finished
// when its summary.json is complete and has the same overrides); --force runs everything again.
// Exit: 0 when every run succeeded; 130 after Ctrl-C (finished runs are kept and aggregated);
// else the exit status of the first run that failed (2, 3 or 1; DESIGN.md).
#pragma once
#include <string>
#include <vector>

#include "app/sweep/sweep_grid.hpp"

namespace sievelab {

struct SweepOptions {
  std::string scene;
  std::vector<std::string> vary;  // "key=v1,v2"
  std::vector<std::string> sets;  // for every point
  int seeds = kDefaultSeeds;
  int parallel = 1;
  std::string out_dir;
  std::string aggregate_dir;      // --aggregate DIR: only aggregate an existing sweep
  bool emit_jobs = false;
  bool force = false;
  bool quiet = false;
};

int sweep_command(const SweepOptions& options);

// What `report` runs: its points (e.g. a figure's presets) over seeds, into dir.
struct SweepPlan {
  std::string label = "sievelab sweep";    // message prefix
  std::string scene;                       // the SCENE argument ("" for a list of presets)
  std::vector<SweepAxis> axes;
  std::vector<SweepPoint> points;
  std::vector<std::string> user_sets;
  int seeds = kDefaultSeeds;
  bool particles_of_first_seed = false;    // particles.csv of the first seed (report frames)
};
int execute_sweep(const SweepPlan& plan, const std::string& dir, int parallel, bool emit_jobs, bool force, bool quiet);

// A run of an earlier sweep counts when it ran to the end (its summary.json is complete) with
// exactly these overrides.
bool run_finished(const SweepJob& job);

// Re-reads DIR/sweep.json and the children's timeseries.csv; writes DIR/aggregate.csv.
// Returns the exit status (1 for I/O, 2 when DIR is not a sweep).
int aggregate_sweep(const std::string& dir, const std::string& label, bool quiet);

}  // namespace sievelab
