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
void update_blocking(World& w);    // the map at the present time
Sample take_sample(World& w);      // updates the blocking map, returns the diagnostics now

}  // namespace sievelab
