// Bed diagnostics (DESIGN.md "Definitions"): residue, blocking map and fraction, relative
// velocity of large against small, fraction of small particles at the bottom of the bed.
#pragma once
#include "core/sim/snapshot.hpp"

namespace sievelab {

class World;

// A particle blocks an aperture when it cannot pass it (diameter >= the largest passing
// diameter), its centre lies in the aperture's footprint (the lattice cell around it) and its
// lowest point lies below the mesh's top surface there by more than this fraction of the
// mesh's thickness (a particle merely resting on the top surface presses in by microns only).
inline constexpr double kBlockingDepthFraction = 0.05;

void init_apertures(World& w);     // the countable apertures and their lookup table
// The map at the present time, with each aperture's plug history (a plug: one particle blocking
// it at consecutive observations; its dwell runs from the first of them to now).
void update_blocking(World& w);
// One observation of the bed: the blocking map and the small particles' bottom flags
// (core/sim/bed_bottom.hpp). Made at each sample and, while cycle blocking is tracked, at
// each of the kCycleSubsamples phases per period (core/sim/cycle_blocking.hpp).
void observe_bed(World& w);
Sample take_sample(World& w);      // observes the bed, returns the diagnostics now

}  // namespace sievelab
