// Checks across keys that no single key's range can catch: the bed must fit the column,
// the central aperture must lie inside it, small particles must be smaller than large ones, and
// there must be a particle at all.
// Used by the scene loader, and by the window before it applies an edited scene.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "core/model/scene.hpp"

namespace sievelab {

// Random loose packing of monodisperse spheres is about 0.55-0.60 (Scott & Kilgour 1969;
// Onoda & Liniger 1990 give 0.555 at the loosest); a bed needs at least its particle volume
// over this fraction, and the generated bed starts looser still (placed without touching).
inline constexpr double kLoosePackingFraction = 0.55;

struct SceneProblem {
  std::string key;                   // the key the message names (the first one to change)
  std::string problem;               // what is wrong, with the numbers
  std::string allowed;               // what would be accepted
  std::vector<std::string> related;  // other keys in the conflict; the loader names the first
                                     // of key, related... that the file wrote (it has a line)
};

std::optional<SceneProblem> find_inconsistency(const Scene& scene);

}  // namespace sievelab
