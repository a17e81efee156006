// Opt-in wall-clock timing of the step's stages (core/sim/step.cpp): accumulated seconds per
// stage and the steps they cover. Off by default, when a stage boundary costs one branch.
//
// A stage is timed by the thread that runs the step, from the end of the stage before it to
// its own end: a parallel pass's time includes the waits at its end-of-pass barrier (the
// slowest block sets it). The clock never touches the numbers: a run with timing on steps bit
// for bit as one without.
#pragma once
#include <array>
#include <chrono>
#include <cstdint>

namespace sievelab {

// The stages as the step separates them, in its order. Pass C fuses the pairs inside each
// block with the walls, the mesh, gravity and the second kick (contact_pass.cpp): one stage.
enum class Stage : std::uint8_t {
  integration,       // pass A: the first half kick and the drift (paper Eqs. 11-14), NaN guard
  mesh_motion,       // the mesh and column to t + dt
  neighbour_list,    // the Verlet list and pair table rebuild, when the list is stale
  pair_contacts,     // pass B: particle-particle pairs that cross blocks (the slowest block's, in the job of B and C)
  contacts_and_kick, // pass C: pairs inside a block, walls, mesh, gravity, second kick; overlap guard
  diagnostics,       // the clock, the sieve's tallies, the energy ledger, cycle blocking
};
inline constexpr int kStageCount = 6;

// The stage's name for tables and JSON keys (snake_case).
constexpr const char* stage_name(Stage s) {
  constexpr const char* names[kStageCount] = {"integration",    "mesh_motion",       "neighbour_list",
                                              "pair_contacts",  "contacts_and_kick", "diagnostics"};
  return names[static_cast<int>(s)];
}

struct StageTimes {
  std::array<double, kStageCount> seconds{};  // accumulated wall time per stage
  std::uint64_t steps = 0;                    // whole steps the sums cover

  double& operator[](Stage s) { return seconds[static_cast<int>(s)]; }
  double operator[](Stage s) const { return seconds[static_cast<int>(s)]; }
  double total_s() const {
    double sum = 0;
    for (double x : seconds) sum += x;
    return sum;
  }
};

// Times the stages of one step into `times` (nullptr: timing off, every lap a branch).
class StageClock {
 public:
  using Clock = std::chrono::steady_clock;
  explicit StageClock(StageTimes* times) : times_(times) {
    if (times_) last_ = Clock::now();
  }
  // The time since the previous lap (or the start) goes to stage s.
  void lap(Stage s) {
    if (!times_) return;
    const Clock::time_point now = Clock::now();
    (*times_)[s] += std::chrono::duration<double>(now - last_).count();
    last_ = now;
  }
  // Of the time since the previous lap, seconds go to stage s; the rest stays for the next lap
  // (a stage that ran inside a job of the next one: pass B in passes B and C).
  void credit(Stage s, double seconds) {
    if (!times_) return;
    (*times_)[s] += seconds;
    last_ += std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  }
  void count_step() {
    if (times_) ++times_->steps;
  }

 private:
  StageTimes* times_;
  Clock::time_point last_{};
};

}  // namespace sievelab
