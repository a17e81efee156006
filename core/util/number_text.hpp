// Numbers in messages: three significant digits ("%.3g"), and lengths in millimetres.
#pragma once
#include <cstdio>
#include <string>

namespace sievelab {

inline std::string number_text(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", x);
  return text;
}

inline std::string mm_text(double x_m) { return number_text(1e3 * x_m) + " mm"; }

}  // namespace sievelab
