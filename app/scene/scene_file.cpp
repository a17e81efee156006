// Scene files: the text through the guard (app/scene/toml_guard.hpp) and toml++, as one document
// or as the rest and batches of [[particle]] entries (app/scene/entry_split.hpp), into the reader
// (app/scene/scene_reader.hpp); and where a key was written.
#include "app/scene/scene_file.hpp"

#include <array>
#include <charconv>
#include <fstream>

#include "app/outputs/file_bytes.hpp"
#include "app/scene/entry_split.hpp"
#include "app/scene/scene_keys.hpp"
#include "app/scene/scene_reader.hpp"
#include "app/scene/toml_guard.hpp"

namespace sievelab {

std::string SceneOrigin::describe() const {
  return line > 0 ? file + ":" + std::to_string(line) : file;
}

std::optional<SceneOrigin> LoadedScene::origin(const std::string& key) const {
  if (const auto it = origins.find(key); it != origins.end()) return it->second;
  // "particle[12].diameter_m": the entry's line for that key
  const std::size_t open = key.find('['), close = key.find("].");
  if (open == std::string::npos || close == std::string::npos || close < open) return std::nullopt;
  const std::string kind = key.substr(0, open), name = key.substr(close + 2);
  if (kind != "particle" && kind != "plane") return std::nullopt;
  const auto& lines = kind == "particle" ? particle_lines : plane_lines;
  const auto& keys = kind == "particle" ? particle_entry_keys() : plane_entry_keys();
  std::size_t i = 0;
  const auto digits = std::string_view(key).substr(open + 1, close - open - 1);
  if (std::from_chars(digits.data(), digits.data() + digits.size(), i).ptr != digits.data() + digits.size() ||
      digits.empty() || i >= lines.size())
    return std::nullopt;
  const std::size_t k = entry_key_index(keys, name);
  if (k == keys.size() || lines[i][k] == 0) return std::nullopt;
  return SceneOrigin{source, lines[i][k]};
}

std::string LoadedScene::where(const std::string& key) const {
  if (const auto at = origin(key)) return at->describe();
  return source + " (" + key + " not set: default)";
}

namespace {

[[noreturn]] void syntax_error(const toml::parse_error& e, const std::string& source) {
  const SceneOrigin at = origin_of(e.source(), source);
  throw SceneFileError(at.describe() + ": TOML syntax error: " + restore_toml_text(e.description()), "", at);
}

// Text through the guard and toml++: a problem of the text or of its TOML is thrown, with its line.
toml::table parse_text(std::string_view text, const std::string& source) {
  std::string protected_text;
  if (const auto problem = protect_toml_text(text, protected_text)) {
    const SceneOrigin at{source, problem->line};
    throw SceneFileError(at.describe() + ": " + problem->what, "", at);
  }
  try {
    return toml::parse(protected_text, source);
  } catch (const toml::parse_error& e) {
    syntax_error(e, source);
  }
}

// One piece of the text, parse_text's table or nullopt where it refuses the piece (the whole
// text then gives the message).
std::optional<toml::table> parse_piece(std::string_view piece, const std::string& source) {
  try {
    return parse_text(piece, source);
  } catch (const SceneFileError&) {
    return std::nullopt;
  }
}

// The text with its [[particle]] entries cut out and read in batches of 256 (app/scene/
// entry_split.hpp); false, with nothing read, where the text is not cut or a piece does not parse
// (the whole text then gives toml++'s message, with its line; the reader is then half read).
// The same scene and the same problems, in file order, as the whole text gives.
bool read_in_batches(std::string_view text, SceneReader& reader, const std::string& source) {
  auto split = split_entries(text, "particle", 256);
  if (!split || split->batches.empty()) return false;
  const std::optional<toml::table> rest = parse_piece(split->rest, source);
  if (!rest || rest->contains("particle")) return false;  // `particle.x = 1`: the whole text's error
  std::string().swap(split->rest);
  reader.read_root(*rest);
  for (const EntryBatch& b : split->batches) {
    const std::optional<toml::table> batch = parse_piece(text.substr(b.begin, b.end - b.begin), source);
    if (!batch) return false;
    reader.read_entry_batch(*batch, b.first_line);
  }
  return true;
}

LoadedScene load(std::string_view text, const std::string& source, const std::vector<std::string>& overrides,
                 bool in_batches) {
  std::optional<SceneReader> reader(std::in_place, source);
  if (!in_batches || !read_in_batches(text, *reader, source)) {
    reader.emplace(source);  // what a refused batch left half read goes
    reader->read_root(parse_text(text, source));
  }
  for (const std::string& arg : overrides) reader->read_override(arg);
  LoadedScene loaded = reader->finish();
  // Defaults come from Scene{}; a scene without a `name` is named after its file.
  if (!loaded.origins.count("name")) loaded.scene.name = std::filesystem::path(source).stem().string();
  return loaded;
}

}  // namespace

LoadedScene load_scene_text(std::string_view toml_text, const std::string& source_name,
                            const std::vector<std::string>& overrides) {
  return load(toml_text, source_name, overrides, true);
}

LoadedScene load_scene_text_whole(std::string_view toml_text, const std::string& source_name,
                                  const std::vector<std::string>& overrides) {
  return load(toml_text, source_name, overrides, false);
}

LoadedScene load_scene_file(const std::filesystem::path& path, const std::vector<std::string>& overrides) {
  const std::string source = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec) || !std::ifstream(path))
    throw SceneFileError(source + ": no such scene file", "", SceneOrigin{source, 0});
  const std::optional<std::string> text = read_file_bytes(path);
  if (!text) throw SceneFileError(source + ": cannot read the scene file", "", SceneOrigin{source, 0});
  return load_scene_text(*text, source, overrides);
}

}  // namespace sievelab
