#include "app/commands/run_resume.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

#include "app/outputs/atomic_write.hpp"
#include "app/outputs/frame_hook.hpp"
#include "app/scene/scene_file.hpp"

namespace sievelab {

namespace fs = std::filesystem;

std::string scene_identity(const Scene& scene) {
  // time.duration_s only says where to stop, nothing of the physics: a resumed run may go on
  // past its first end (--set time.duration_s=...)
  Scene physics = scene;
  physics.time.duration_s = TimeSection{}.duration_s;
  return scene_to_toml(physics);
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

void drop_rows_after(const fs::path& csv, double t_s) {
  std::error_code ec;
  if (!fs::exists(csv, ec)) return;
  std::ifstream in(csv, std::ios::binary);
  std::string kept, line;
  bool header = true;
  while (std::getline(in, line)) {
    // a last line without its newline was cut by a crash: it is computed again
    if (in.eof()) break;
    // rows hold numbers in their shortest round-trip form (app/outputs/number_format.hpp): exact
    if (!header && std::strtod(line.c_str(), nullptr) > t_s) continue;
    if (!header && line.empty()) continue;
    kept += line;
    kept += '\n';
    header = false;
  }
  if (in.bad()) throw std::runtime_error("cannot read " + csv.string());
  in.close();
  write_file_atomically(csv, kept);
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
