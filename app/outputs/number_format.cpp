#include "app/outputs/number_format.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstdio>

namespace sievelab {

std::string format_number(double x) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, result.ptr);
}

std::string format_number(float x) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, result.ptr);
}

double round_to_resolution(double x, double resolution) {
  if (!(resolution > 0) || !std::isfinite(x)) return x;
  const int decimals = std::clamp(static_cast<int>(std::ceil(-std::log10(resolution) - 1e-9)), 0, 17);
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, x);  // correctly rounded (glibc)
  return std::strtod(buffer, nullptr);
}

std::string format_toml_float(double x) {
  std::string text = format_number(x);
  if (text.find_first_of(".eni") == std::string::npos) text += ".0";  // not 1e-05, inf, nan
  return text;
}

std::string format_hex64(std::uint64_t h) {
  char text[20];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

}  // namespace sievelab
