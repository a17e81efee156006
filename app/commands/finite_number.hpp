// A command-line number must be finite: CLI11's range and sign checks compare, and every
// comparison with NaN is false, so "nan" passed them and reached the run as a silent default
// (--frame-every nan drew at output.every_s) or a NaN in the arithmetic. Every floating-point
// option of `sievelab` and `sievelab-gui` carries this check.
#pragma once
#include <cmath>
#include <string>

#include <CLI/CLI.hpp>

namespace sievelab {

inline const CLI::Validator kFiniteNumber(
    [](std::string& text) -> std::string {
      double x = 0;
      if (!CLI::detail::lexical_cast(text, x)) return "";  // not a number: the option's conversion says so
      return std::isfinite(x) ? "" : "not a finite number: " + text;
    },
    "FINITE", "FiniteNumber");

}  // namespace sievelab
