// An immutable copy of what a viewer needs, published by the simulation after a step.
// Renderers and the window read only this, never the live state.
#pragma once
#include <cstdint>
#include <vector>

#include "core/mesh/mesh.hpp"

namespace sievelab {

// One sample of the bed diagnostics (DESIGN.md "Definitions").
struct Sample {
  double t_s = 0;
  double residue = 1;                // small particles above the mesh / small particles at t = 0
  double blocked_fraction = 0;       // blocked / countable apertures
  double rel_velocity_mps = 0;       // mean vz of large minus small particles on the mesh
  double small_bottom_fraction = 0;  // small on the mesh within one large diameter of its top
  // Table 2 candidates (docs/blocking.md), cumulative since t = 0 over the small particles at t = 0,
  // sieved ones counted: reached the bottom zone above / touched the mesh, at any observation
  double small_reached_bottom_fraction = 0;
  double small_touched_mesh_fraction = 0;
  int particles_left = 0;
  int blocked_apertures = 0;
};

// One countable aperture and what blocks it.
struct ApertureState {
  ApertureIndex index;
  float centre_x_m = 0, centre_y_m = 0;
  bool blocked = false;
  std::uint32_t particle_id = 0;  // valid when blocked
  double blocked_since_s = 0;     // valid when blocked
  // Plug history (DESIGN.md "cycle-resolved blocking"): a plug is one particle blocking the
  // aperture continuously; the dwell of the current plug is t - blocked_since_s.
  double dwell_s = 0;                 // of the current plug; 0 when open
  double longest_dwell_s = 0;         // of any plug so far, the current one included
  std::uint32_t distinct_plugs = 0;   // distinct particles that have plugged it so far
};

// Blocking over one vibration period T = 1/F (DESIGN.md "cycle-resolved blocking"): B(t) swings
// within a period at Gamma > 1, so its trend is read per period.
struct CycleSample {
  int cycle = 0;                    // 0, 1, ... from t = 0 (a change of F starts a new one)
  double t_start_s = 0, t_end_s = 0;
  double frequency_hz = 0;          // of this period
  double blocked_mean = 0;          // time mean of B over the period
  double blocked_max = 0;           // largest B in the period
  double blocked_persistent = 0;    // apertures blocked through the whole period / countable
  int plugs_started = 0;            // plugs (one particle in one aperture) begun within the period
  double dwell_mean_s = 0;          // mean dwell of the plugs in place at the period's end (0: none)
};

enum class SizeClass : std::uint8_t { small = 0, large = 1 };

struct Snapshot {
  std::uint64_t step = 0;
  double t_s = 0;
  // particles (structure of arrays, n each), floats are enough to draw
  std::vector<float> x_m, y_m, z_m, radius_m, speed_mps;
  std::vector<SizeClass> size_class;
  std::vector<std::uint32_t> id;
  // the sieve and the column
  MeshGeometry mesh;
  double mesh_z_m = 0;               // vibration displacement of mesh and column at t_s
  bool column_enabled = true;
  double column_diameter_m = 0.2, column_height_m = 0.15;
  std::vector<ApertureState> apertures;
  // diagnostics: the newest sample and the curve so far
  Sample latest;
  std::vector<Sample> curve;
  std::vector<CycleSample> cycles;   // completed vibration periods, oldest first
};

}  // namespace sievelab
