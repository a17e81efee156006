#include "app/outputs/state_io.hpp"

#include <fstream>
#include <system_error>

#include "app/outputs/atomic_write.hpp"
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
  // read straight into a string of the file's size (a large bed's state is tens of MB: no
  // growth by doubling, no second copy)
  std::ifstream in(path, std::ios::binary);
  std::string bytes(std::filesystem::file_size(path, ec), '\0');
  if (ec || !in.read(bytes.data(), static_cast<std::streamsize>(bytes.size())))
    throw StateFileError("cannot read the state file " + path.string());
  sim.load_state_bytes(bytes, scene_text, "state file " + path.string());
}

}  // namespace sievelab
