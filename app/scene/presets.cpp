#include "app/scene/presets.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <map>

#include "app/scene/scene_file.hpp"

#ifndef SIEVELAB_SCENES_DIR
#error "SIEVELAB_SCENES_DIR (the source tree's assets/scenes) is set by app/CMakeLists.txt"
#endif

namespace sievelab {

namespace fs = std::filesystem;

namespace {

std::string first_comment_line(const fs::path& path) {
  std::ifstream file(path);
  std::string line;
  while (std::getline(file, line)) {
    const auto start = line.find_first_not_of(" \t");
    if (start == std::string::npos) continue;
    if (line[start] != '#') return {};
    const auto text = line.find_first_not_of("# \t", start);
    return text == std::string::npos ? std::string{} : line.substr(text);
  }
  return {};
}

}  // namespace

std::vector<fs::path> preset_dirs() {
  std::vector<fs::path> candidates;
  if (const char* env = std::getenv("SIEVELAB_SCENES_DIR"); env && *env) candidates.emplace_back(env);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);  // Linux; elsewhere skipped
  if (!ec) candidates.push_back(exe.parent_path().parent_path() / "share" / "sievelab" / "scenes");
  candidates.emplace_back(SIEVELAB_SCENES_DIR);
  std::vector<fs::path> out;
  for (const fs::path& dir : candidates)
    if (fs::is_directory(dir, ec)) out.push_back(dir);
  return out;
}

std::optional<fs::path> find_preset(const std::string& name) {
  if (name.empty() || name.find('/') != std::string::npos) return std::nullopt;
  std::error_code ec;
  for (const fs::path& dir : preset_dirs()) {
    const fs::path path = dir / (name + ".toml");
    if (fs::is_regular_file(path, ec)) return path;
  }
  return std::nullopt;
}

std::vector<Preset> list_presets() {
  std::map<std::string, Preset> by_name;
  for (const fs::path& dir : preset_dirs()) {
    std::error_code ec;
    for (const fs::directory_entry& entry : fs::directory_iterator(dir, ec)) {
      if (!entry.is_regular_file() || entry.path().extension() != ".toml") continue;
      const std::string name = entry.path().stem().string();
      by_name.try_emplace(name, Preset{name, entry.path(), first_comment_line(entry.path())});
    }
  }
  std::vector<Preset> out;
  for (auto& [name, preset] : by_name) out.push_back(std::move(preset));
  return out;
}

fs::path resolve_scene_argument(const std::string& argument) {
  std::error_code ec;
  if (fs::is_regular_file(argument, ec)) return argument;
  if (auto preset = find_preset(argument)) return *preset;
  std::string names;
  for (const Preset& p : list_presets()) names += (names.empty() ? "" : ", ") + p.name;
  throw SceneFileError(argument + ": no such scene file and no preset of that name (presets: " +
                           (names.empty() ? "none found" : names) + ")",
                       "", SceneOrigin{argument, 0});
}

}  // namespace sievelab
