// The small subcommands: `presets` (list the preset scenes), `keys` (every scene key with
// its allowed range and default), `check` (validate a scene and its overrides, no run).
#pragma once
#include <string>
#include <vector>

namespace sievelab {

int presets_command();
int keys_command();
// Validates; with print, writes the resolved scene (all keys, overrides applied) as TOML.
int check_command(const std::string& scene, const std::vector<std::string>& sets, bool print);

}  // namespace sievelab
