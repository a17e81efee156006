// "Small particles moving to the bottom of the bed" (paper Table 2), which the paper does not
// define: two cumulative candidates beside the instantaneous small_bottom_fraction
// (diagnostics.hpp). Each small particle carries two flags, set at any observation of the bed
// (every sample, and the cycle observations while they are tracked) and never cleared:
//   bottom: its centre lay within one large diameter of the mesh's top surface (the zone of
//           small_bottom_fraction), i.e. it was in the lowest layer of the bed;
//   mesh:   it was in contact with the mesh (a live mesh slot of its contact history).
// A fraction is (flagged small particles still above the mesh + small particles sieved) / small
// particles at t = 0: a sieved particle has passed the mesh, so it has reached both.
#pragma once
#include <vector>

#include "core/sim/snapshot.hpp"

namespace sievelab {

class World;

inline constexpr unsigned char kReachedBottom = 1, kTouchedMesh = 2;

struct SmallReached {
  double bottom = 0;  // reached the bottom zone, sieved counted
  double mesh = 0;    // touched the mesh, sieved counted
};

void mark_small_reached(World& w);                 // sets the flags from the bed now
SmallReached small_reached_fractions(const World& w);

// The three candidates over a run (summary.json "bed_bottom", docs/blocking.md): time means
// over the samples (trapezoidal in t) and the cumulative ones' final values.
struct BedBottomSummary {
  double small_bottom_mean = 0;           // time mean of small_bottom_fraction
  double small_reached_bottom_mean = 0;   // time mean of small_reached_bottom_fraction
  double small_touched_mesh_mean = 0;     // time mean of small_touched_mesh_fraction
  double small_reached_bottom_final = 0, small_touched_mesh_final = 0;
};
BedBottomSummary summarise_bed_bottom(const std::vector<Sample>& curve);

}  // namespace sievelab
