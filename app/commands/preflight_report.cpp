#include "app/commands/preflight_report.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "app/commands/run_command.hpp"
#include "core/sim/memory_estimate.hpp"
#include "core/util/number_text.hpp"

namespace sievelab {

namespace {

std::optional<std::uint64_t> read_number(const std::string& path) {
  std::ifstream in(path);
  std::string word;
  if (!(in >> word) || word == "max") return std::nullopt;
  try {
    return std::stoull(word);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

std::optional<std::uint64_t> mem_available_bytes() {
  std::ifstream in("/proc/meminfo");
  std::string name, unit;
  std::uint64_t kib = 0;
  while (in >> name >> kib >> unit)
    if (name == "MemAvailable:") return kib * 1024;
  return std::nullopt;
}

// What the process's cgroup still allows (its own group's limit; a parent's tighter limit
// shows in MemAvailable only when it is the machine's).
std::optional<std::uint64_t> cgroup_room_bytes() {
  std::ifstream in("/proc/self/cgroup");
  std::string line;
  while (std::getline(in, line)) {
    const auto colon = line.find(':'), second = line.find(':', colon + 1);
    if (colon == std::string::npos || second == std::string::npos) continue;
    const std::string controllers = line.substr(colon + 1, second - colon - 1), path = line.substr(second + 1);
    std::optional<std::uint64_t> limit, usage;
    if (controllers.empty()) {  // v2
      limit = read_number("/sys/fs/cgroup" + path + "/memory.max");
      usage = read_number("/sys/fs/cgroup" + path + "/memory.current");
    } else if (controllers.find("memory") != std::string::npos) {  // v1
      limit = read_number("/sys/fs/cgroup/memory" + path + "/memory.limit_in_bytes");
      usage = read_number("/sys/fs/cgroup/memory" + path + "/memory.usage_in_bytes");
    }
    if (limit && *limit < (std::uint64_t{1} << 60)) return *limit > usage.value_or(0) ? *limit - usage.value_or(0) : 0;
  }
  return std::nullopt;
}

// The refusal of a scene that needs more memory than there is, or nothing.
std::optional<std::string> memory_refusal(const LoadedScene& loaded) {
  const std::uint64_t available = available_memory_bytes();
  const MemoryEstimate need = estimate_memory(loaded.scene);
  if (available == 0 || need.bytes <= available) return std::nullopt;
  const double per_particle = need.particles ? static_cast<double>(need.bytes) / static_cast<double>(need.particles) : 0;
  std::ostringstream os;
  const bool explicit_bed = !loaded.scene.particle.empty();
  const std::string key = explicit_bed ? "particle" : "particles.small_count";
  os << loaded.where(key) << ": " << key << ": the scene needs more memory than this machine has: " << need.describe()
     << ", and " << available << " bytes (" << static_cast<double>(available) / (1024.0 * 1024 * 1024)
     << " GiB) are available (MemAvailable, the cgroup's memory limit and ulimit -v); at about " << static_cast<long>(per_particle)
     << " bytes per particle, at most " << static_cast<unsigned long long>(per_particle > 0 ? available / per_particle : 0)
     << " particles fit (particles.small_count + particles.large_count, or fewer [[particle]])";
  return os.str();
}

// A line every second while a bed is placed (a large bed takes seconds to minutes).
class PlacementLine {
 public:
  explicit PlacementLine(bool quiet) : quiet_(quiet) {}
  void operator()(const BedProgress& p) {
    const auto now = std::chrono::steady_clock::now();
    const double since_s = std::chrono::duration<double>(now - start_).count();
    if (quiet_ || (p.placed < p.total && since_s - last_s_ < 1.0) || (p.placed == p.total && !shown_)) return;
    last_s_ = since_s;
    shown_ = true;
    const double eta_s = p.placed > 0 ? since_s * static_cast<double>(p.total - p.placed) / static_cast<double>(p.placed) : 0;
    std::fprintf(stderr, "placing the bed: %zu of %zu particles (%.0f%%), %.0f s, ETA %.0f s\n", p.placed, p.total,
                 p.total ? 100.0 * static_cast<double>(p.placed) / static_cast<double>(p.total) : 100.0, since_s, eta_s);
  }

 private:
  bool quiet_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  double last_s_ = 0;
};

}  // namespace

// What the address-space limit (ulimit -v) leaves beyond the process's present size.
std::optional<std::uint64_t> address_space_room_bytes() {
  rlimit limit{};
  if (getrlimit(RLIMIT_AS, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY) return std::nullopt;
  std::ifstream in("/proc/self/statm");
  std::uint64_t pages = 0;
  in >> pages;
  const std::uint64_t size = pages * static_cast<std::uint64_t>(sysconf(_SC_PAGESIZE));
  return limit.rlim_cur > size ? limit.rlim_cur - size : 0;
}

std::uint64_t available_memory_bytes() {
  std::uint64_t room = 0;  // 0: unknown
  for (const auto& bound : {mem_available_bytes(), cgroup_room_bytes(), address_space_room_bytes()})
    if (bound) room = room == 0 ? std::max<std::uint64_t>(*bound, 1) : std::min(room, std::max<std::uint64_t>(*bound, 1));
  return room;
}

std::string stop_text(const StabilityError& e) {
  std::string text = "stopped at step " + std::to_string(e.step());
  text += e.particle_id() >= 0 ? ", particle " + std::to_string(e.particle_id()) : ", no single particle";
  return text + ": " + e.what();
}

std::string auto_time_step_text(const TimeStepReport& ts) {
  if (!ts.dt_auto) return {};
  const TimeStepReport::Auto& a = ts.auto_step;
  return "time.dt_s = \"auto\" picked " + number_text(ts.dt_s) + " s (critical step " + number_text(ts.critical_s) +
         " s): its worst impact of " + std::to_string(a.kinds) +
         " kinds of contact (" + a.worst_kind + ") errs by " + number_text(a.restitution_error) + " in restitution, " +
         number_text(100 * a.duration_error) + "% in duration, " + number_text(a.tangential_error) +
         " in tangential rebound (" + number_text(100 * a.margin_energy_error) + "% in energy at twice the dt); bound by " +
         a.binding + " (" + std::to_string(a.probe_steps) + " impact steps measured)";
}

std::string scene_error_text(const LoadedScene& loaded, const SceneError& e) {
  return loaded.where(e.key()) + ": " + e.key() + ": " + e.what();
}

BuiltSimulation build_simulation(const LoadedScene& loaded, const SimulationOptions& options, bool quiet) {
  BuiltSimulation out;
  if (auto refusal = memory_refusal(loaded)) {
    out.status = kExitBadInput;
    out.message = *refusal;
    return out;
  }
  PlacementLine placement(quiet);
  try {
    out.sim.emplace(loaded.scene, options, [&](const BedProgress& p) { placement(p); });
  } catch (const SceneError& e) {  // the scene is valid TOML in range but the physics cannot run it
    out.status = kExitBadInput;
    out.message = scene_error_text(loaded, e);
  } catch (const StabilityError& e) {  // dt above the critical step
    out.status = kExitStability;
    out.message = stop_text(e);
    out.stop = e;
  }
  return out;
}

}  // namespace sievelab
