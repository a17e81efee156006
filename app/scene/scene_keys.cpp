#include "app/scene/scene_keys.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "app/outputs/number_format.hpp"

namespace sievelab {

bool Range::contains(double x) const {
  if (std::isnan(x)) return false;
  const bool above = lo_open ? x > lo : x >= lo;
  const bool below = hi_open ? x < hi : x <= hi;
  return above && below;
}

std::string Range::describe(bool whole_numbers) const {
  // Whole numbers in full ([0, 10000000], not [0, 1e+07]); int64's top is not a double.
  const auto text = [whole_numbers](double x) {
    if (!whole_numbers) return format_number(x);
    return x >= 0x1p63 ? std::to_string(std::numeric_limits<std::int64_t>::max())
                       : std::to_string(static_cast<std::int64_t>(x));
  };
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict, bug 105651) on "x" + string&&.
  std::string out = lo_open ? "(" : "[";
  out += text(lo);
  out += ", ";
  out += text(hi);
  out += hi_open ? ")" : "]";
  return out;
}

namespace {

// Conversions between a Scene field and a KeyValue, per field type.
KeyValue to_value(double v) { return v; }
KeyValue to_value(bool v) { return v; }
KeyValue to_value(int v) { return static_cast<std::int64_t>(v); }
KeyValue to_value(std::uint64_t v) { return static_cast<std::int64_t>(v); }
KeyValue to_value(MeshKind v) { return std::string(to_string(v)); }
KeyValue to_value(Arrangement v) { return std::string(to_string(v)); }
KeyValue to_value(BeadAperture v) { return std::string(to_string(v)); }

void from_value(const KeyValue& v, double& out) { out = std::get<double>(v); }
void from_value(const KeyValue& v, bool& out) { out = std::get<bool>(v); }
void from_value(const KeyValue& v, int& out) { out = static_cast<int>(std::get<std::int64_t>(v)); }
void from_value(const KeyValue& v, std::uint64_t& out) { out = static_cast<std::uint64_t>(std::get<std::int64_t>(v)); }
void from_value(const KeyValue& v, MeshKind& out) { parse_mesh_kind(std::get<std::string>(v), out); }
void from_value(const KeyValue& v, Arrangement& out) { parse_arrangement(std::get<std::string>(v), out); }
void from_value(const KeyValue& v, BeadAperture& out) { parse_bead_aperture(std::get<std::string>(v), out); }

// A key bound to scene.*section.*field.
template <class Section, class Field>
SceneKey field_key(std::string path, KeyKind kind, Section Scene::*section, Field Section::*field,
                   Range range = {}, std::string unit = {}, std::vector<std::string> choices = {}) {
  SceneKey key;
  key.path = std::move(path);
  key.kind = kind;
  key.range = range;
  key.unit = std::move(unit);
  key.choices = std::move(choices);
  key.get = [section, field](const Scene& s) { return to_value(s.*section.*field); };
  key.set = [section, field](Scene& s, const KeyValue& v) { from_value(v, s.*section.*field); };
  return key;
}

// time.dt_s: a number, or "auto" (then dt_s keeps its value and dt_auto is set).
SceneKey dt_key() {
  SceneKey key;
  key.path = "time.dt_s";
  key.kind = KeyKind::number_or_auto;
  key.range = {0, 1e-2, true, false};
  key.unit = "s";
  key.get = [](const Scene& s) -> KeyValue {
    if (s.time.dt_auto) return std::string("auto");
    return s.time.dt_s;
  };
  key.set = [](Scene& s, const KeyValue& v) {
    s.time.dt_auto = std::holds_alternative<std::string>(v);
    if (!s.time.dt_auto) s.time.dt_s = std::get<double>(v);
  };
  return key;
}

std::vector<SceneKey> make_scene_keys() {
  using K = KeyKind;
  const Range modulus{1e3, 1e13};         // soft rubber to diamond, Pa
  const Range poisson{0, 0.5, false, true};  // 0.5 is incompressible: Hertz's E* diverges
  const Range friction{0, 10};
  const Range restitution{0, 1, true, false};  // e = 0 has no finite damping (log e)
  const Range length{0, 1, true, false};       // m: sizes of particles, wires, apertures
  const Range column_length{0, 10, true, false};
  const Range count{0, 1e7};
  const std::vector<std::string> kinds{"woven", "plate", "bead", "floor", "none"};
  const std::vector<std::string> arrangements{"random", "small_top", "small_bottom"};
  const std::vector<std::string> bead_apertures{"between_chains", "passing"};
  return {
      dt_key(),
      field_key("time.duration_s", K::number, &Scene::time, &TimeSection::duration_s, {0, 1e4}, "s"),
      field_key("output.every_s", K::number, &Scene::output, &OutputSection::every_s, {0, 1e4, true, false}, "s"),
      field_key("output.particles", K::boolean, &Scene::output, &OutputSection::particles),
      // phase-locked sampling (docs/blocking.md): the samples at one phase of the vibration
      field_key("output.phase_locked", K::boolean, &Scene::output, &OutputSection::phase_locked),
      field_key("output.phase_deg", K::number, &Scene::output, &OutputSection::phase_deg, {0, 360, false, true}, "deg"),
      field_key("material.density_kgpm3", K::number, &Scene::material, &MaterialSection::density_kgpm3, {100, 25000}, "kg/m3"),
      field_key("material.youngs_modulus_pa", K::number, &Scene::material, &MaterialSection::youngs_modulus_pa, modulus, "Pa"),
      field_key("material.poisson_ratio", K::number, &Scene::material, &MaterialSection::poisson_ratio, poisson),
      field_key("wall.youngs_modulus_pa", K::number, &Scene::wall, &WallSection::youngs_modulus_pa, modulus, "Pa"),
      field_key("wall.poisson_ratio", K::number, &Scene::wall, &WallSection::poisson_ratio, poisson),
      field_key("wall.rigid", K::boolean, &Scene::wall, &WallSection::rigid),
      field_key("contact.friction_particle", K::number, &Scene::contact, &ContactSection::friction_particle, friction),
      field_key("contact.friction_wall", K::number, &Scene::contact, &ContactSection::friction_wall, friction),
      field_key("contact.restitution_particle", K::number, &Scene::contact, &ContactSection::restitution_particle, restitution),
      field_key("contact.restitution_wall", K::number, &Scene::contact, &ContactSection::restitution_wall, restitution),
      field_key("gravity.g_mps2", K::number, &Scene::gravity, &GravitySection::g_mps2, {0, 1000}, "m/s2"),
      field_key("column.diameter_m", K::number, &Scene::column, &ColumnSection::diameter_m, column_length, "m"),
      field_key("column.height_m", K::number, &Scene::column, &ColumnSection::height_m, column_length, "m"),
      field_key("column.enabled", K::boolean, &Scene::column, &ColumnSection::enabled),
      field_key("mesh.kind", K::choice, &Scene::mesh, &MeshSection::kind, {}, {}, kinds),
      field_key("mesh.aperture_m", K::number, &Scene::mesh, &MeshSection::aperture_m, length, "m"),
      field_key("mesh.wire_m", K::number, &Scene::mesh, &MeshSection::wire_m, length, "m"),
      field_key("mesh.bead_diameter_m", K::number, &Scene::mesh, &MeshSection::bead_diameter_m, length, "m"),
      field_key("mesh.bead_aperture", K::choice, &Scene::mesh, &MeshSection::bead_aperture, {}, {}, bead_apertures),
      field_key("vibration.frequency_hz", K::number, &Scene::vibration, &VibrationSection::frequency_hz, {0, 1000}, "Hz"),
      field_key("vibration.amplitude_m", K::number, &Scene::vibration, &VibrationSection::amplitude_m, {0, 0.1}, "m"),
      // TOML integers are signed 64-bit, so that is the seed's range.
      field_key("particles.seed", K::integer, &Scene::particles, &ParticlesSection::seed,
                {0, static_cast<double>(std::numeric_limits<std::int64_t>::max())}),
      field_key("particles.arrangement", K::choice, &Scene::particles, &ParticlesSection::arrangement, {}, {}, arrangements),
      field_key("particles.small_diameter_m", K::number, &Scene::particles, &ParticlesSection::small_diameter_m, length, "m"),
      field_key("particles.large_diameter_m", K::number, &Scene::particles, &ParticlesSection::large_diameter_m, length, "m"),
      field_key("particles.small_count", K::integer, &Scene::particles, &ParticlesSection::small_count, count),
      field_key("particles.large_count", K::integer, &Scene::particles, &ParticlesSection::large_count, count),
      field_key("particles.settle", K::boolean, &Scene::particles, &ParticlesSection::settle),
      field_key("particles.bed_volume_m3", K::number, &Scene::particles, &ParticlesSection::bed_volume_m3, {0, 1}, "m3"),
  };
}

std::string with_unit(const Range& r, const std::string& unit) {
  return unit.empty() ? r.describe() : r.describe() + " " + unit;
}

}  // namespace

const std::vector<SceneKey>& scene_keys() {
  static const std::vector<SceneKey> keys = make_scene_keys();
  return keys;
}

const SceneKey* find_scene_key(std::string_view path) {
  for (const SceneKey& k : scene_keys())
    if (k.path == path) return &k;
  return nullptr;
}

std::vector<std::string> scene_sections() {
  std::vector<std::string> out;
  for (const SceneKey& k : scene_keys())
    if (std::find(out.begin(), out.end(), k.section()) == out.end()) out.push_back(k.section());
  return out;
}

bool is_scene_section(std::string_view name) {
  const auto sections = scene_sections();
  return std::find(sections.begin(), sections.end(), name) != sections.end();
}

std::string describe_allowed(const SceneKey& key) {
  switch (key.kind) {
    case KeyKind::number: return "a number in " + with_unit(key.range, key.unit);
    case KeyKind::integer: return "an integer in " + key.range.describe(true) + (key.unit.empty() ? "" : " " + key.unit);
    case KeyKind::boolean: return "true or false";
    case KeyKind::number_or_auto: return "a number in " + with_unit(key.range, key.unit) + ", or \"auto\"";
    case KeyKind::choice: {
      std::string out = "one of";
      for (std::size_t i = 0; i < key.choices.size(); ++i) out += (i ? ", \"" : " \"") + key.choices[i] + "\"";
      return out;
    }
  }
  return {};
}

std::size_t entry_key_index(const std::vector<EntryKey>& keys, std::string_view name) {
  std::size_t k = 0;
  while (k < keys.size() && keys[k].name != name) ++k;
  return k;
}

const std::vector<EntryKey>& particle_entry_keys() {
  static const std::vector<EntryKey> keys{
      {"position_m", true, {-100, 100}, "m"},
      {"velocity_mps", true, {-1000, 1000}, "m/s"},
      {"angular_velocity_rps", true, {-1e6, 1e6}, "rad/s"},
      {"diameter_m", false, {0, 1, true, false}, "m"},
  };
  return keys;
}

const std::vector<EntryKey>& plane_entry_keys() {
  static const std::vector<EntryKey> keys{
      {"point_m", true, {-100, 100}, "m"},
      {"normal", true, {-1e6, 1e6}, "", true},
  };
  return keys;
}

std::string describe_allowed(const EntryKey& key) {
  if (!key.vector3) return "a number in " + with_unit(key.range, key.unit);
  std::string out = "an array of 3 numbers, each in " + with_unit(key.range, key.unit);
  if (key.nonzero) out += ", not all 0";
  return out;
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string suggest(std::string_view typed, const std::vector<std::string>& candidates) {
  auto last_part = [](std::string_view s) { return s.substr(s.rfind('.') + 1); };
  std::string best;
  std::size_t best_distance = std::numeric_limits<std::size_t>::max();
  for (const std::string& c : candidates) {
    const std::size_t d = edit_distance(typed, c);
    if (d < best_distance) best_distance = d, best = c;
  }
  if (best_distance <= std::max<std::size_t>(2, typed.size() / 3)) return best;
  for (const std::string& c : candidates)
    if (last_part(c) == last_part(typed)) return c;
  return {};
}

}  // namespace sievelab
