// Cycle-resolved blocking (DESIGN.md "Definitions", docs/blocking.md): the blocking map observed
// at a fixed number of phases per vibration period, and per period the time mean and maximum of
// B and the fraction of apertures blocked through the whole period.
//
// A period is one turn of the vibration phase phi(t) (core/sim/vibration.hpp): period k runs
// from the step where phi first reaches 2 pi k to the step where it first reaches 2 pi (k + 1).
// A live change of F changes only when that happens (phi is integrated through the smoothstep
// ramp), so no period straddles two definitions and none is cut short.
//
// Within a period the map is observed at the first step at or past each phase 2 pi (k + j/N),
// j = 0 .. N-1, N = kCycleSubsamples, independent of output.every_s; the observation at
// j = 0 closes the previous period and opens the next, so a period has N + 1 observations
// (both ends included). Between observations a blocker is taken to stay.
#pragma once
#include <cstdint>
#include <vector>

#include "core/sim/snapshot.hpp"

namespace sievelab {

class World;

// Observations per period. At Gamma = A (2 pi F)^2 / g of 2 to 6 the bed is in contact with the
// mesh for 20 to 60 % of a period (paper Fig. 9); 32 phases give 6 or more observations of
// each contact phase (16 would give 3), and the scan is one pass over the particles per
// observation: 32 per period is one scan per ~110 steps at 28 Hz and dt = 1e-5 s.
inline constexpr int kCycleSubsamples = 32;

// What the tracker carries between steps (saved in the state file with the rest of State).
struct CycleBlocking {
  bool enabled = false;
  std::int64_t turn = 0;            // whole turns of phi seen since tracking began (plus phi's at start)
  double phase_mod_rad = 0;         // phi mod 2 pi at the last step
  std::int64_t last_slot = -1;      // turn * N + j of the last observation
  std::int64_t last_turn = -1;      // turn of the last observation fed to add_cycle_observation
  // the open period (valid when open)
  bool open = false;
  std::int64_t open_turn = 0;
  double t_start_s = 0, phase_start_rad = 0, t_last_s = 0, b_last = 0;
  double b_integral_s = 0, b_max = 0;
  std::uint64_t plug_starts_at_open = 0;
  std::vector<std::uint8_t> throughout;  // per aperture: blocked at every observation so far
  std::vector<CycleSample> completed;    // oldest first
};

// One observation of the map at phase slot `slot` (0 .. N-1) of turn `turn`, at t_s; phase_rad
// is phi mod 2 pi then, plug_starts the count of plugs begun so far (ApertureState history). A
// new turn closes the open period into c.completed and opens the next (a first observation
// in mid-period, when tracking starts there, opens nothing). Pure: for tests and the tracker.
void add_cycle_observation(CycleBlocking& c, const std::vector<ApertureState>& map, std::int64_t turn, int slot,
                           double t_s, double phase_rad, std::uint64_t plug_starts);

// The run's blocking in a few numbers (summary.json "blocking", docs/blocking.md).
struct BlockingSummary {
  int cycles = 0;                   // completed periods
  double cycle_mean = 0;            // mean over periods of blocked_mean
  double persistent_mean = 0;       // mean over periods of blocked_persistent
  double window_s = 0;              // the "last" statistics cover periods ending in the last window_s
  int cycles_last = 0;
  double cycle_mean_last = 0, cycle_max_last = 0, persistent_last = 0;
  std::uint64_t plugs_started = 0;  // plugs begun over the run (all apertures)
  double plugged_fraction = 0;      // apertures plugged at least once / countable
  double distinct_plugs_mean = 0;   // mean over plugged apertures of distinct_plugs
  double dwell_mean_s = 0;          // mean dwell of the plugs in place at the end (0: none)
  double longest_dwell_s = 0;       // longest plug of any aperture
};
BlockingSummary summarise_blocking(const std::vector<CycleSample>& cycles, const std::vector<ApertureState>& map,
                                   std::uint64_t plug_starts, double window_s);

// Starts tracking from now: at once when phi is on an observation phase (as at t = 0).
void start_cycle_blocking(World& w);
// After each step while tracking: observes the map when phi passed an observation phase.
void advance_cycle_blocking(World& w);

}  // namespace sievelab
