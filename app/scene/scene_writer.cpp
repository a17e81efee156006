// Scene -> TOML: every key explicit, in schema order, numbers in their shortest round-trip
// form, so that loading what was saved gives the same scene bit for bit.
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "app/outputs/atomic_write.hpp"
#include "app/outputs/number_format.hpp"
#include "app/scene/scene_file.hpp"
#include "app/scene/scene_keys.hpp"

namespace sievelab {

namespace {

// A TOML basic string: quotes, backslashes and control characters escaped (TOML 1.0, "String").
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20 || u == 0x7f) {
      char escape[8];
      std::snprintf(escape, sizeof escape, "\\u%04x", u);
      out += escape;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string toml_text(const KeyValue& value) {
  if (const auto* b = std::get_if<bool>(&value)) return *b ? "true" : "false";
  if (const auto* i = std::get_if<std::int64_t>(&value)) return std::to_string(*i);
  if (const auto* d = std::get_if<double>(&value)) return format_toml_float(*d);
  return quoted(std::get<std::string>(value));
}

std::string vector_text(const std::array<double, 3>& v) {
  std::string out = "[";  // appended, not "[" + string&& (GCC 12 -Wrestrict false positive, bug 105651)
  for (std::size_t c = 0; c < 3; ++c) {
    if (c) out += ", ";
    out += format_toml_float(v[c]);
  }
  return out + "]";
}

}  // namespace

std::string scene_to_toml(const Scene& scene) {
  std::string out = "# sievelab scene (every key written; `sievelab keys` lists their ranges)\n";
  out += "name = " + quoted(scene.name) + "\n";
  std::string section;
  for (const SceneKey& key : scene_keys()) {
    if (key.section() != section) {
      section = key.section();
      out += "\n[" + section + "]\n";
    }
    out += key.name() + " = " + toml_text(key.get(scene)) + "\n";
  }
  for (const ExplicitParticle& p : scene.particle) {
    out += "\n[[particle]]\n";
    out += "position_m = " + vector_text(p.position_m) + "\n";
    out += "velocity_mps = " + vector_text(p.velocity_mps) + "\n";
    out += "angular_velocity_rps = " + vector_text(p.angular_velocity_rps) + "\n";
    out += "diameter_m = " + format_toml_float(p.diameter_m) + "\n";
  }
  for (const PlaneWall& w : scene.plane) {
    out += "\n[[plane]]\n";
    out += "point_m = " + vector_text(w.point_m) + "\n";
    out += "normal = " + vector_text(w.normal) + "\n";
  }
  return out;
}

void save_scene(const Scene& scene, const std::filesystem::path& path) {
  write_file_atomically(path, scene_to_toml(scene));
}

}  // namespace sievelab
