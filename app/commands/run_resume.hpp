// A run that stops and continues: OUT/state.bin (core/io/state_file.hpp) is written at the end
// of a run, on Ctrl-C and every --checkpoint-every simulated seconds; `sievelab run SCENE --out
// OUT --resume` loads it and continues to time.duration_s, appending to the CSV files so that
// they end as the uninterrupted run's. The scene (with its --set overrides) must be the one the
// state was saved for: the resolved scene's TOML is the state's identity (scene_identity).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "core/model/scene.hpp"
#include "core/sim/snapshot.hpp"

namespace sievelab {

inline constexpr const char* kStateFileName = "state.bin";

// The text a state file is saved with and checked against: every key of the resolved scene but
// time.duration_s, so that a finished run can be continued further with a longer duration
// (its files then equal a longer uninterrupted run's when the first duration is a multiple of
// output.every_s; otherwise they hold one more sample, at the first end).
std::string scene_identity(const Scene& scene);

// Throws UsageError (exit 2) when dir holds no run to resume: no state file or no timeseries.csv.
void check_resumable(const std::filesystem::path& dir);

// Keeps a CSV file's header and the rows whose first field (t_s) is at most t_s: the rows a
// run wrote after its last saved state are computed again. Written to a temporary file and
// renamed. A file that does not exist is left alone. Throws std::runtime_error.
void drop_rows_after(const std::filesystem::path& csv, double t_s);

// Before a resumed run appends to its CSV files: each must end, once the rows after the state's
// time t_s are dropped, at the state's last sample (curve: the state's samples, every one the
// run wrote). timeseries.csv, which the curve holds whole, is rewritten from it when it does
// not (a note says so; returns true then); blocking.csv and particles.csv (if present) cannot
// be rebuilt: UsageError (exit 2) naming the file and what is missing, nothing changed.
// Times are compared as the rows hold them, rounded to dt_s's resolution.
bool check_outputs_against_state(const std::filesystem::path& dir, const std::vector<Sample>& curve, double t_s,
                                 double dt_s);

// Due times of a periodic action on the run's clock: every_s <= 0 never.
class Schedule {
 public:
  Schedule(double every_s, double dt_s, double now_s);
  bool due(double t_s);  // true once per interval, at the first step at or past it
 private:
  double every_s_, half_dt_s_;
  double next_s_;
};

}  // namespace sievelab
