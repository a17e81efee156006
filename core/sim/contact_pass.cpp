// Passes B and C of the step (core/sim/step.cpp has the order): the contact forces
// particle-particle, particle-wall and particle-mesh (paper Eqs. 1-10), gravity, the second
// half kick and the sieve's checks, block by block.
//   B  the pairs that cross from a block into a later one, results into their slots;
//   C  per block, in particle order: start each particle's sums with the cross slots it is the
//      partner of, then for each owner i its pairs inside the block, summed straight into i and
//      its partner (Newton's third law, the partner's sum is not final until its own turn), its
//      own cross slots, gravity, walls and mesh; then the second kick and the sieve's checks.
// Only pairs in contact are evaluated (a distance test first; in pass C a scan of its own,
// next_pair_to_evaluate); the summation order of every sum is fixed by the list, never by the
// thread count, so 1 and 2 threads agree bit for bit.
#include "core/sim/step_passes.hpp"

#include <vector>

#include "core/sim/wall_contacts.hpp"
#include "core/util/cpu_clones.hpp"

namespace sievelab {

using namespace step_detail;

namespace {

// What pass B put in a cross slot, added to (sign +1, the owner) or taken from (sign -1, the
// partner) a particle's sums; the torque takes the particle's own radius r.
inline void add_cross_result(const CrossResult& o, double sign, double r, Sums& s) {
  if (sign > 0) { s.f0 += o.force_n[0]; s.f1 += o.force_n[1]; s.f2 += o.force_n[2]; }
  else { s.f0 -= o.force_n[0]; s.f1 -= o.force_n[1]; s.f2 -= o.force_n[2]; }
  s.t0 -= r * o.nt[0]; s.t1 -= r * o.nt[1]; s.t2 -= r * o.nt[2];
  s.dissipated += o.half_dissipated_j;
  s.elastic += o.half_elastic_j;
}

// C1: every particle's sums start with the cross pairs it is the partner of (owner order).
inline void start_with_cross_partners(const World& w, const View& v, std::uint32_t begin, std::uint32_t end,
                                      PairSums* __restrict sums) {
  const VerletList& list = w.state.neighbours;
  const CrossResult* __restrict cross = w.cross_results.data();
  const std::uint32_t *__restrict cross_in_offset = list.cross_in_offset.data(), *__restrict cross_in = list.cross_in.data();
  const std::uint32_t* __restrict cross_pair = list.cross_pair.data();
  for (std::uint32_t q = begin; q < end; ++q) {
    // (plain scalars, not Eigen 3-vectors: a Vec3 temporary goes through the stack as two 8-byte
    // stores read back by one 16-byte load, which the store buffer cannot forward)
    Sums s{0, 0, 0, 0, 0, 0, 0, 0};
    const double r = v.radius[q];
    for (std::uint32_t c = cross_in_offset[q]; c < cross_in_offset[q + 1]; ++c) {
      const std::uint32_t slot = cross_in[c];
      if (v.touching[cross_pair[slot]]) add_cross_result(cross[slot], -1, r, s);
    }
    static_cast<Sums&>(sums[q - begin]) = s;
  }
}

// C2: particle i's pairs inside the block: into i's sums here, into its partner j's (a later
// particle of the block) in memory.
inline void add_block_pairs(const View& v, const ContactLaw& law, const PairTableView& constants, double dt,
                            std::uint32_t i, std::uint32_t begin, Sums& own, PairSums* __restrict sums, long id,
                            Guard& guard) {
  const double r = v.radius[i], xi = v.x[i], yi = v.y[i], zi = v.z[i];
  const std::uint32_t end = v.cross_begin[i];
  for (std::uint32_t k = next_pair_to_evaluate(v, xi, yi, zi, r, v.offset[i], end); k < end;
       k = next_pair_to_evaluate(v, xi, yi, zi, r, k + 1, end)) {
    const std::uint32_t j = v.partner[k];
    PairResult pr;
    if (!pair_contact(v, law, constants.get(k), dt, i, j, k, pr)) continue;
    const double* fc = pr.c.force;
    const double half_dissipated = 0.5 * pr.c.dissipated_j, half_elastic = 0.5 * pr.c.elastic_j;
    own.f0 += fc[0]; own.f1 += fc[1]; own.f2 += fc[2];
    own.t0 -= r * pr.nt[0]; own.t1 -= r * pr.nt[1]; own.t2 -= r * pr.nt[2];
    own.dissipated += half_dissipated;
    own.elastic += half_elastic;
    Sums& partner = sums[j - begin];
    partner.f0 -= fc[0]; partner.f1 -= fc[1]; partner.f2 -= fc[2];
    const double rj = v.radius[j];
    partner.t0 -= rj * pr.nt[0]; partner.t1 -= rj * pr.nt[1]; partner.t2 -= rj * pr.nt[2];
    partner.dissipated += half_dissipated;
    partner.elastic += half_elastic;
    note_overlap(guard, pr.overlap / std::min(r, rj), id);
  }
}

// C3: particle i's own cross pairs, from the slots pass B filled.
inline void add_own_cross_pairs(const View& v, const CrossResult* __restrict cross,
                                const std::uint32_t* __restrict cross_slot, std::uint32_t i, Sums& own) {
  std::uint32_t slot = cross_slot[i];
  const double r = v.radius[i];
  for (std::uint32_t k = v.cross_begin[i]; k < v.offset[i + 1]; ++k, ++slot)
    if (v.touching[k]) add_cross_result(cross[slot], +1, r, own);
}

// C6: the sieve's cases (passed the mesh, left the domain or the column), flagged for the
// serial pass (sieve() in step.cpp) that acts on them.
template <int Kind, bool Column>
inline bool flag_sieve_cases(const Model& model, const View& v, const PassConstants& pc, std::uint32_t begin,
                             std::uint32_t end) {
  const double top = model.domain_top_m, bottom = model.domain_bottom_m;
  bool flag = false;
  for (std::uint32_t i = begin; i < end; ++i) {
    const double zi = v.z[i], r = v.radius[i];
    flag |= (zi > top) | (zi < bottom) | (zi + r < pc.below);
    if (Column && (Kind != kAnyKind || model.column)) {
      const double lim = model.column_radius_m + 0.5 * r;
      flag |= v.x[i] * v.x[i] + v.y[i] * v.y[i] > lim * lim * (1 - 1e-9);
    }
  }
  return flag;
}

// Pass C over one block: see the file's head.
// flatten: the contact law, the pair and the wall code inlined into the loop (the mesh
// kernels, in their own files, are not).
template <int Kind, bool Column, bool Planes>
SIEVELAB_FLATTEN SIEVELAB_CPU_CLONES void block_pass(World& w, const PassConstants& pc, int block, Guard& guard) {
  Particles& p = w.state.particles;
  VerletList& list = w.state.neighbours;
  const std::uint32_t begin = list.block_start[block], end = list.block_start[block + 1];
  // pass C's running sums, one 64-byte record per particle of the block (a pair adds into one
  // line of its partner's, not eight arrays); per thread, reused block after block, so it stays
  // in cache and costs memory for one block, not for all
  thread_local std::vector<PairSums> scratch;
  if (scratch.size() < end - begin) scratch.resize(end - begin);
  PairSums* __restrict sums = scratch.data();
  const View v = view_of(p, list);
  const PairTableView constants = pair_table_view(w);
  WallHistory* __restrict wall = p.wall.data();
  const std::uint32_t* __restrict id = p.id.data();
  double* __restrict elastic_sum = w.elastic.data();
  const CrossResult* __restrict cross = w.cross_results.data();
  const std::uint32_t* __restrict cross_slot = list.cross_slot.data();
  const ContactLaw& law = w.model.particle_law;
  const double dt = pc.dt;

  start_with_cross_partners(w, v, begin, end, sums);  // C1
  WallHit hits[kMaxHits];
  for (std::uint32_t i = begin; i < end; ++i) {
    Sums own = sums[i - begin];
    double work = 0;
    add_block_pairs(v, law, constants, dt, i, begin, own, sums, id[i], guard);  // C2
    add_own_cross_pairs(v, cross, cross_slot, i, own);                          // C3
    own.f2 -= v.mass[i] * pc.g;                                                 // C4: gravity, walls, mesh
    add_wall_forces<Kind, Column, Planes>(w.model, v, pc, i, id[i], wall, hits, own, work, guard);
    v.fx[i] = own.f0; v.fy[i] = own.f1; v.fz[i] = own.f2;
    v.tx[i] = own.t0; v.ty[i] = own.t1; v.tz[i] = own.t2;
    elastic_sum[i] = own.elastic;
    v.dissipated[i] += own.dissipated;
    v.work_in[i] += work;
  }
  if (!pc.kick) return;
  // C5: the second half kick, in a loop of its own (vectorised, see kick): no pair of this pass
  // reads a velocity once its owner is done, so kicking each particle there or here is the same
  half_kick(v, pc.h, begin, end, walks_down(w, block));
  guard.sieve_flag = flag_sieve_cases<Kind, Column>(w.model, v, pc, begin, end) || guard.sieve_flag;  // C6
}

template <int Kind>
BlockPass pick_pass(bool column, bool planes) {
  if (column) return planes ? &block_pass<Kind, true, true> : &block_pass<Kind, true, false>;
  return planes ? &block_pass<Kind, false, true> : &block_pass<Kind, false, false>;
}

}  // namespace

SIEVELAB_FLATTEN SIEVELAB_CPU_CLONES void cross_pairs(World& w, int block, Guard& guard) {
  Particles& particles = w.state.particles;
  VerletList& list = w.state.neighbours;
  const View p = view_of(particles, list);
  const ContactLaw& law = w.model.particle_law;
  const PairTableView constants = pair_table_view(w);
  const double dt = w.model.dt_s;
  CrossResult* __restrict out = w.cross_results.data();
  const std::uint32_t begin = list.block_start[block], end = list.block_start[block + 1];
  for (std::uint32_t i = begin; i < end; ++i) {
    std::uint32_t slot = list.cross_slot[i];
    for (std::uint32_t k = list.cross_begin[i]; k < list.offset[i + 1]; ++k, ++slot) {
      const std::uint32_t j = list.partner[k];
      PairResult pr;
      if (!pair_contact(p, law, constants.get(k), dt, i, j, k, pr)) continue;
      out[slot] = CrossResult{.force_n = {pr.c.force[0], pr.c.force[1], pr.c.force[2]},
                              .nt = {pr.nt[0], pr.nt[1], pr.nt[2]},
                              .half_dissipated_j = 0.5 * pr.c.dissipated_j,
                              .half_elastic_j = 0.5 * pr.c.elastic_j};
      note_overlap(guard, pr.overlap / std::min(p.radius[i], p.radius[j]), particles.id[i]);
    }
  }
}

BlockPass pick_block_pass(const Model& m, bool generic) {
  // the generic pass (every feature tested at run time) is the specialised passes' yardstick
  if (generic) return &block_pass<kAnyKind, true, true>;
  const bool planes = !m.planes.empty();
  switch (m.mesh.kind) {
    case MeshKind::woven: return pick_pass<kind_code(MeshKind::woven)>(m.column, planes);
    case MeshKind::plate: return pick_pass<kind_code(MeshKind::plate)>(m.column, planes);
    case MeshKind::bead: return pick_pass<kind_code(MeshKind::bead)>(m.column, planes);
    case MeshKind::floor: return pick_pass<kind_code(MeshKind::floor)>(m.column, planes);
    case MeshKind::none: return pick_pass<kind_code(MeshKind::none)>(m.column, planes);
  }
  return nullptr;
}

}  // namespace sievelab
