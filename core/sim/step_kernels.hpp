// What the step's passes (core/sim/step_passes.cpp, contact_pass.cpp) compute per particle
// and per pair: the raw view of the arrays, one pair's contact and the kicks. Inline, so that
// each pass, flattened (core/util/cpu_clones.hpp), has them in its loop.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "core/sim/pair_kernel.hpp"
#include "core/sim/world.hpp"

namespace sievelab::step_detail {

// Raw pointers to the particle arrays and the list, taken once per pass: stores through the
// byte-sized flags would otherwise make the compiler reload every vector's data pointer.
struct View {
  double *__restrict x, *__restrict y, *__restrict z, *__restrict vx, *__restrict vy, *__restrict vz;
  double *__restrict wx, *__restrict wy, *__restrict wz, *__restrict fx, *__restrict fy, *__restrict fz;
  double *__restrict tx, *__restrict ty, *__restrict tz;
  const double *__restrict radius, *__restrict mass, *__restrict inv_mass, *__restrict inv_inertia;
  double *__restrict dissipated, *__restrict work_in;
  std::uint8_t* __restrict wall_live;
  double* __restrict xi;
  std::uint8_t* __restrict touching;
  const std::uint32_t *__restrict partner, *__restrict offset, *__restrict cross_begin;
};
inline View view_of(Particles& p, VerletList& l) {
  return {.x = p.x.data(), .y = p.y.data(), .z = p.z.data(),
          .vx = p.vx.data(), .vy = p.vy.data(), .vz = p.vz.data(),
          .wx = p.wx.data(), .wy = p.wy.data(), .wz = p.wz.data(),
          .fx = p.fx.data(), .fy = p.fy.data(), .fz = p.fz.data(),
          .tx = p.tx.data(), .ty = p.ty.data(), .tz = p.tz.data(),
          .radius = p.radius.data(), .mass = p.mass.data(), .inv_mass = p.inv_mass.data(),
          .inv_inertia = p.inv_inertia.data(),
          .dissipated = p.dissipated.data(), .work_in = p.work_in.data(),
          .wall_live = p.wall_live.data(),
          .xi = l.xi.data(),
          .touching = l.touching.data(),
          .partner = l.partner.data(), .offset = l.offset.data(), .cross_begin = l.cross_begin.data()};
}

// The pair constants of pair k: base[index[k]], base the kinds' table or the per-pair array
// (World::pair_table, built with the list).
struct PairTableView {
  const PairConstants* __restrict base;
  const std::uint32_t* __restrict index;
  const PairConstants& get(std::size_t k) const { return base[index[k]]; }
};
inline PairTableView pair_table_view(const World& w) {
  const PairTable& t = w.pair_table;
  return {t.species_count > 0 ? t.species_pairs.data() : t.per_pair.data(), t.kind.data()};
}

// max with ties broken by the smaller id: the same for any split of the work
inline void note_overlap(Guard& g, double ratio, long id) {
  if (ratio > g.worst_overlap || (ratio == g.worst_overlap && id < g.worst_overlap_id)) {
    g.worst_overlap = ratio;
    g.worst_overlap_id = id;
  }
}

// What a touching pair gives both particles.
struct PairResult {
  PairForce c;
  double nt[3];  // n x F_t: the torque on each is -(its radius) nt
  double overlap;
};

// The first of pairs [k, end) of owner i (at xi, yi, zi, radius ri) that touches or still holds
// a spring (its contact ended this step), else end: the pairs pair_contact has work for. The
// same distance test as pair_contact's, in a loop of its own so that its few pointers stay in
// registers (inside the pass's loop they are spilled and reloaded for every listed pair).
inline std::uint32_t next_pair_to_evaluate(const View& p, double xi, double yi, double zi, double ri, std::uint32_t k,
                                           std::uint32_t end) {
  const double *__restrict x = p.x, *__restrict y = p.y, *__restrict z = p.z, *__restrict radius = p.radius;
  const std::uint32_t* __restrict partner = p.partner;
  const std::uint8_t* __restrict touching = p.touching;
  for (; k < end; ++k) {
    const std::uint32_t j = partner[k];
    const double dx = xi - x[j], dy = yi - y[j], dz = zi - z[j];
    const double rsum = ri + radius[j];
    if (!(dx * dx + dy * dy + dz * dz >= rsum * rsum) || touching[k]) return k;  // (as pair_contact: a NaN is evaluated)
  }
  return end;
}

// Particle-particle contact of the pair k = (i, j) (pair_kernel.hpp: hertz_mindlin's numbers);
// false when not touching.
inline bool pair_contact(const View& p, const ContactLaw& law, const PairConstants& pc, double dt, std::uint32_t i,
                         std::uint32_t j, std::size_t k, PairResult& out) {
  const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j], dz = p.z[i] - p.z[j];
  const double rsum = p.radius[i] + p.radius[j];
  const double dist2 = dx * dx + dy * dy + dz * dz;
  double* xi_k = &p.xi[3 * k];
  if (dist2 >= rsum * rsum) {
    if (p.touching[k]) {  // the contact ended: forget its spring
      xi_k[0] = xi_k[1] = xi_k[2] = 0;
      p.touching[k] = 0;
    }
    return false;
  }
  const double dist = std::sqrt(dist2);
  double n[3] = {0, 0, 1};
  if (dist > 0) { n[0] = dx / dist; n[1] = dy / dist; n[2] = dz / dist; }
  out.overlap = rsum - dist;
  const double ri = p.radius[i], rj = p.radius[j];
  const double w0 = ri * p.wx[i] + rj * p.wx[j], w1 = ri * p.wy[i] + rj * p.wy[j], w2 = ri * p.wz[i] + rj * p.wz[j];
  const double v_rel[3] = {(p.vx[i] - p.vx[j]) - (w1 * n[2] - w2 * n[1]),
                           (p.vy[i] - p.vy[j]) - (w2 * n[0] - w0 * n[2]),
                           (p.vz[i] - p.vz[j]) - (w0 * n[1] - w1 * n[0])};
  pair_kernel(law, pc, out.overlap, n, v_rel, xi_k, dt, out.c);
  const double* ft = out.c.tangential;
  out.nt[0] = n[1] * ft[2] - n[2] * ft[1];
  out.nt[1] = n[2] * ft[0] - n[0] * ft[2];
  out.nt[2] = n[0] * ft[1] - n[1] * ft[0];
  p.touching[k] = 1;
  return true;
}

// On more than one thread, the loops whose order changes no result walk the first half of the
// blocks downwards, away from the blocks after them: with the arrays spaced
// (core/util/spaced_array.hpp), a core's prefetchers then run into free memory, not into the
// other core's part (floor bed, 844 spheres, two threads: 7 % faster). On one thread the
// reversed loops cost 2 %, so they walk up there.
inline bool walks_down(const World& w, int block) {
  return w.model.threads > 1 && 2 * block + 1 < w.state.neighbours.blocks();
}

// body(i) for every i in [begin, end), downwards or upwards: for the loops whose order changes
// no result (see walks_down).
template <class Body>
inline void for_each_index(std::size_t begin, std::size_t end, bool down, Body&& body) {
  if (down)
    for (std::size_t i = end; i-- > begin;) body(i);
  else
    for (std::size_t i = begin; i < end; ++i) body(i);
}
// v += h f / m over [begin, end) for one component. One quantity per loop: a few arrays, which
// the compiler vectorises (a loop over all twenty would not be).
inline void kick(double* __restrict v, const double* __restrict f, const double* __restrict inv_m, double h,
                 std::size_t begin, std::size_t end, bool down) {
  for_each_index(begin, end, down, [=](std::size_t i) { v[i] += h * f[i] * inv_m[i]; });
}
// Both for one component of the translation: v += h f / m, then x += dt v.
inline void kick_and_drift(double* __restrict v, double* __restrict x, const double* __restrict f,
                           const double* __restrict inv_m, double h, double dt, std::size_t begin, std::size_t end,
                           bool down) {
  for_each_index(begin, end, down, [=](std::size_t i) {
    v[i] += h * f[i] * inv_m[i];
    x[i] += dt * v[i];
  });
}
// Half a kick of the angular velocities of particles [begin, end).
inline void spin_kick(const View& p, double h, std::size_t begin, std::size_t end, bool down) {
  kick(p.wx, p.tx, p.inv_inertia, h, begin, end, down);
  kick(p.wy, p.ty, p.inv_inertia, h, begin, end, down);
  kick(p.wz, p.tz, p.inv_inertia, h, begin, end, down);
}
// Half a kick of particles [begin, end): velocities and angular velocities.
inline void half_kick(const View& p, double h, std::size_t begin, std::size_t end, bool down) {
  kick(p.vx, p.fx, p.inv_mass, h, begin, end, down);
  kick(p.vy, p.fy, p.inv_mass, h, begin, end, down);
  kick(p.vz, p.fz, p.inv_mass, h, begin, end, down);
  spin_kick(p, h, begin, end, down);
}

}  // namespace sievelab::step_detail
