// The bench scene (issue 7): the paper's 844-particle bed (563 x 10.5 mm + 281 x 7 mm glass,
// DESIGN.md) settled in a 0.2 m column, then vibrated at 28 Hz / 1.5 mm with dt = 1e-5 s, on
// a solid floor or one of the sieves. Scale K multiplies both counts and the column's area
// (diameter 0.2 sqrt(K) m), so the bed keeps its height — the peers' --scale does the same.
#pragma once
#include <string>
#include <vector>

#include "core/model/scene.hpp"
#include "core/sim/simulation.hpp"

namespace sievelab::bench {

// The scene before settling: generated bed on the closed shutter.
Scene bench_scene(MeshKind kind, int scale);

// The settled bed of bench_scene(kind, scale) as explicit particles (t = 0 state: the shutter
// gone, vibration starting). Settling is slow for large K, so the bed is cached as text in
// cache_dir (empty: no cache). Settled once per scale on the floor and moved to the sieve:
// every kind settles on the same flat shutter, so only the height differs.
std::vector<ExplicitParticle> settled_bed(MeshKind kind, int scale, const std::string& cache_dir, int threads);

// Bed statistics like the peers' (bench/README-peers.md): mean centre height above the
// floor's (mesh's) top, and particle/particle contacts per particle (centre distance <=
// sum of radii), wall contacts not counted.
struct BedStats {
  double mean_height_m = 0;
  double contacts_per_particle = 0;
};
BedStats bed_stats(const Simulation& sim);

// Reads / writes explicit particles, one per line: x y z vx vy vz wx wy wz d (SI, %.17g).
bool read_bed(const std::string& path, std::vector<ExplicitParticle>& out);
void write_bed(const std::string& path, const std::vector<ExplicitParticle>& bed);

}  // namespace sievelab::bench
