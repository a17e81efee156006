// The vibrating part of `sievelab run`: the loop that steps the simulation to time.duration_s
// and writes the samples (the CSV files), the pictures and the checkpoints as it goes.
#pragma once
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "app/outputs/csv_outputs.hpp"
#include "app/outputs/frame_hook.hpp"
#include "app/outputs/progress.hpp"
#include "app/outputs/summary_json.hpp"
#include "app/outputs/vtk_writer.hpp"
#include "app/commands/run_resume.hpp"
#include "core/sim/simulation.hpp"

namespace sievelab {

// The CSV files of a run, written sample by sample; each file is entered in the folder's record of
// what runs wrote (app/outputs/output_folder.hpp) before it is created.
class RunOutputs {
 public:
  // append: continue the files of a resumed run (cut back to its state's time by the caller)
  // cycles.csv is written anew from the periods the simulation holds (a resumed run's state
  // carries them), then a line per period as each completes.
  RunOutputs(const std::filesystem::path& dir, bool particles, bool append, const Simulation& sim);
  Sample record(Simulation& sim);  // sample() updates the blocking map first
  void record_cycles(const Simulation& sim);

 private:
  // dir / name, entered in the folder's record of what runs wrote (app/outputs/output_folder.hpp)
  static std::filesystem::path recorded(const std::filesystem::path& dir, const std::string& name);
  // the same, the file removed first (it is written whole from the simulation's state)
  static std::filesystem::path rewritten(const std::filesystem::path& dir, const std::string& name);
  CsvFile timeseries_;
  CsvFile blocking_;
  CsvFile cycles_;
  std::size_t cycles_written_ = 0;
  std::optional<CsvFile> particles_;
};

// What the loop writes besides the CSV files; any may be absent.
struct LoopOutputs {
  RunOutputs& csv;
  FrameSink* frames = nullptr;
  VtkSeries* vtk = nullptr;
  Schedule* checkpoints = nullptr;
  std::function<void()> save_state;  // OUT/state.bin now
};

// Vibrates to duration_s, sampling every every_s: at the first step at or past k * every_s
// (within half a step, so that a dt dividing every_s samples exactly on the grid). A resumed
// run has its samples up to now already on disk. Returns false when interrupted (Ctrl-C).
// Throws StabilityError.
bool vibrate(Simulation& sim, const Scene& scene, LoopOutputs& out, RunSummary& summary, ProgressReporter& progress,
             bool resumed);

}  // namespace sievelab
