// Scene files: TOML text -> a validated sievelab::Scene, with `--set section.key=value`
// overrides, and back to TOML. The keys, their types and ranges are in app/scene/scene_keys.hpp.
// Any unknown key, wrong type, value out of range or inconsistent scene is refused with one
// SceneFileError naming the key, where it was written (file:line, or the --set argument),
// and what is allowed; no run starts (exit status 2).
#pragma once
#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/model/scene.hpp"

namespace sievelab {

// Where a key's value came from.
struct SceneOrigin {
  std::string file;  // the scene file's path, or "--set 'key=value'"
  int line = 0;      // 1-based; 0 for a --set argument or a key left at its default
  std::string describe() const;  // "scene.toml:12", "--set 'mesh.kind=plate'"
};

class SceneFileError : public std::runtime_error {
 public:
  SceneFileError(const std::string& message, std::string key, SceneOrigin origin)
      : std::runtime_error(message), key_(std::move(key)), origin_(std::move(origin)) {}
  const std::string& key() const { return key_; }  // "time.dt_s", "particle[0].diameter_m", "" for syntax
  const SceneOrigin& origin() const { return origin_; }
 private:
  std::string key_;
  SceneOrigin origin_;
};

struct LoadedScene {
  Scene scene;
  std::string source;                         // the file's path (or the name given to the text)
  std::map<std::string, SceneOrigin> origins;  // every key that was written, and where, but:
  // the lines of each [[particle]] and [[plane]] entry's keys, in particle_entry_keys() /
  // plane_entry_keys() order (0: not written); a map entry per key would be most of the memory
  // of a large bed's scene (84,400 spheres: ~70 MB).
  std::vector<std::array<int, 4>> particle_lines, plane_lines;
  // Where a written key was written: origins, or an entry's key ("particle[12].diameter_m").
  std::optional<SceneOrigin> origin(const std::string& key) const;
  // "scene.toml:12" for a written key; "scene.toml (time.dt_s not set: default)" otherwise.
  // Lets the CLI place an error of the core (SceneError names a key) in the file.
  std::string where(const std::string& key) const;
};

// Reads and validates; overrides are "section.key=value" with value in TOML syntax (a bare
// word that is not TOML is taken as a string: mesh.kind=plate). Overrides of [[particle]] or
// [[plane]] entries are not supported. Throws SceneFileError.
LoadedScene load_scene_file(const std::filesystem::path& path, const std::vector<std::string>& overrides = {});
LoadedScene load_scene_text(std::string_view toml_text, const std::string& source_name,
                            const std::vector<std::string>& overrides = {});

// Every key written explicitly, in DESIGN.md order; load(save(s)) gives s back bit for bit.
std::string scene_to_toml(const Scene& scene);
void save_scene(const Scene& scene, const std::filesystem::path& path);  // throws std::runtime_error

}  // namespace sievelab
