#include "app/outputs/number_format.hpp"

#include <charconv>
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
