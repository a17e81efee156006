#include "core/sim/memory_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/mesh/mesh.hpp"
#include "core/sim/bed.hpp"
#include "core/sim/particles.hpp"
#include "core/sim/pair_kernel.hpp"
#include "core/sim/snapshot.hpp"

namespace sievelab {

namespace {

// Per particle: every array of Particles (particles.hpp), the reorder's work space (a gathered
// array, a permutation and a flag), the step's per-particle arrays (alive, elastic energy) and
// the neighbour list's per-particle arrays (offset, cross_begin, cross_slot, cross_in_offset,
// and the rebuild's living, cell_index, order and renumber).
constexpr std::uint64_t kParticleBytes =
    24 * sizeof(double) + sizeof(std::uint32_t) + sizeof(SizeClass) + kWallSlots * sizeof(WallHistory) +
    sizeof(std::uint8_t) + (sizeof(double) + sizeof(std::uint32_t) + sizeof(std::uint8_t)) +
    (sizeof(std::uint8_t) + sizeof(double)) + 8 * sizeof(std::uint32_t);
// Per pair: owner, partner, the tangential history (3 doubles), touching, the pair's kind, and
// the history kept across a rebuild (owner, partner, xi) for a pair in contact.
constexpr std::uint64_t kPairBytes = 2 * sizeof(std::uint32_t) + 3 * sizeof(double) + sizeof(std::uint8_t) +
                                     sizeof(std::uint32_t) + (2 * sizeof(std::uint32_t) + 3 * sizeof(double));
// Per cell: cell_start and fill.
constexpr std::uint64_t kCellBytes = 2 * sizeof(std::uint32_t);
// Placing a generated bed (bed.cpp): the placed particle, its item in the per-class list and in
// the insertion group, and the hash grid's entry (an index in a cell's vector; a node per cell
// of about one particle: key, vector, next pointer, bucket).
constexpr std::uint64_t kPlacementBytes = sizeof(BedParticle) + 2 * (sizeof(double) + 8) + sizeof(int) +
                                          (sizeof(long) + 3 * sizeof(void*) + sizeof(void*) + sizeof(void*));

}  // namespace

MemoryEstimate estimate_memory(const Scene& scene) {
  MemoryEstimate e;
  const bool explicit_bed = !scene.particle.empty();
  e.particles = explicit_bed ? scene.particle.size()
                             : static_cast<std::uint64_t>(std::max<std::int64_t>(0, scene.particles.small_count)) +
                                   static_cast<std::uint64_t>(std::max<std::int64_t>(0, scene.particles.large_count));
  e.pairs = static_cast<std::uint64_t>(kPairsPerParticle * static_cast<double>(e.particles));
  e.cells = 8 * e.particles + 64;
  const bool has_apertures =
      scene.mesh.kind == MeshKind::woven || scene.mesh.kind == MeshKind::plate || scene.mesh.kind == MeshKind::bead;
  if (has_apertures) {
    // apertures over the column's width (or the default's without a column), one pitch each
    const MeshGeometry g = make_mesh_geometry(scene.mesh, 0.5 * scene.column.diameter_m);
    const double pitch = g.pitch_m > 0 ? g.pitch_m : scene.mesh.aperture_m;
    const double side = std::ceil(scene.column.diameter_m / pitch) + 3;
    e.lookup_cells = static_cast<std::uint64_t>(side * side);
    e.apertures = e.lookup_cells;
  }
  const std::uint64_t mesh_bytes = e.apertures * sizeof(ApertureState) + e.lookup_cells * sizeof(int);
  const std::uint64_t state_bytes = e.particles * kParticleBytes + e.pairs * kPairBytes + e.cells * kCellBytes;
  // the bed is placed before the state exists, then copied into it: both at once for a moment
  const std::uint64_t build_bytes = explicit_bed ? 0 : e.particles * (kPlacementBytes + kParticleBytes);
  e.bytes = std::max(state_bytes, build_bytes) + mesh_bytes;
  return e;
}

std::string MemoryEstimate::describe() const {
  char text[256];
  std::snprintf(text, sizeof text,
                "%llu particles, %llu neighbour pairs, %llu cells, %llu apertures: about %llu bytes (%.3g GiB)",
                static_cast<unsigned long long>(particles), static_cast<unsigned long long>(pairs),
                static_cast<unsigned long long>(cells), static_cast<unsigned long long>(apertures),
                static_cast<unsigned long long>(bytes), static_cast<double>(bytes) / (1024.0 * 1024 * 1024));
  return text;
}

}  // namespace sievelab
