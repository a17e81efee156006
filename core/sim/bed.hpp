// The initial bed (DESIGN.md): particles placed at random without touching in the column,
// above the closed shutter, seeded; arranged at random, small on top or small at the bottom.
#pragma once
#include <cstddef>
#include <functional>
#include <vector>

#include "core/model/scene.hpp"
#include "core/sim/snapshot.hpp"

namespace sievelab {

struct BedParticle {
  double x_m, y_m, z_m, diameter_m;
  SizeClass size_class;
};

// Random sequential addition in a cylinder of radius region_radius_m starting at base_z_m
// (lowest allowed particle bottom), at a loose packing fraction kLoosePacking per layer.
// Layered arrangements fill one band per size class. Same seed, same bed, on any platform.
inline constexpr double kLoosePacking = 0.30;

// How far the placement has come: placed of total particles.
struct BedProgress {
  std::size_t placed = 0;
  std::size_t total = 0;
};
inline constexpr std::size_t kBedProgressEvery = 1 << 16;  // on_progress every this many particles, and at the end

std::vector<BedParticle> generate_bed(const ParticlesSection& spec, double region_radius_m, double base_z_m,
                                      const std::function<void(const BedProgress&)>& on_progress = {});
// The counts a generated bed has: particles.small_count and large_count, or, with
// particles.bed_volume_m3 > 0, both scaled by one factor f so that the spheres' volume
// f (n_s pi d_s^3 / 6 + n_l pi d_l^3 / 6) is bed_volume_m3, each rounded to the nearest whole
// sphere (the ratio n_l : n_s kept to within that rounding).
struct BedCounts {
  int small = 0, large = 0;
};
BedCounts bed_counts(const ParticlesSection& spec);

}  // namespace sievelab
