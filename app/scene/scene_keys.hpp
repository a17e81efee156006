// The scene file's key schema: every `section.key` of DESIGN.md with its type, its allowed
// (physical) range and how it reads and writes the Scene. The loader validates against it,
// the writer walks it, and `--set` overrides resolve through it, so a key exists in one place.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/model/scene.hpp"

namespace sievelab {

// A validated scalar value: a boolean, an integer, a number, or a word (enum / "auto").
using KeyValue = std::variant<bool, std::int64_t, double, std::string>;

enum class KeyKind {
  number,          // TOML float or integer, within range
  integer,         // TOML integer, within range
  boolean,         // TOML boolean
  choice,          // TOML string, one of choices
  number_or_auto,  // a number within range, or the string "auto" (time.dt_s)
};

// An interval of allowed values; open or closed at each end.
struct Range {
  double lo = 0, hi = 0;
  bool lo_open = false, hi_open = false;
  bool contains(double x) const;   // false for NaN
  std::string describe(bool whole_numbers = false) const;  // "(0, 0.01]"; "[0, 10000000]"
};

struct SceneKey {
  std::string path;                  // "time.dt_s"
  KeyKind kind = KeyKind::number;
  Range range;                       // number, integer, number_or_auto
  std::string unit;                  // "s", "Pa", "" (for the message)
  std::vector<std::string> choices;  // choice
  std::function<KeyValue(const Scene&)> get;
  std::function<void(Scene&, const KeyValue&)> set;  // value already validated

  std::string section() const { return path.substr(0, path.find('.')); }
  std::string name() const { return path.substr(path.find('.') + 1); }
};

// All section keys, in the order of DESIGN.md (the writer keeps it).
const std::vector<SceneKey>& scene_keys();
const SceneKey* find_scene_key(std::string_view path);
bool is_scene_section(std::string_view name);
std::vector<std::string> scene_sections();  // in order

// "a number in (0, 0.01] s, or \"auto\"" - the allowed range as a message reads it.
std::string describe_allowed(const SceneKey& key);

// Keys of the explicit [[particle]] and [[plane]] entries: 3-vectors and one diameter.
struct EntryKey {
  std::string name;   // "position_m"
  bool vector3 = true;
  Range range;        // of each component (vector3) or of the number
  std::string unit;
  bool nonzero = false;  // vector3: its length must be > 0 (a plane's normal)
};
const std::vector<EntryKey>& particle_entry_keys();
const std::vector<EntryKey>& plane_entry_keys();
std::string describe_allowed(const EntryKey& key);
// The index of the key called `name` in `keys`, or keys.size() when there is none.
std::size_t entry_key_index(const std::vector<EntryKey>& keys, std::string_view name);

// Levenshtein distance (insert, delete, substitute all cost 1).
std::size_t edit_distance(std::string_view a, std::string_view b);
// The candidate closest to `typed`, if it is close enough to be a plausible typo
// (distance <= max(2, |typed| / 3)), or one whose last dotted part equals typed's last part
// (`dt_s` at the top level suggests `time.dt_s`). Empty when none is.
std::string suggest(std::string_view typed, const std::vector<std::string>& candidates);

}  // namespace sievelab
