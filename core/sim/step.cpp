// One fixed step, velocity Verlet (kick-drift-kick, symplectic for the conservative part), in
// the order of the paper's flow chart (Fig. 3) and of step_world below:
//   integrate, first half   kick half a step and drift            (paper Eqs. 11-14)
//   move the mesh           mesh and column to t + dt             (z = A sin(2 pi F t))
//   build neighbour lists   when some particle moved more than skin/2
//   contact forces          particle-particle, particle-wall, particle-mesh, gravity (Eqs. 1-10),
//                           and the second half kick with them
//   record diagnostics      the sieve's counts, the energy ledger's check
// Forces use the half-step velocity for the dashpots (as LIGGGHTS' nve/sphere does).
//
// The work runs in three parallel passes over blocks of particles (verlet_list.hpp, cut where
// block_balance.hpp says): A (core/sim/step_passes.cpp), B and C (core/sim/contact_pass.cpp).
// Pass C is specialised at compile time on the scene's features (mesh kind, column, planes):
// what a scene does not have is not in its loop.
//
// With World::time_stages, each stage's wall time is summed into World::stage_times
// (stage_times.hpp) by the thread that runs the step.
#include <cmath>
#include <sstream>
#include <string>

#include "core/sim/block_balance.hpp"
#include "core/sim/energy.hpp"
#include "core/sim/step_passes.hpp"
#include "core/sim/world.hpp"

namespace sievelab {

namespace {

[[noreturn]] void stop(const World& w, long particle_id, const std::string& cause) {
  std::ostringstream os;
  os << "stability guard: step " << w.state.step << " (t = " << w.state.t_s << " s)";
  if (particle_id >= 0) os << ", particle " << particle_id;
  os << ": " << cause;
  throw StabilityError(os.str(), w.state.step, particle_id);
}

void stop_if_not_finite(const World& w, const Guard& moved) {
  if (moved.nan_id >= 0) stop(w, moved.nan_id, "position or velocity is not a number (NaN/inf)");
}

void stop_if_too_deep(const World& w, const Guard& forces) {
  if (forces.worst_overlap <= w.model.overlap_limit) return;
  std::ostringstream os;
  os << "overlap " << forces.worst_overlap << " of its radius exceeds the limit " << w.model.overlap_limit
     << " (dt " << w.model.dt_s << " s, critical " << w.model.time_step.critical_s
     << " s; a smaller dt or a stiffer material would keep contacts shallow)";
  stop(w, forces.worst_overlap_id, os.str());
}

// The list holds every pair within reach while no particle has moved more than skin/2 since
// it was built (verlet_list.hpp).
bool list_is_stale(const World& w, const Guard& moved) {
  const double half_skin = 0.5 * w.state.neighbours.skin_m;
  return moved.max_disp2 > half_skin * half_skin;
}

void advance_clock(State& s) {
  if (s.vibration.running) s.t_s = s.vibration.t_s;
  if (s.settled || !s.shutter_closed) ++s.step; else ++s.settle_steps;
}

// Counts and removes what passed below the mesh; checks that nothing left the domain.
// Runs only when pass C flagged a particle (its tests there are the same or wider).
void sieve(World& w) {
  State& s = w.state;
  Particles& p = s.particles;
  const Model& model = w.model;
  const double zm = s.vibration.z_m();
  const double below = zm + model.mesh.bottom_z_m;
  bool removed = false;
  s.alive.assign(p.size(), 1);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (model.column && std::hypot(p.x[i], p.y[i]) > model.column_radius_m + 0.5 * p.radius[i])
      stop(w, p.id[i], "left the column through its side wall (overlap with the wall beyond half its radius)");
    if (p.z[i] > model.domain_top_m)
      stop(w, p.id[i], "left the domain upwards (z above " + std::to_string(model.domain_top_m) + " m)");
    if (p.z[i] < model.domain_bottom_m)
      stop(w, p.id[i], "left the domain downwards (z below " + std::to_string(model.domain_bottom_m) + " m, no mesh under it)");
    if (p.z[i] + p.radius[i] < below) {
      s.alive[i] = 0;
      removed = true;
      if (p.size_class[i] == SizeClass::small) ++s.small_sieved; else ++s.large_leaked;
      s.removed_energy_j += particle_energy_j(w, i);
      s.removed_work_j += p.work_in[i];
      s.removed_dissipated_j += p.dissipated[i];
    }
  }
  if (removed) rebuild_neighbours(w);
}

// The sieve's tallies (when pass C flagged a case) and, every 1000 steps, the energy ledger.
void record_diagnostics(World& w, const Guard& forces) {
  if (forces.sieve_flag) sieve(w);
  if (w.state.step % 1000 == 0 && w.state.step > 0) check_energy(w);
}

}  // namespace

void rebuild_neighbours(World& w) {
  State& s = w.state;
  if (s.alive.size() != s.particles.size()) s.alive.assign(s.particles.size(), 1);
  if (s.particles.wall_live.size() != s.particles.size()) s.particles.wall_live.assign(s.particles.size(), kWallSlots);
  // where to cut the blocks this time; one thread runs them all: one block (the bits are the
  // same for any cut, PinnedHash.AnyCutOfTheBlocksKeepsTheBits), also while set_solo_stepping
  // has it so
  if (w.pool->size() == 1) s.neighbours.one_block = true;
  rebalance_blocks(w.balance, s.neighbours);
  build_verlet_list(s.neighbours, s.particles, s.alive);
  build_pair_table(w);  // what each pair's contact needs that only the pair decides
}

void set_solo_stepping(World& w, bool on) {
  if (w.pool->solo() == on) return;
  w.pool->set_solo(on);
  if (w.pool->size() == 1) return;
  // one block while one thread runs them all, as on a pool of one (rebuild_neighbours): the
  // window's steps beside its renderer; the blocks of all threads again when they come back
  w.state.neighbours.one_block = on;
  recut_blocks(w.state.neighbours, w.state.particles.size());
}

void compute_forces(World& w, Guard& guard) { contact_forces(w, guard, /*kick=*/false); }

void step_world(World& w) {
  StageClock clock(w.time_stages ? &w.stage_times : nullptr);
  Guard moved;
  integrate_first_half(w, moved);
  stop_if_not_finite(w, moved);
  clock.lap(Stage::integration);
  w.state.vibration.advance(w.model.dt_s);  // move the mesh
  clock.lap(Stage::mesh_motion);
  if (list_is_stale(w, moved)) rebuild_neighbours(w);
  clock.lap(Stage::neighbour_list);
  Guard forces;
  contact_forces(w, forces, /*kick=*/true, &clock);  // and the second half of the integration
  stop_if_too_deep(w, forces);
  clock.lap(Stage::contacts_and_kick);
  advance_clock(w.state);
  record_diagnostics(w, forces);
  clock.lap(Stage::diagnostics);
  clock.count_step();
}

}  // namespace sievelab
