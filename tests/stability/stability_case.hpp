// One case of the stability suite: build a scene, run it for a short time checking the facts
// of a stable run at every check, or catch the refusal before the first step.
#pragma once
#include <string>
#include <vector>

#include "core/model/scene.hpp"
#include "core/sim/simulation.hpp"

namespace sievelab::stability {

// A small bed of the paper's glass spheres on the woven mesh (28 Hz, 1.5 mm): 30 small and
// 30 large in a 6 cm column, dropped without settling (particles.settle = false) so that the
// run starts with every particle falling onto the moving mesh. Cases change one thing.
Scene small_bed();

struct Outcome {
  bool refused = false;          // thrown by the constructor: nothing ran
  std::string refusal;           // its message
  std::string refused_key;       // the SceneError's key ("" for a StabilityError)
  bool stopped = false;          // a stability guard tripped during the run
  std::string stop;
  std::uint64_t steps = 0;
  double dt_s = 0;
  std::vector<std::string> warnings;
  // facts, checked every kCheckEvery steps and at the end
  bool all_finite = true;        // positions, velocities, spins
  double worst_excess = 0;       // max of (E - E0 - work in) / reference: energy from no source
  int large_leaked = 0;          // particles classed large that went below the mesh
  int small_sieved = 0;
  int outside_wall = 0;          // particle centres beyond the column's wall (checks summed)
  int outside_domain = 0;        // above the domain's top or below its bottom
  int particles_start = 0, particles_end = 0;
  Sample last_sample;            // the diagnostics at the end
  double residual_relative = 0;  // final energy balance
  double work_in_j = 0;
  std::string describe() const;  // for failure messages
};

inline constexpr int kCheckEvery = 200;
// Energy may exceed what was put in by the integration's own error only: the run's warning
// threshold (core/sim/energy.hpp), 2% of what was put through.
// One thread: for beds this small the pool's hand-offs cost more than they share (and ctest
// runs two tests at once).
Outcome run_case(const Scene& scene, double duration_s, bool allow_unstable = false, int threads = 1);

// Sets what a refusal suggests: the last "time.dt_s = X", "material.youngs_modulus_pa = X" and
// "wall.youngs_modulus_pa = X" in its message. Returns false when it suggests none.
bool follow_advice(Scene& scene, const std::string& refusal);

// The facts of a stable run: it ran to the end with no guard tripping, every number finite
// (the diagnostics too), energy from no source within kEnergyWarningFraction of what was put
// through at every check and the final residual within it too (the run does not warn), no particle through the mesh that cannot pass it, none beyond the column's wall or
// out of the domain, and the mesh did work on the bed (the particles reached it).
// leaks_allowed: particles that can pass an aperture although classed large (diameter exactly
// the aperture) may pass; they must then be counted.
void expect_stable(const Outcome& o, int min_steps, bool leaks_allowed = false);

}  // namespace sievelab::stability
