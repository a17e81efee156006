// Preset scenes by name: assets/scenes/<name>.toml in the source tree (path baked in at build
// time), or <prefix>/share/sievelab/scenes/<name>.toml beside an installed executable.
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sievelab {

struct Preset {
  std::string name;               // file stem
  std::filesystem::path path;
  std::string description;        // the file's first comment line
};

// Searched in order: $SIEVELAB_SCENES_DIR, <exe>/../share/sievelab/scenes, the source tree's
// assets/scenes. Only those that exist.
std::vector<std::filesystem::path> preset_dirs();
std::optional<std::filesystem::path> find_preset(const std::string& name);
std::vector<Preset> list_presets();  // sorted by name; a name found twice: the first dir wins

// A run's SCENE argument: an existing file, else a preset name. Throws SceneFileError naming
// the presets when it is neither.
std::filesystem::path resolve_scene_argument(const std::string& argument);

}  // namespace sievelab
