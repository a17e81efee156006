// The final state of a finished run, rebuilt from its files for the report's frames: from its
// state.bin (every run writes it at its end) when it reads back for the scene, else the
// particles of the last sample of particles.csv (output.particles = true) with the blocked
// apertures of blocking.csv at that time; with the sieve, column and countable apertures of
// the scene, the mesh where the vibration had it then.
#pragma once
#include <filesystem>
#include <string>

#include "core/model/scene.hpp"
#include "core/sim/snapshot.hpp"

namespace sievelab {

// False with the reason in *why when the run has neither a state.bin that reads back nor a
// particles.csv.
bool final_snapshot(const Scene& scene, const std::filesystem::path& run_dir, Snapshot& out, std::string* why);

}  // namespace sievelab
