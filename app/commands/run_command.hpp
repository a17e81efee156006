// `sievelab run`: load a scene, settle the bed, vibrate for time.duration_s and write the
// outputs of DESIGN.md into --out DIR as the run goes; or continue a stopped run (--resume).
#pragma once
#include <string>
#include <vector>

#include "app/outputs/frame_hook.hpp"

namespace sievelab {

// Exit statuses (DESIGN.md): 0 done, 2 bad input, 3 stopped by a stability guard.
inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitStability = 3;
inline constexpr int kExitInterrupted = 130;  // SIGINT, SIGTERM, SIGHUP: outputs written, summary.json "partial"
inline constexpr int kExitWriteFailed = 1;     // a file could not be written (full disk, ...): named with its cause

struct RunOptions {
  std::string scene;                 // a scene file or a preset name
  std::vector<std::string> sets;     // "section.key=value"
  int threads = 0;                   // 0: all cores
  bool allow_unstable = false;       // run a dt above the critical step (with a warning)
  bool force = false;                // write into a non-empty --out (removes only what runs wrote there)
  bool quiet = false;                // no progress output
  bool stage_times = false;          // summary.json's stage_times: wall time per stage of the step
  std::string out_dir;
  FrameOptions frames;
  // app/commands/run_resume.hpp: continue the run in out_dir from its state.bin; save it every S too
  bool resume = false;
  double checkpoint_every_s = 0;     // simulated seconds; 0: only at the end and on Ctrl-C
  // app/outputs/vtk_writer.hpp: ParaView dumps every vtk_every_s (0: output.every_s)
  std::string vtk_dir;
  double vtk_every_s = 0;
  // app/cache/bed_cache.hpp: where settled beds are kept and found again (empty: no cache). The
  // command line gives default_bed_cache_dir() unless --no-bed-cache.
  std::string bed_cache_dir;
};

// The files a run writes into its folder (--force removes those of them that the folder's record
// lists as written by a run: app/outputs/output_folder.hpp).
const std::vector<std::string>& run_output_files();

// Runs and returns the exit status; messages go to stderr, progress to stdout.
int run_command(const RunOptions& options);

}  // namespace sievelab
