// Scene reader: walks the TOML tree against the schema of app/scene/scene_keys.hpp, collects every
// problem with where it was written, then reports the first (in file order) as one error.
// toml++ sees the text through app/scene/toml_guard.hpp; what it gives back is restored.
#include "app/scene/scene_reader.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <sstream>

#include "app/scene/scene_consistency.hpp"
#include "app/scene/scene_keys.hpp"
#include "app/scene/toml_guard.hpp"

namespace sievelab {

SceneOrigin origin_of(const toml::source_region& region, const std::string& file) {
  return {region.path ? std::string(*region.path) : file, static_cast<int>(region.begin.line)};
}

namespace {

struct Problem {
  SceneOrigin origin;
  std::string key;
  std::string text;  // "key: what is wrong (allowed: ...)"
};

std::string type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a float";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::array: return "an array";
    case toml::node_type::table: return "a table";
    default: return "a date/time";
  }
}

// The value as TOML would write it. Arrays and tables are written here, element by element:
// toml++ 3.3's formatter, sizing an array for line wrapping, casts log10 of a float below 1 to
// size_t (negative: undefined behaviour, found by the fuzz target under clang's UBSan).
std::string node_text(const toml::node& node) {
  if (const toml::array* array = node.as_array()) {
    std::string out = "[";
    for (std::size_t i = 0; i < array->size(); ++i) {
      if (i) out += ", ";
      out += node_text(*array->get(i));
    }
    return out + "]";
  }
  if (node.is_table()) return "{...}";
  std::ostringstream text;
  node.visit([&](const auto& v) { text << v; });  // a scalar: no formatter sizing involved
  return text.str();
}

// The value, shortened for a one-line message.
std::string value_text(const toml::node& node) {
  std::string s = node_text(node);
  std::replace(s.begin(), s.end(), '\n', ' ');
  return s.size() > 60 ? s.substr(0, 57) + "..." : s;
}

std::optional<double> as_number(const toml::node& node) {
  if (const auto* i = node.as_integer()) return static_cast<double>(i->get());
  if (const auto* f = node.as_floating_point()) return f->get();
  return std::nullopt;
}

std::vector<std::string> all_key_paths() {
  std::vector<std::string> out{"name", "particle", "plane"};
  for (const SceneKey& k : scene_keys()) out.push_back(k.path);
  for (const std::string& s : scene_sections()) out.push_back(s);
  return out;
}

std::string did_you_mean(const std::string& typed, const std::vector<std::string>& candidates) {
  const std::string best = suggest(typed, candidates);
  return best.empty() ? "" : ", did you mean " + best + "?";
}

}  // namespace

class SceneReader::Impl {
 public:
  explicit Impl(std::string file) { out_.source = std::move(file); }

  void read_root(const toml::table& root) {
    for (auto&& [k, node] : root) {
      const std::string name(k.str());
      const SceneOrigin at = written_at(k.source());
      if (name == "name") {
        read_name(node, at);
      } else if (name == "particle" || name == "plane") {
        read_entries(name, node, at);
      } else if (is_scene_section(name)) {
        if (const auto* table = node.as_table()) read_section(name, *table);
        else fail(at, name, name + ": wrong type, got " + type_name(node) + " (allowed: a table [" + name + "])");
      } else {
        std::string allowed = "name";
        for (const std::string& s : scene_sections()) allowed += ", [" + s + "]";
        fail(at, name, name + ": unknown key" + did_you_mean(name, all_key_paths()) +
                           " (allowed at the top level: " + allowed + ", [[particle]], [[plane]])");
      }
    }
  }

  // One batch of [[particle]] entries cut from the text (app/scene/entry_split.hpp): a document
  // of its own whose line 1 is the file's line `first_line`.
  void read_entry_batch(const toml::table& batch, int first_line) {
    line_offset_ = first_line - 1;
    for (auto&& [k, node] : batch) read_entries(std::string(k.str()), node, written_at(k.source()));
    line_offset_ = 0;
  }

  void read_override(const std::string& arg) {
    const SceneOrigin at{"--set '" + arg + "'", 0};
    const std::size_t eq = arg.find('=');
    if (eq == std::string::npos || eq == 0) {
      fail(at, "", "expected section.key=value, e.g. --set vibration.frequency_hz=36");
      return;
    }
    const std::string path = arg.substr(0, eq);
    const std::string value = arg.substr(eq + 1);
    const std::string section = path.substr(0, path.find_first_of(".["));
    if (section == "particle" || section == "plane") {
      fail(at, path, path + ": overrides of [[particle]] and [[plane]] entries are not supported "
                            "(edit them in the scene file)");
      return;
    }
    const SceneKey* key = find_scene_key(path);
    if (!key && path != "name") {
      fail(at, path, path + ": unknown key" + did_you_mean(path, all_key_paths()));
      return;
    }
    // The value is TOML ("1e-5", "true", "\"woven\""); a bare word that is not TOML is a string.
    std::string assignment;
    if (const auto problem = protect_toml_text("v = " + value, assignment)) {
      fail(at, path, path + ": " + problem->what);
      return;
    }
    toml::table parsed;
    try {
      parsed = toml::parse(assignment, at.file);
    } catch (const toml::parse_error&) {
    }
    const toml::value<std::string> word(assignment.substr(4));  // protected like the rest
    const toml::node* node = parsed.size() == 1 && parsed.get("v") ? parsed.get("v") : &word;
    if (key) read_key(*key, *node, at);
    else read_name(*node, at);
  }

  LoadedScene finish() {
    if (problems_.empty()) {
      if (auto p = find_inconsistency(out_.scene)) {
        // Name the key the user wrote (it has a line): the conflict's own key, else a related one.
        std::string key = p->key;
        if (!out_.origin(key))
          for (const std::string& other : p->related)
            if (out_.origin(other)) {
              key = other;
              break;
            }
        const SceneOrigin at = out_.origin(key).value_or(SceneOrigin{out_.where(key), 0});
        std::string text = key + ": inconsistent scene: " + p->problem + " (allowed: " + p->allowed + ")";
        if (key != p->key) text += " [" + p->key + " is " + out_.where(p->key) + "]";
        fail(at, key, text);
      }
    }
    if (!problems_.empty()) {
      // File order first (overrides have line 0 and come after the file's lines).
      std::stable_sort(problems_.begin(), problems_.end(), [](const Problem& a, const Problem& b) {
        const auto rank = [](const Problem& p) { return p.origin.line > 0 ? p.origin.line : 1 << 30; };
        return rank(a) < rank(b);
      });
      const Problem& first = problems_.front();
      std::string message = first.origin.describe() + ": " + first.text;
      if (problems_.size() > 1) message += " [and " + std::to_string(problems_.size() - 1) + " more problem(s)]";
      throw SceneFileError(restore_toml_text(message), restore_toml_text(first.key), first.origin);
    }
    return std::move(out_);
  }

 private:
  void fail(const SceneOrigin& at, const std::string& key, const std::string& text) {
    problems_.push_back({at, key, text});
  }

  void read_name(const toml::node& node, const SceneOrigin& at) {
    if (const auto* s = node.as_string()) {
      out_.scene.name = restore_toml_text(s->get());
      out_.origins["name"] = at;
    } else {
      fail(at, "name", "name: wrong type, got " + type_name(node) + " " + value_text(node) + " (allowed: a string)");
    }
  }

  void read_section(const std::string& section, const toml::table& table) {
    for (auto&& [k, node] : table) {
      const std::string path = section + "." + std::string(k.str());
      const SceneOrigin at = written_at(k.source());
      if (const SceneKey* key = find_scene_key(path)) {
        read_key(*key, node, written_at(node.source()));
        continue;
      }
      std::string allowed;
      for (const SceneKey& key : scene_keys())
        if (key.section() == section) allowed += (allowed.empty() ? "" : ", ") + key.name();
      fail(at, path, path + ": unknown key" + did_you_mean(path, all_key_paths()) + " (allowed in [" + section +
                         "]: " + allowed + ")");
    }
  }

  // One scalar key: type, then range or choice; sets the scene and records the origin.
  void read_key(const SceneKey& key, const toml::node& node, const SceneOrigin& at) {
    const auto wrong = [&](const std::string& what) {
      fail(at, key.path, key.path + ": " + what + " (allowed: " + describe_allowed(key) + ")");
    };
    KeyValue value;
    const auto number = as_number(node);
    switch (key.kind) {
      case KeyKind::boolean:
        if (!node.is_boolean()) return wrong("wrong type, got " + type_name(node) + " " + value_text(node));
        value = node.as_boolean()->get();
        break;
      case KeyKind::integer:
        if (!node.is_integer()) return wrong("wrong type, got " + type_name(node) + " " + value_text(node));
        if (!key.range.contains(*number)) return wrong(value_text(node) + " is out of range");
        value = node.as_integer()->get();
        break;
      case KeyKind::choice: {
        if (!node.is_string()) return wrong("wrong type, got " + type_name(node) + " " + value_text(node));
        const std::string& word = node.as_string()->get();
        if (std::find(key.choices.begin(), key.choices.end(), word) == key.choices.end())
          return wrong("unknown value \"" + word + "\"" + did_you_mean(word, key.choices));
        value = word;
        break;
      }
      case KeyKind::number_or_auto:
        if (node.is_string() && node.as_string()->get() == "auto") {
          value = std::string("auto");
          break;
        }
        [[fallthrough]];
      case KeyKind::number:
        if (!number) return wrong("wrong type, got " + type_name(node) + " " + value_text(node));
        if (!key.range.contains(*number)) return wrong(value_text(node) + " is out of range");
        value = *number;
        break;
    }
    key.set(out_.scene, value);
    out_.origins[key.path] = at;
  }

  // [[particle]] / [[plane]]: an array of tables of 3-vectors and numbers; the entries continue
  // those read before (a file's entries may come in batches).
  void read_entries(const std::string& kind, const toml::node& node, const SceneOrigin& at) {
    if (!node.is_array_of_tables()) {
      fail(at, kind, kind + ": wrong type, got " + type_name(node) + " (allowed: [[" + kind + "]] tables)");
      return;
    }
    out_.origins.emplace(kind, at);  // the core may refuse the list as a whole (SceneError "plane")
    const bool particle = kind == "particle";
    const auto& keys = particle ? particle_entry_keys() : plane_entry_keys();
    auto& lines = particle ? out_.particle_lines : out_.plane_lines;
    const auto& entries = *node.as_array();
    for (std::size_t e = 0; e < entries.size(); ++e) {
      const toml::table& table = *entries[e].as_table();
      const std::size_t i = lines.size();
      lines.emplace_back();
      const std::string prefix = kind + "[" + std::to_string(i) + "]";
      std::set<std::string> present;
      std::map<std::string, std::array<double, 3>> values;  // the valid ones
      for (auto&& [k, v] : table) {
        const std::string name(k.str());
        present.insert(name);
        const std::size_t key = entry_key_index(keys, name);
        const SceneOrigin key_at = written_at(k.source());
        if (key == keys.size()) {
          std::vector<std::string> names;
          for (const EntryKey& e : keys) names.push_back(e.name);
          fail(key_at, prefix + "." + name, prefix + "." + name + ": unknown key" + did_you_mean(name, names));
          continue;
        }
        const SceneOrigin value_at = written_at(v.source());
        if (auto read = read_entry_value(keys[key], v, prefix + "." + name, value_at)) {
          values[name] = *read;
          lines[i][key] = value_at.line;
        }
      }
      // Position and size (point and normal) are what a particle (plane) is; no default for them.
      for (const EntryKey& key : keys) {
        const bool required = key.name == "position_m" || key.name == "diameter_m" || !particle;
        if (required && !present.count(key.name))
          fail(written_at(table.source()), prefix + "." + key.name,
               prefix + "." + key.name + ": missing (allowed: " + describe_allowed(key) + ")");
      }
      store_entry(particle, values);
    }
  }

  std::optional<std::array<double, 3>> read_entry_value(const EntryKey& key, const toml::node& node,
                                                        const std::string& path, const SceneOrigin& at) {
    const auto wrong = [&](const std::string& what) {
      fail(at, path, path + ": " + what + " (allowed: " + describe_allowed(key) + ")");
      return std::nullopt;
    };
    std::array<double, 3> out{0, 0, 0};
    if (!key.vector3) {
      const auto number = as_number(node);
      if (!number) return wrong("wrong type, got " + type_name(node) + " " + value_text(node));
      if (!key.range.contains(*number)) return wrong(value_text(node) + " is out of range");
      out[0] = *number;
      return out;
    }
    const auto* array = node.as_array();
    if (!array || array->size() != 3) return wrong("wrong type, got " + type_name(node) + " " + value_text(node));
    for (std::size_t c = 0; c < 3; ++c) {
      const auto number = as_number(*array->get(c));
      if (!number) return wrong("wrong type, got " + value_text(node));
      if (!key.range.contains(*number)) return wrong(value_text(node) + " is out of range");
      out[c] = *number;
    }
    if (key.nonzero && out[0] == 0 && out[1] == 0 && out[2] == 0) return wrong("the zero vector has no direction");
    return out;
  }

  void store_entry(bool particle, const std::map<std::string, std::array<double, 3>>& values) {
    const auto get = [&](const std::string& name, std::array<double, 3> fallback) {
      const auto it = values.find(name);
      return it != values.end() ? it->second : fallback;
    };
    if (particle) {
      ExplicitParticle p;
      p.position_m = get("position_m", p.position_m);
      p.velocity_mps = get("velocity_mps", p.velocity_mps);
      p.angular_velocity_rps = get("angular_velocity_rps", p.angular_velocity_rps);
      p.diameter_m = get("diameter_m", {p.diameter_m, 0, 0})[0];
      out_.scene.particle.push_back(p);
    } else {
      PlaneWall w;
      w.point_m = get("point_m", w.point_m);
      w.normal = get("normal", w.normal);
      out_.scene.plane.push_back(w);
    }
  }

  SceneOrigin written_at(const toml::source_region& region) const {
    SceneOrigin o = origin_of(region, out_.source);
    if (o.line > 0) o.line += line_offset_;
    return o;
  }

  LoadedScene out_;
  std::vector<Problem> problems_;
  int line_offset_ = 0;  // of the document being read within the file (a batch of entries)
};

SceneReader::SceneReader(std::string file) : impl_(std::make_unique<Impl>(std::move(file))) {}
SceneReader::~SceneReader() = default;
void SceneReader::read_root(const toml::table& root) { impl_->read_root(root); }
void SceneReader::read_entry_batch(const toml::table& batch, int first_line) {
  impl_->read_entry_batch(batch, first_line);
}
void SceneReader::read_override(const std::string& arg) { impl_->read_override(arg); }
LoadedScene SceneReader::finish() { return impl_->finish(); }

}  // namespace sievelab
