#include "app/outputs/state_io.hpp"

#include <fstream>
#include <system_error>

#include "app/outputs/atomic_write.hpp"
#include "app/outputs/file_bytes.hpp"
#include "core/io/binary_stream.hpp"
#include "core/sim/simulation.hpp"

namespace sievelab {

void save_state_file(const Simulation& sim, const std::filesystem::path& path, const std::string& scene_text) {
  write_file_atomically(path, [&](const ByteSink& sink) { sim.save_state(scene_text, sink); });
}

void load_state_file(Simulation& sim, const std::filesystem::path& path, const std::string& scene_text) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw StateFileError("no state file " + path.string() + " (a run writes it at its end, on Ctrl-C and at "
                         "each checkpoint)");
  const std::optional<std::string> bytes = read_file_bytes(path);
  if (!bytes) throw StateFileError("cannot read the state file " + path.string());
  sim.load_state_bytes(*bytes, scene_text, "state file " + path.string());
}

}  // namespace sievelab
