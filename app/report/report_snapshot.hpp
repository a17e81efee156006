// The final state of a finished run, rebuilt from its files for the report's frames: the
// particles of the last sample of particles.csv (the run must have had output.particles =
// true), the blocked apertures of blocking.csv at that time, and the sieve, column and
// countable apertures of the scene. The mesh is placed where the vibration had it then.
#pragma once
#include <filesystem>
#include <string>

#include "core/model/scene.hpp"
#include "core/sim/snapshot.hpp"

namespace sievelab {

// False with the reason in *why when the run has no particles.csv or it cannot be read.
bool final_snapshot(const Scene& scene, const std::filesystem::path& run_dir, Snapshot& out, std::string* why);

}  // namespace sievelab
