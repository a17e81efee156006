// Numbers as text: the shortest decimal that reads back to the same double (std::to_chars),
// so CSV, JSON-adjacent text and saved scenes lose no bits and carry no noise digits.
#pragma once
#include <cstdint>
#include <string>

namespace sievelab {

// Shortest round-trip form: 0.01, 1e-05, 28, -0, inf, nan.
std::string format_number(double x);
std::string format_number(float x);  // shortest for a float: 0.010625, not 0.010625000186264515
// The same, but always a TOML float: "28" becomes "28.0" (TOML would read "28" as an integer).
std::string format_toml_float(double x);
// x rounded to the decimals of `resolution` (> 0): the digits that resolution resolves, e.g.
// a run's time t = n dt accumulated in floating point, 0.029999999999998948 at dt = 1e-5,
// becomes 0.03 (and prints so). Decimals: ceil(-log10 resolution), at most 17.
double round_to_resolution(double x, double resolution);
// A 64-bit hash as 16 hex digits (summary.json's state_hash, the bed cache's file names).
std::string format_hex64(std::uint64_t h);

}  // namespace sievelab
