// The memory a scene needs, estimated before anything is allocated: the particles' arrays, the
// neighbour list's pairs, the cell grid, the blocking map's tables and, while a generated bed is
// placed, the placement's own work space. Sizes come from the structures themselves (sizeof),
// the counts from the scene. Measured against the peak resident size of runs (docs/guarantees-scene.md):
// the README's 0.98 KiB per particle at 84,400 particles.
#pragma once
#include <cstdint>
#include <string>

#include "core/model/scene.hpp"

namespace sievelab {

struct MemoryEstimate {
  std::uint64_t particles = 0;
  std::uint64_t pairs = 0;       // neighbour-list pairs (kPairsPerParticle each, a dense bed's upper end)
  std::uint64_t cells = 0;       // the neighbour search's cell grid (at most 8 per particle + 64)
  std::uint64_t apertures = 0;   // countable apertures of the blocking map
  std::uint64_t lookup_cells = 0;  // its dense (i, j) look-up table
  std::uint64_t bytes = 0;       // the peak: the state and work space, or the bed placement's, the larger
  std::string describe() const;  // "N particles, M pairs, ... : B bytes (X GiB)"
};

// Half-list pairs per particle within r_i + r_j + skin in a settled bed (a random close packing
// has 6-7 contacts per sphere, about 7 centres within the skin's reach; pairs are counted once,
// and a bidisperse bed's small spheres among large ones have more): an upper value.
inline constexpr double kPairsPerParticle = 8;

MemoryEstimate estimate_memory(const Scene& scene);

}  // namespace sievelab
