// Words for a sweep point's overrides, as a reader of the report says them: "F = 20 Hz, A =
// 1.5 mm, plate mesh" rather than the folder name "frequency_hz=20,amplitude_m=0.0015,kind=plate".
#pragma once
#include <string>
#include <vector>

namespace sievelab {

// One override "section.key=value" in words: "F = 20 Hz" (vibration.frequency_hz), "A = 1.5 mm"
// (vibration.amplitude_m), "plate mesh" (mesh.kind), "w = 8.5 mm" (mesh.aperture_m), "Δt = 1e-05 s"
// (time.dt_s); any other key as "key = value" with its last part.
std::string override_words(const std::string& set);

// The overrides in words, joined by ", "; `fallback` (e.g. the preset's name) when there are none.
std::string point_label(const std::vector<std::string>& sets, const std::string& fallback);

}  // namespace sievelab
