// State files on disk: the core serialises a Simulation to bytes (core/io/state_file.hpp);
// the command line keeps them in files here, written atomically (app/outputs/atomic_write.hpp)
// so that a reader, or a run killed half way, never finds half a state.
#pragma once
#include <filesystem>
#include <string>

namespace sievelab {

class Simulation;

// Throws WriteError naming the file and the cause (a full disk: nothing of the old file lost).
void save_state_file(const Simulation& sim, const std::filesystem::path& path, const std::string& scene_text);

// Throws StateFileError (a missing, unreadable, damaged or foreign file); then sim is unchanged.
void load_state_file(Simulation& sim, const std::filesystem::path& path, const std::string& scene_text);

}  // namespace sievelab
