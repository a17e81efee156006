#include "app/cache/bed_cache.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <system_error>

#include "app/outputs/number_format.hpp"
#include "app/outputs/output_folder.hpp"
#include "app/outputs/state_io.hpp"
#include "app/commands/run_resume.hpp"
#include "core/io/binary_stream.hpp"
#include "core/sim/simulation.hpp"
#include "core/util/fnv.hpp"

namespace sievelab {

namespace fs = std::filesystem;

namespace {

// FNV-1a of this program's executable, read once: any rebuild changes it. 0 when it cannot be
// read (then the cache is not used: a bed of an unknown build could be another physics').
std::uint64_t program_fingerprint() {
  static const std::uint64_t value = [] {
    std::ifstream in("/proc/self/exe", std::ios::binary);
    if (!in) return std::uint64_t{0};
    Fnv h;
    std::vector<char> chunk(1 << 16);
    std::size_t total = 0;
    while (in) {
      in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
      const auto got = static_cast<std::size_t>(in.gcount());
      h.bytes(chunk.data(), got);
      total += got;
    }
    return total > 0 && in.eof() ? h.get() : std::uint64_t{0};
  }();
  return value;
}

}  // namespace

fs::path default_bed_cache_dir() {
  if (const char* env = std::getenv("SIEVELAB_BED_CACHE")) {
    const std::string dir = env;
    if (dir == "off" || dir.empty()) return {};
    return dir;
  }
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg == '/') return fs::path(xdg) / "sievelab" / "beds";
  if (const char* home = std::getenv("HOME"); home && *home == '/') return fs::path(home) / ".cache" / "sievelab" / "beds";
  return {};
}

std::string BedCache::key_of(const Simulation& sim, const Scene& scene) {
  // what settling never sees is left at its default (see the file's head)
  Scene bed = scene;
  bed.vibration = VibrationSection{};
  bed.output = OutputSection{};
  char tail[96];
  std::snprintf(tail, sizeof tail, "# settled-bed cache: dt_s = %a, program %s\n", sim.time_step().dt_s,
                format_hex64(program_fingerprint()).c_str());
  std::string key = scene_identity(bed) + tail;
  for (const std::string& w : sim.warnings()) key += "# warning: " + w + "\n";
  return key;
}

fs::path BedCache::entry(const std::string& key) const {
  Fnv h;
  h.bytes(key.data(), key.size());
  return dir_ / (format_hex64(h.get()) + ".bed");
}

bool BedCache::load(Simulation& sim, const Scene& scene, const std::string& key, std::string& note) const {
  const fs::path path = entry(key);
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return false;
  try {
    load_state_file(sim, path, key);
  } catch (const StateFileError&) {
    return false;  // another version, damaged, a hash collision: settle again, write it anew
  }
  // a whole file with its checksum can still hold a bed no run should start from (edited, or
  // written by a faulty build): the guards of a run, before its first step
  if (const std::string fault = sim.state_fault(); !fault.empty()) {
    fs::remove(path, ec);
    note = "the settled bed from the cache (" + path.string() + ") failed a guard: " + fault +
           "; removed it and settling the bed anew (the cache is " + dir_.string() +
           ": delete it, or run with --no-bed-cache, to settle every bed anew)";
    // the same scene builds the same bed again (a build that succeeded once cannot be refused)
    sim = Simulation(scene, SimulationOptions{sim.threads(), true});
    return false;
  }
  sim.restart_vibration(scene.vibration.frequency_hz, scene.vibration.amplitude_m);
  return true;
}

std::string BedCache::store(const Simulation& sim, const std::string& key) const {
  const fs::path path = entry(key);
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) return "cannot create " + dir_.string() + ": " + ec.message();
  try {
    // one writer per entry: a run that finds another storing the same bed leaves it to that one;
    // the write itself is atomic, so a reader finds a whole entry or none
    fs::path lock_path = path;
    lock_path += ".lock";
    const FileLock lock(lock_path, FileLock::Wait::no);
    if (!lock.locked()) return "another run is storing the same bed";
    save_state_file(sim, path, key);
  } catch (const std::exception& e) {
    return e.what();
  }
  return {};
}

BedCache::Settled BedCache::settle(Simulation& sim, const Scene& scene, const std::function<void()>& before_settling,
                                   const SettleCallback& on_progress) const {
  Settled out;
  if (sim.settled()) return out;  // nothing to settle (particles.settle = false)
  // (a program that cannot fingerprint itself uses no cache: the bed could be another build's)
  const bool cached = !dir_.empty() && program_fingerprint() != 0;
  const std::string key = cached ? key_of(sim, scene) : std::string();
  out.from_cache = cached && load(sim, scene, key, out.note);
  if (out.from_cache) return out;
  if (before_settling) before_settling();
  if (!sim.settle(on_progress)) {
    out.cancelled = true;
    return out;
  }
  out.settled = true;
  if (cached) {
    const std::string why = store(sim, key);
    out.stored = why.empty();
    if (!why.empty()) out.note += (out.note.empty() ? "" : "; ") + ("the settled bed was not cached: " + why);
  }
  return out;
}

}  // namespace sievelab
