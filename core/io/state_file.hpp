// The state (a file's bytes): everything that determines a simulation's future, saved so that a run can
// stop and continue later bit for bit (`sievelab run --resume`): run to T, save, load, run on
// to 2T gives the same state_hash as running to 2T at once.
//
// Layout (host byte order, recorded in the header):
//   "SIEVSTAT"  u32 format version  u32 byte-order mark  u64 payload bytes  u64 FNV-1a of payload
//   payload: the scene's text, then the state (core/io/state_file.cpp lists it).
// A file is refused (StateFileError, nothing of the simulation changed) when it is missing,
// not a state file, of another version or byte order, shorter or longer than its header says,
// fails its checksum, or was saved for a different scene; the message names what differs.
//
// The Verlet list is not stored as such: the particles are saved in their order and with
// their positions at the last list build; on load the list is rebuilt from those positions,
// which gives the same list in the same order (a build is a function of those positions, and
// of particles already sorted by cell), and the tangential springs are put back by particle
// ids. A list that comes out different (an engine changed since the save) is refused.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>

#include "core/io/binary_stream.hpp"

namespace sievelab {

class World;

inline constexpr std::uint32_t kStateFormatVersion = 2;  // 2: the plug history and cycle section

// The state file's bytes (the core writes no file: app/outputs/state_io.hpp stores them).
// scene_text identifies the scene (the CLI gives the resolved scene as TOML); loading compares
// it line by line.
std::string state_bytes(const World& w, const std::string& scene_text);
// The same bytes handed to sink in order, piece by piece (a large state is then never held
// whole in memory: an 84,400-sphere state is ~75 MB).
void write_state(const World& w, const std::string& scene_text, const ByteSink& sink);

// Replaces w's state by the one in bytes. w must be built from the same scene (its model is
// kept). where names the bytes' origin in messages ("state file OUT/state.bin"). Throws
// StateFileError; then w is unchanged.
void read_state_bytes(World& w, std::string_view bytes, const std::string& scene_text, const std::string& where);

// "[section] key = saved value, now key = new value" for the first few lines that differ
// (empty when the texts are equal); a section header line "[name]" names what follows.
std::string scene_text_differences(const std::string& saved, const std::string& now, int max_lines = 3);

}  // namespace sievelab
