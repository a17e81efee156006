// libFuzzer target for the scene parser. Input: TOML text, optionally followed by a NUL byte
// and newline-separated --set arguments. Properties checked on every input:
//   - the loader either returns a scene or throws SceneFileError (nothing else escapes, no crash);
//   - a scene it accepts survives save -> load unchanged (the saved text is a fixed point);
//   - the text read with its [[particle]] entries in batches (app/scene/entry_split.hpp) is
//     accepted or refused as the whole text is, with the same scene or the same message.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "app/scene/scene_file.hpp"
#include "app/scene/scene_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const std::size_t nul = input.find('\0');
  const std::string_view text = input.substr(0, nul);
  std::vector<std::string> sets;
  if (nul != std::string_view::npos) {
    std::string_view rest = input.substr(nul + 1);
    while (!rest.empty() && sets.size() < 8) {
      const std::size_t end = rest.find('\n');
      sets.emplace_back(rest.substr(0, end));
      rest = end == std::string_view::npos ? std::string_view{} : rest.substr(end + 1);
    }
  }
  const auto outcome = [&](bool in_batches, sievelab::Scene* scene) -> std::string {
    try {
      sievelab::Scene s = in_batches ? sievelab::load_scene_text(text, "fuzz.toml", sets).scene
                                     : sievelab::load_scene_text_whole(text, "fuzz.toml", sets).scene;
      if (scene) *scene = s;
      return "accepted: " + sievelab::scene_to_toml(s);
    } catch (const sievelab::SceneFileError& e) {
      return std::string("refused: ") + e.what();  // refused with a message: fine
    }
  };
  sievelab::Scene scene;
  const std::string read = outcome(true, &scene);
  if (read != outcome(false, nullptr)) std::abort();
  if (read.rfind("refused", 0) == 0) return 0;
  const std::string saved = sievelab::scene_to_toml(scene);
  try {
    if (sievelab::scene_to_toml(sievelab::load_scene_text(saved, "saved.toml").scene) != saved) std::abort();
  } catch (const sievelab::SceneFileError&) {
    std::abort();  // a scene we accepted and wrote must load again
  }
  return 0;
}
