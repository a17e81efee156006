#include "app/commands/run_resume.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

#include "app/outputs/atomic_write.hpp"
#include "app/outputs/csv_outputs.hpp"
#include "app/outputs/number_format.hpp"
#include "app/outputs/frame_hook.hpp"
#include "app/scene/scene_file.hpp"

namespace sievelab {

namespace fs = std::filesystem;

std::string scene_identity(const Scene& scene) {
  // time.duration_s only says where to stop, nothing of the physics: a resumed run may go on
  // past its first end (--set time.duration_s=...)
  Scene physics = scene;
  physics.time.duration_s = TimeSection{}.duration_s;
  std::string text = scene_to_toml(physics);
  text.shrink_to_fit();  // held for the whole run: a large bed's text is tens of MB
  return text;
}

void check_resumable(const fs::path& dir) {
  std::error_code ec;
  if (dir.empty()) throw UsageError("--resume needs --out DIR, the folder of the run to continue");
  if (!fs::is_regular_file(dir / kStateFileName, ec))
    throw UsageError("--resume: " + (dir / kStateFileName).string() + " does not exist (a run writes it at its end, "
                     "on Ctrl-C and at each --checkpoint-every); nothing to continue");
  if (!fs::is_regular_file(dir / "timeseries.csv", ec))
    throw UsageError("--resume: " + (dir / "timeseries.csv").string() + " does not exist; the state has no run to "
                     "continue");
}

namespace {

// A CSV file's header and the rows whose first field (t_s) is at most t_s. Numbers are in
// their shortest round-trip form (app/outputs/number_format.hpp), so the comparison is exact.
struct KeptRows {
  std::string header;
  std::vector<std::string> rows;
};

KeptRows rows_up_to(const fs::path& csv, double t_s) {
  std::ifstream in(csv, std::ios::binary);
  KeptRows kept;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (in.eof()) break;  // a last line without its newline was cut by a crash: computed again
    if (header) {
      kept.header = line;
      header = false;
      continue;
    }
    if (line.empty() || std::strtod(line.c_str(), nullptr) > t_s) continue;
    kept.rows.push_back(line);
  }
  if (in.bad()) throw std::runtime_error("cannot read " + csv.string());
  return kept;
}

double row_time(const std::string& row) { return std::strtod(row.c_str(), nullptr); }

// Rows of the last sample's time t_s in a file written once per sample: want of them.
void check_last_sample_rows(const fs::path& csv, double last_t_s, double state_t_s, int want) {
  std::error_code ec;
  if (!fs::exists(csv, ec)) return;
  const KeptRows kept = rows_up_to(csv, state_t_s);
  int have = 0;
  for (auto row = kept.rows.rbegin(); row != kept.rows.rend() && row_time(*row) == last_t_s; ++row) ++have;
  const bool ends_earlier = !kept.rows.empty() && row_time(kept.rows.back()) < last_t_s && want > 0;
  if (have != want || ends_earlier)
    throw UsageError("cannot resume: " + csv.string() + " holds " + std::to_string(have) + " row(s) at t = " +
                     format_number(last_t_s) + " s, the saved state's last sample, where the run wrote " +
                     std::to_string(want) + " (the file was cut or edited); the files in " +
                     csv.parent_path().string() + " are unchanged (start the run anew with --force)");
}

}  // namespace

void drop_rows_after(const fs::path& csv, double t_s) {
  std::error_code ec;
  if (!fs::exists(csv, ec)) return;
  const KeptRows kept = rows_up_to(csv, t_s);
  std::string text = kept.header + "\n";
  for (const std::string& row : kept.rows) text += row + "\n";
  write_file_atomically(csv, text);
}

bool check_outputs_against_state(const fs::path& dir, const std::vector<Sample>& state_curve, double state_t_s,
                                 double dt_s) {
  if (state_curve.empty()) return false;
  // the rows hold times rounded to the step's resolution (app/commands/run_loop.cpp)
  std::vector<Sample> curve = state_curve;
  for (Sample& s : curve) s.t_s = round_to_resolution(s.t_s, dt_s);
  const double t_s = round_to_resolution(state_t_s, dt_s);
  const Sample& last = curve.back();
  check_last_sample_rows(dir / "blocking.csv", last.t_s, t_s, last.blocked_apertures);
  check_last_sample_rows(dir / "particles.csv", last.t_s, t_s, last.particles_left);
  const KeptRows kept = rows_up_to(dir / "timeseries.csv", t_s);
  bool whole = kept.header == kTimeseriesHeader && kept.rows.size() == curve.size();
  for (std::size_t k = 0; whole && k < curve.size(); ++k) whole = kept.rows[k] == timeseries_line(curve[k]);
  if (whole) return false;
  std::string text = std::string(kTimeseriesHeader) + "\n";
  for (const Sample& sample : curve) text += timeseries_line(sample) + "\n";
  write_file_atomically(dir / "timeseries.csv", text);
  return true;
}

Schedule::Schedule(double every_s, double dt_s, double now_s)
    : every_s_(every_s), half_dt_s_(0.5 * dt_s),
      next_s_(every_s > 0 ? (std::floor((now_s + half_dt_s_) / every_s) + 1) * every_s : 0) {}

bool Schedule::due(double t_s) {
  if (every_s_ <= 0 || t_s < next_s_ - half_dt_s_) return false;
  next_s_ = (std::floor((t_s + half_dt_s_) / every_s_) + 1) * every_s_;
  return true;
}

}  // namespace sievelab
