// The rows of `sievelab converge` (converge_command.hpp): one run, one (dt, skin) of the
// ladder with its runs, and the work-precision plot drawn from them.
#pragma once
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "app/commands/converge_study.hpp"

namespace sievelab {

// One simulation of the study.
struct RunRecord {
  double dt_s = 0, skin = 0;
  std::uint64_t seed = 0;
  std::string status = "ok";  // "ok", "refused: ...", "stopped: ..."
  double wall_s = 0, cpu_s = 0;
  std::uint64_t steps = 0;
  std::vector<double> residue, blocked;  // at k * every_s
  double energy_residual = NAN;           // relative (core/sim/energy.hpp)
  double contact_duration_s = NAN, rebound_speed_mps = NAN;
  bool ok() const { return status == "ok"; }
};

// One (dt, skin) of the ladder: its runs (one per seed) and their comparison with the finest.
struct Row {
  double dt_s = 0, skin = 0;
  std::size_t skin_index = 0;  // in --skin order
  std::vector<RunRecord> runs;
  bool ok = true;
  std::string status = "ok";
  double wall_s = 0, cpu_s = 0;  // mean per run
  std::uint64_t steps = 0;
  CurveStats residue, blocked;
  CurveError residue_error, blocked_error;
  double energy_residual_max = NAN;  // largest |relative residual| of its runs
  double duration_error = NAN, rebound_error = NAN;
};

// The work-precision plot: one marker per row and error kind, its dt written beside it, the
// reference's cost as a grey line. False with the reason in *error (also in a build without
// the renderer).
bool write_converge_plot(const std::vector<Row>& rows, const Row& reference, bool impact, bool cpu_time,
                         const std::string& title, const std::filesystem::path& path, std::string* error);

}  // namespace sievelab
