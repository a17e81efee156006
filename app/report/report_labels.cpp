#include "app/report/report_labels.hpp"

#include <cstdio>
#include <cstdlib>

namespace sievelab {

namespace {

// value x scale with unit, shortest of %g; the value as written when it is not a number.
std::string scaled(const std::string& value, double scale, const char* unit) {
  char* end = nullptr;
  const double x = std::strtod(value.c_str(), &end);
  if (end == value.c_str() || *end != '\0') return value;
  char text[48];
  std::snprintf(text, sizeof text, "%.4g %s", x * scale, unit);
  return text;
}

}  // namespace

std::string override_words(const std::string& set) {
  const std::size_t eq = set.find('=');
  if (eq == std::string::npos) return set;
  const std::string key = set.substr(0, eq);
  std::string value = set.substr(eq + 1);
  if (value.size() >= 2 && value.front() == '"' && value.back() == '"') value = value.substr(1, value.size() - 2);
  if (key == "vibration.frequency_hz") return "F = " + scaled(value, 1, "Hz");
  if (key == "vibration.amplitude_m") return "A = " + scaled(value, 1e3, "mm");
  if (key == "mesh.kind") return value + " mesh";
  if (key == "mesh.aperture_m") return "w = " + scaled(value, 1e3, "mm");
  if (key == "time.dt_s") return "Δt = " + scaled(value, 1, "s");
  const std::size_t dot = key.rfind('.');
  return (dot == std::string::npos ? key : key.substr(dot + 1)) + " = " + value;
}

std::string point_label(const std::vector<std::string>& sets, const std::string& fallback) {
  std::string label;
  for (const std::string& set : sets) label += (label.empty() ? "" : ", ") + override_words(set);
  return label.empty() ? fallback : label;
}

}  // namespace sievelab
