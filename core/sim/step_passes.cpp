// The scheduling of the step's passes: one task per block of the neighbour list
// (ThreadPool::run_tasks), whichever thread claims it; each block's guard in a slot of its own,
// combined in block order, so the result is the same for any number of threads. And pass A,
// the kick and drift (paper Eqs. 11-14).
#include "core/sim/step_passes.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>

#include "core/sim/block_balance.hpp"
#include "core/sim/step_kernels.hpp"
#include "core/sim/wall_contacts.hpp"
#include "core/util/cpu_clones.hpp"

namespace sievelab {

using namespace step_detail;

namespace {

// max with ties broken by the smaller id: the same for any split of the work
void combine(Guard& into, const Guard& part) {
  if (part.worst_overlap > into.worst_overlap ||
      (part.worst_overlap == into.worst_overlap && part.worst_overlap_id >= 0 &&
       (into.worst_overlap_id < 0 || part.worst_overlap_id < into.worst_overlap_id))) {
    into.worst_overlap = part.worst_overlap;
    into.worst_overlap_id = part.worst_overlap_id;
  }
  if (part.nan_id >= 0 && (into.nan_id < 0 || part.nan_id < into.nan_id)) into.nan_id = part.nan_id;
  into.max_disp2 = std::max(into.max_disp2, part.max_disp2);
  into.sieve_flag = into.sieve_flag || part.sieve_flag;
}

// The largest squared displacement of particles [begin, end) since the list was built, and
// whether all their positions and velocities are finite (the first that is not, by id, into
// nan_id).
//
// In kLanes running maxima, lane l taking every kLanes-th particle, so that the compiler
// vectorises the scan (one running maximum is a chain it leaves scalar; the lanes made the
// floor bed's step 5 % faster). For finite values the largest is the largest in any order,
// and a NaN stops the step whatever the maximum. Finiteness without a compare:
// 0 * d2 + 0 * (vx + vy + vz) is 0 (or -0) for finite values and NaN for an infinity or a
// NaN, and a NaN stays in a sum.
inline Guard scan_displacements(const Particles& particles, const View& p, std::size_t begin, std::size_t end) {
  const double *__restrict x0 = particles.x0.data(), *__restrict y0 = particles.y0.data(), *__restrict z0 = particles.z0.data();
  const auto disp2 = [&](std::size_t i) {
    const double dx = p.x[i] - x0[i], dy = p.y[i] - y0[i], dz = p.z[i] - z0[i];
    return dx * dx + dy * dy + dz * dz;
  };
  constexpr std::size_t kLanes = 8;
  double lane_max[kLanes] = {}, lane_poison[kLanes] = {};
  const auto scan = [&](std::size_t l, std::size_t q) {
    const double d2 = disp2(q);
    lane_max[l] = d2 > lane_max[l] ? d2 : lane_max[l];
    lane_poison[l] += 0.0 * d2 + 0.0 * (p.vx[q] + p.vy[q] + p.vz[q]);
  };
  std::size_t i = begin;
  for (; i + kLanes <= end; i += kLanes)
    for (std::size_t l = 0; l < kLanes; ++l) scan(l, i + l);
  for (std::size_t l = 0; i < end; ++i, ++l) scan(l, i);  // the tail, into the first lanes
  double max_d2 = 0, poison = 0;
  for (std::size_t l = 0; l < kLanes; ++l) {
    max_d2 = lane_max[l] > max_d2 ? lane_max[l] : max_d2;
    poison += lane_poison[l];
  }
  Guard local;  // (see contact_forces)
  local.max_disp2 = max_d2;
  if (poison != 0) {  // the first (lowest id) particle that is not finite; the step stops
    const std::uint32_t* __restrict id = particles.id.data();
    for (std::size_t q = begin; q < end; ++q) {
      const double d2 = disp2(q);
      if ((!std::isfinite(d2) || !std::isfinite(p.vx[q] + p.vy[q] + p.vz[q])) && (local.nan_id < 0 || id[q] < local.nan_id))
        local.nan_id = id[q];
    }
  }
  return local;
}

// Pass A over one block: kick and drift, then the scan of the displacements.
SIEVELAB_FLATTEN SIEVELAB_CPU_CLONES Guard kick_drift_block(World& w, int block) {
  const VerletList& list = w.state.neighbours;
  const std::uint32_t begin = list.block_start[block], end = list.block_start[block + 1];
  const bool down = walks_down(w, block);
  Particles& particles = w.state.particles;
  const double dt = w.model.dt_s, h = 0.5 * dt;
  const View p = view_of(particles, w.state.neighbours);
  kick_and_drift(p.vx, p.x, p.fx, p.inv_mass, h, dt, begin, end, down);
  kick_and_drift(p.vy, p.y, p.fy, p.inv_mass, h, dt, begin, end, down);
  kick_and_drift(p.vz, p.z, p.fz, p.inv_mass, h, dt, begin, end, down);
  spin_kick(p, h, begin, end, down);
  return scan_displacements(particles, p, begin, end);
}

PassConstants pass_constants(const World& w, bool kick) {
  const Model& m = w.model;
  const State& s = w.state;
  PassConstants pc;
  pc.dt = m.dt_s;
  pc.h = 0.5 * m.dt_s;
  pc.g = m.g_mps2;
  pc.zm = s.vibration.z_m();
  pc.vzm = s.vibration.vz_mps();
  pc.shutter = s.shutter_closed;
  pc.shutter_top = pc.zm + m.shutter_z_m;
  pc.kick = kick;
  pc.below = pc.zm + m.mesh.bottom_z_m;
  return pc;
}

}  // namespace

void integrate_first_half(World& w, Guard& guard) {
  std::array<Guard, kMaxThreads>& parts = w.thread_guards;
  const int blocks = w.state.neighbours.blocks();
  w.pool->run_tasks(blocks, [&](int b) { parts[b] = kick_drift_block(w, b); });
  for (int b = 0; b < blocks; ++b) combine(guard, parts[b]);
}

void contact_forces(World& w, Guard& guard, bool kick, StageClock* clock) {
  State& s = w.state;
  VerletList& list = s.neighbours;
  const std::size_t n = s.particles.size();
  w.cross_results.resize(list.cross_pairs());
  w.elastic.resize(n);
  if (s.particles.wall_live.size() != n) s.particles.wall_live.assign(n, kWallSlots);
  const PassConstants pc = pass_constants(w, kick);
  const BlockPass pass = pick_block_pass(w.model, w.generic_step);
  std::array<Guard, kMaxThreads>& parts = w.thread_guards;
  const int blocks = list.blocks();
  const bool crossing = list.cross_pairs() > 0;
  // pass C's time per block, for the next cut (block_balance.hpp): only while the blocks run on
  // threads of their own
  BlockBalance* const timed = w.pool->size() > 1 && !w.pool->solo() ? &w.balance : nullptr;
  // With a block per thread, passes B and C as one job, a block's C waiting only for the B of
  // the blocks before it: its C1 reads their slots, and their B read its velocities, which its
  // C5 kicks (a later block's B touches nothing a C writes). A barrier between the passes would
  // also hold each block for the B of the blocks after it. The tasks of every thread come in
  // block order (ThreadPool::work_on), so the lowest block not done never waits. With more
  // blocks than threads a thread's later blocks would wait for the others' whole share (their
  // B come after their C): then B for all, and C.
  const bool one_job = blocks <= w.pool->size();
  if (crossing && !one_job) {
    w.pool->run_tasks(blocks, [&](int b) {
      Guard local;  // on the thread's own stack: the guards side by side in parts share a cache line
      cross_pairs(w, b, local);
      parts[b] = local;
    });
    if (clock) clock->lap(Stage::pair_contacts);
  }
  const std::uint64_t this_pass = ++w.contact_passes;
  std::array<double, kMaxThreads> cross_s;  // each block's B, for the stage clock (written with it on)
  w.pool->run_tasks(blocks, [&](int b) {
    Guard local;  // on the thread's own stack: the guards side by side in parts share a cache line
    if (crossing && !one_job) {
      local = parts[b];  // its B's guard
    } else if (crossing) {
      const StageClock::Clock::time_point start = clock ? StageClock::Clock::now() : StageClock::Clock::time_point{};
      cross_pairs(w, b, local);
      if (clock) cross_s[b] = std::chrono::duration<double>(StageClock::Clock::now() - start).count();
      w.cross_ready[b].pass.store(this_pass, std::memory_order_release);
      for (int before = 0; before < b; ++before)
        spin_until([&] { return w.cross_ready[before].pass.load(std::memory_order_acquire) == this_pass; });
    }
    const BlockTimer timer(timed, b);
    pass(w, pc, b, local);
    parts[b] = local;
  });
  // the stage clock: the slowest block's B is pass B's time, the rest of the job pass C's
  if (clock && one_job && crossing) clock->credit(Stage::pair_contacts, *std::max_element(cross_s.begin(), cross_s.begin() + blocks));
  for (int b = 0; b < blocks; ++b) combine(guard, parts[b]);
  if (!kick) {
    // A forces-only pass may be undone by its caller (reset_energy_ledger puts the histories
    // back): mark every history as possibly live, the next step tidies up.
    std::fill(list.touching.begin(), list.touching.end(), std::uint8_t{1});
    std::fill(s.particles.wall_live.begin(), s.particles.wall_live.end(), static_cast<std::uint8_t>(kWallSlots));
  }
}

}  // namespace sievelab
