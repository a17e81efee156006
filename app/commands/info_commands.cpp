#include "app/commands/info_commands.hpp"

#include <cstdio>

#include "app/commands/preflight_report.hpp"
#include "app/outputs/number_format.hpp"
#include "app/scene/presets.hpp"
#include "app/commands/run_command.hpp"
#include "app/scene/scene_file.hpp"
#include "app/scene/scene_keys.hpp"

namespace sievelab {

int presets_command() {
  const auto presets = list_presets();
  if (presets.empty()) {
    std::fprintf(stderr, "sievelab presets: no preset folder found (set SIEVELAB_SCENES_DIR)\n");
    return kExitBadInput;
  }
  for (const Preset& p : presets)
    std::printf("%-24s %s\n%-24s   %s\n", p.name.c_str(), p.description.c_str(), "", p.path.string().c_str());
  return kExitOk;
}

int keys_command() {
  const Scene defaults;
  std::printf("%-36s %-44s %s\n", "key", "allowed", "default");
  std::printf("%-36s %-44s %s\n", "name", "a string", "the file's name");
  for (const SceneKey& key : scene_keys()) {
    const KeyValue value = key.get(defaults);
    std::string text;
    if (const auto* b = std::get_if<bool>(&value)) text = *b ? "true" : "false";
    else if (const auto* i = std::get_if<std::int64_t>(&value)) text = std::to_string(*i);
    else if (const auto* d = std::get_if<double>(&value)) text = format_number(*d);
    else text = "\"" + std::get<std::string>(value) + "\"";
    std::printf("%-36s %-44s %s\n", key.path.c_str(), describe_allowed(key).c_str(), text.c_str());
  }
  for (const auto& [kind, keys] : {std::pair{"particle", &particle_entry_keys()}, std::pair{"plane", &plane_entry_keys()}})
    for (const EntryKey& key : *keys)
      std::printf("%-36s %s\n", ("[[" + std::string(kind) + "]]." + key.name).c_str(), describe_allowed(key).c_str());
  return kExitOk;
}

// check runs every test run makes before its first step (the scene file, the memory, the core's
// pre-flight refusals while the bed is built) and says what run would, with run's exit status.
int check_command(const std::string& scene, const std::vector<std::string>& sets, bool print) {
  LoadedScene loaded;
  try {
    loaded = load_scene_file(resolve_scene_argument(scene), sets);
  } catch (const SceneFileError& e) {
    std::fprintf(stderr, "sievelab check: %s\n", e.what());
    return kExitBadInput;
  }
  SimulationOptions options;
  options.threads = 1;
  const BuiltSimulation built = build_simulation(loaded, options, print);
  if (!built.sim) {
    std::fprintf(stderr, "sievelab check: %s\n", built.message.c_str());
    std::fprintf(stderr, "sievelab check: `sievelab run` would refuse this scene the same way (exit status %d)\n",
                 built.status);
    return built.status;
  }
  for (const std::string& w : built.sim->warnings()) std::fprintf(stderr, "sievelab check: warning: %s\n", w.c_str());
  if (const std::string dt = auto_time_step_text(built.sim->time_step()); !dt.empty())
    std::fprintf(stderr, "sievelab check: %s\n", dt.c_str());
  if (print) std::fputs(scene_to_toml(loaded.scene).c_str(), stdout);
  else std::printf("%s: ok (scene \"%s\")\n", loaded.source.c_str(), loaded.scene.name.c_str());
  return kExitOk;
}

}  // namespace sievelab
