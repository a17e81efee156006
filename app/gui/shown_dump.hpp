// The scripted mode's record of a snapshot the window shows (--replay-check, gui_options.hpp):
// appended to a text file, one block per snapshot, so that a test can compare them bit for bit.
//   snapshot LABEL t_s=T step=N replay=0|1 particles=N
//   X Y Z          one line per particle, C99 hexadecimal floats (%a: the exact bits)
#pragma once
#include <string>

#include "core/sim/snapshot.hpp"

namespace sievelab {

// Appends the block of `shown` under `label`; replay: the window says it shows a recorded
// snapshot (the info overlay's "(replay)"). False when the file cannot be written.
bool append_shown_snapshot(const std::string& path, const std::string& label, const Snapshot& shown, bool replay);

}  // namespace sievelab
