// One fixed step, velocity Verlet (kick-drift-kick, symplectic for the conservative part):
//   1. kick half a step and drift            (paper Eqs. 11-14)
//   2. move the mesh and column to t + dt    (z = A sin(2 pi F t))
//   3. rebuild the neighbour list if some particle moved more than skin/2
//   4. contact forces: particle-particle, particle-wall, particle-mesh, gravity  (Eqs. 1-10)
//   5. kick the second half step
//   6. sieve: count and remove particles that passed below the mesh
// Forces use the half-step velocity for the dashpots (as LIGGGHTS' nve/sphere does).
//
// Work per step, in three parallel passes over fixed blocks of particles (verlet_list.hpp):
//   A  kick + drift, largest displacement, NaN check;
//   B  the pairs that cross from a block into a later one, results into slots;
//   C  per block, in particle order: start each particle's sums with its cross slots, then
//      for each owner i its pairs inside the block, summed straight into i and its partner
//      (Newton's third law, the partner's sum is not final until its own turn), its own cross
//      slots, gravity, walls and mesh, the second kick and the sieve's checks.
// Only pairs in contact are evaluated (a distance test first); the summation order of every
// sum is fixed by the list, never by the thread count, so 1 and 2 threads agree bit for bit.
// Pass C is specialised at compile time on the scene's features (mesh kind, column, planes):
// what a scene does not have is not in its loop.
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <sstream>

#include "core/mesh/mesh_features.hpp"
#include "core/sim/energy.hpp"
#include "core/sim/pair_kernel.hpp"
#include "core/sim/world.hpp"
#include "core/util/cpu_clones.hpp"

namespace sievelab {

namespace {

struct WallHit {
  std::uint64_t key;
  Vec3 normal;       // from the wall to the particle centre
  double overlap_m;
  double r_eff_m;
  double wall_vz_mps;
};
constexpr int kMaxHits = kMaxMeshContacts + 2 + 16;

// Pass C's template parameter for the mesh: a kind, or kAnyKind for the generic pass that
// tests every feature at run time (the yardstick of the specialised ones, World::generic_step).
constexpr int kind_code(MeshKind k) { return static_cast<int>(k); }
constexpr int kAnyKind = -1;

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

inline void note_overlap(Guard& g, double ratio, long id) {
  if (ratio > g.worst_overlap || (ratio == g.worst_overlap && id < g.worst_overlap_id)) {
    g.worst_overlap = ratio;
    g.worst_overlap_id = id;
  }
}

// Everything pass C needs that is fixed for one step.
struct PassConstants {
  double dt, h, g;
  double zm, vzm;          // mesh (and column) position and velocity at t + dt
  double shutter_top;      // shutter top surface, lab frame
  bool shutter;
  bool kick;               // second half kick and sieve checks (false: forces only)
  double below;            // lab-frame z under which a particle has passed the mesh
};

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
View view_of(Particles& p, VerletList& l) {
  return {p.x.data(),  p.y.data(),  p.z.data(),  p.vx.data(), p.vy.data(),     p.vz.data(),
          p.wx.data(), p.wy.data(), p.wz.data(), p.fx.data(), p.fy.data(),     p.fz.data(),
          p.tx.data(), p.ty.data(), p.tz.data(), p.radius.data(), p.mass.data(), p.inv_mass.data(),
          p.inv_inertia.data(), p.dissipated.data(), p.work_in.data(), p.wall_live.data(), l.xi.data(),
          l.touching.data(), l.partner.data(), l.offset.data(), l.cross_begin.data()};
}

// The pair constants of pair k: base[index[k]], base the kinds' table or the per-pair array.
struct PairTable {
  const PairConstants* __restrict base;
  const std::uint32_t* __restrict index;
  const PairConstants& get(std::size_t k) const { return base[index[k]]; }
};
PairTable pair_table(const World& w) {
  return {w.species_count > 0 ? w.species_pairs.data() : w.pair_constants.data(), w.pair_kind.data()};
}

// A particle's running sums in pass C (block_pass).
struct alignas(64) PairSums {
  double f0, f1, f2, t0, t1, t2, dissipated, elastic;
};

// What a touching pair gives both particles.
struct PairResult {
  PairForce c;
  double nt[3];  // n x F_t: the torque on each is -(its radius) nt
  double overlap;
};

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

// Pass B: the cross pairs owned by particles [begin, end), results into their slots
// (force on the owner, n x F_t, half the dissipated and half the elastic energy).
SIEVELAB_FLATTEN SIEVELAB_CPU_CLONES void cross_pairs(World& w, std::uint32_t begin, std::uint32_t end, Guard& guard) {
  Particles& particles = w.state.particles;
  VerletList& list = w.state.neighbours;
  const View p = view_of(particles, list);
  const ContactLaw& law = w.model.particle_law;
  const PairTable constants = pair_table(w);
  const double dt = w.model.dt_s;
  double* out_all = w.cross_out.data();
  for (std::uint32_t i = begin; i < end; ++i) {
    std::uint32_t slot = list.cross_slot[i];
    for (std::uint32_t k = list.cross_begin[i]; k < list.offset[i + 1]; ++k, ++slot) {
      const std::uint32_t j = list.partner[k];
      PairResult pr;
      if (!pair_contact(p, law, constants.get(k), dt, i, j, k, pr)) continue;
      double* out = out_all + 8 * static_cast<std::size_t>(slot);
      out[0] = pr.c.force[0]; out[1] = pr.c.force[1]; out[2] = pr.c.force[2];
      out[3] = pr.nt[0]; out[4] = pr.nt[1]; out[5] = pr.nt[2];
      out[6] = 0.5 * pr.c.dissipated_j;
      out[7] = 0.5 * pr.c.elastic_j;
      note_overlap(guard, pr.overlap / std::min(p.radius[i], p.radius[j]), particles.id[i]);
    }
  }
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

// Walls, shutter, planes and mesh of one particle, in a fixed order. Mesh kind, column and
// planes are template parameters: a scene without them has no code for them here.
template <int Kind, bool Column, bool Planes>
int wall_hits(const Model& model, const View& p, const PassConstants& pc, std::size_t i, WallHit* hits) {
  const double r = p.radius[i];
  const double zm = pc.zm, vzm = pc.vzm;
  int n = 0;
  if (Column && (Kind != kAnyKind || model.column)) {
    // hypot only near the wall: far inside, x^2 + y^2 is below (R - r)^2 by more than any
    // rounding of either (the margin is 1e-9 relative), so the test below could not pass
    const double inner = model.column_radius_m - r;
    if (!(inner > 0) || p.x[i] * p.x[i] + p.y[i] * p.y[i] > inner * inner * (1 - 1e-9)) {
      const double rho = std::hypot(p.x[i], p.y[i]);
      const double overlap = rho + r - model.column_radius_m;
      if (overlap > 0 && rho > 0)
        hits[n++] = {kKeyColumn, Vec3(-p.x[i] / rho, -p.y[i] / rho, 0), overlap, r, vzm};
    }
  }
  if (pc.shutter) {
    const double overlap = pc.shutter_top + r - p.z[i];
    if (overlap > 0) hits[n++] = {kKeyShutter, Vec3(0, 0, 1), overlap, r, vzm};
  }
  if constexpr (Planes) {
    for (std::size_t k = 0; k < model.planes.size(); ++k) {
      const Plane& pl = model.planes[k];
      const double dist = (Vec3(p.x[i], p.y[i], p.z[i]) - pl.point).dot(pl.normal);
      if (dist < r) hits[n++] = {kKeyPlane0 + k, pl.normal, r - dist, r, 0.0};
    }
  }
  if constexpr (Kind == kind_code(MeshKind::floor)) {
    // mesh_contacts' floor case, inlined (same tests, same numbers)
    if (p.z[i] - r < zm + model.mesh.top_z_m) {
      const Vec3 c(p.x[i], p.y[i], p.z[i] - zm);
      constexpr double kFar_m = 1e6;
      if (std::abs(c.x()) < kFar_m && std::abs(c.y()) < kFar_m && std::abs(c.z()) < kFar_m && r > 0 && c.z() < r) {
        constexpr std::uint64_t kFloor = kKeyMeshBit | mesh_feature_id(MeshFeatureType::floor, 0, 0, 0);
        hits[n++] = {kFloor, Vec3(0, 0, 1), r - c.z(), r, vzm};
      }
    }
  } else if constexpr (Kind != kind_code(MeshKind::none)) {
    if ((Kind != kAnyKind || model.mesh.kind != MeshKind::none) && p.z[i] - r < zm + model.mesh.top_z_m) {
      MeshContact mc[kMaxMeshContacts];
      const int m = mesh_contacts(model.mesh, Vec3(p.x[i], p.y[i], p.z[i] - zm), r, mc);
      for (int k = 0; k < m; ++k)
        hits[n++] = {kKeyMeshBit | mc[k].feature, mc[k].normal, mc[k].overlap_m, mc[k].hertz_radius_m, vzm};
    }
  }
  return n;
}

// Pass C over one block: see the file's head.
// flatten: the contact law, the pair and the wall code inlined into the loop (the mesh
// kernels, in their own files, are not).
template <int Kind, bool Column, bool Planes>
SIEVELAB_FLATTEN SIEVELAB_CPU_CLONES void block_pass(World& w, const PassConstants& pc, int block, Guard& guard) {
  Particles& p = w.state.particles;
  VerletList& list = w.state.neighbours;
  const ContactLaw& plaw = w.model.particle_law;
  const ContactLaw& wlaw = w.model.wall_law;
  const double dt = pc.dt, h = pc.h;
  const std::uint32_t begin = list.block_start[block], end = list.block_start[block + 1];
  const double* cross = w.cross_out.data();
  double* __restrict elastic_sum = w.elastic.data();
  // pass C's running sums of force, torque and energies, one 64-byte record per particle of the
  // block (a pair adds into one line of its partner's, not eight arrays); per thread, reused
  // block after block, so it stays in cache and costs memory for one block, not for all
  thread_local std::vector<PairSums> scratch;
  if (scratch.size() < end - begin) scratch.resize(end - begin);
  PairSums* __restrict sums = scratch.data();
  const View v = view_of(p, list);
  const PairTable constants = pair_table(w);
  WallHistory* __restrict wall = p.wall.data();
  const std::uint32_t* __restrict id = p.id.data();
  const std::uint32_t *__restrict cross_in_offset = list.cross_in_offset.data(), *__restrict cross_in = list.cross_in.data();
  const std::uint32_t *__restrict cross_pair = list.cross_pair.data(), *__restrict cross_slot = list.cross_slot.data();

  // 1. every particle's sums start with the cross pairs it is the partner of (owner order)
  for (std::uint32_t q = begin; q < end; ++q) {
    // (plain scalars, not Eigen 3-vectors: a Vec3 temporary goes through the stack as two 8-byte
    // stores read back by one 16-byte load, which the store buffer cannot forward)
    double f0 = 0, f1 = 0, f2 = 0, t0 = 0, t1 = 0, t2 = 0;
    double dissipated = 0, elastic = 0;
    const double r = v.radius[q];
    for (std::uint32_t s = cross_in_offset[q]; s < cross_in_offset[q + 1]; ++s) {
      const std::uint32_t slot = cross_in[s];
      if (!v.touching[cross_pair[slot]]) continue;
      const double* o = cross + 8 * static_cast<std::size_t>(slot);
      f0 -= o[0]; f1 -= o[1]; f2 -= o[2];
      t0 -= r * o[3]; t1 -= r * o[4]; t2 -= r * o[5];
      dissipated += o[6];
      elastic += o[7];
    }
    sums[q - begin] = {f0, f1, f2, t0, t1, t2, dissipated, elastic};
  }

  WallHit hits[kMaxHits];
  for (std::uint32_t i = begin; i < end; ++i) {
    const double r = v.radius[i];
    const PairSums& own = sums[i - begin];
    double f0 = own.f0, f1 = own.f1, f2 = own.f2, t0 = own.t0, t1 = own.t1, t2 = own.t2;
    double dissipated = own.dissipated, elastic = own.elastic, work = 0;
    // 2. pairs inside the block: into i here, into j (a later particle) in memory
    for (std::uint32_t k = v.offset[i]; k < v.cross_begin[i]; ++k) {
      const std::uint32_t j = v.partner[k];
      PairResult pr;
      if (!pair_contact(v, plaw, constants.get(k), dt, i, j, k, pr)) continue;
      const double* fc = pr.c.force;
      const double half_dissipated = 0.5 * pr.c.dissipated_j, half_elastic = 0.5 * pr.c.elastic_j;
      f0 += fc[0]; f1 += fc[1]; f2 += fc[2];
      t0 -= r * pr.nt[0]; t1 -= r * pr.nt[1]; t2 -= r * pr.nt[2];
      dissipated += half_dissipated;
      elastic += half_elastic;
      PairSums& partner = sums[j - begin];  // (j is in the block: a pair inside it)
      partner.f0 -= fc[0]; partner.f1 -= fc[1]; partner.f2 -= fc[2];
      const double rj = v.radius[j];
      partner.t0 -= rj * pr.nt[0]; partner.t1 -= rj * pr.nt[1]; partner.t2 -= rj * pr.nt[2];
      partner.dissipated += half_dissipated;
      partner.elastic += half_elastic;
      note_overlap(guard, pr.overlap / std::min(r, rj), id[i]);
    }
    // 3. its cross pairs, from the slots pass B filled
    std::uint32_t slot = cross_slot[i];
    for (std::uint32_t k = v.cross_begin[i]; k < v.offset[i + 1]; ++k, ++slot) {
      if (!v.touching[k]) continue;
      const double* o = cross + 8 * static_cast<std::size_t>(slot);
      f0 += o[0]; f1 += o[1]; f2 += o[2];
      t0 -= r * o[3]; t1 -= r * o[4]; t2 -= r * o[5];
      dissipated += o[6];
      elastic += o[7];
    }
    // 4. gravity, walls, mesh
    f2 -= v.mass[i] * pc.g;
    const int nh = wall_hits<Kind, Column, Planes>(w.model, v, pc, i, hits);
    if (nh > 0 || v.wall_live[i]) {
      // The used slots are kept first (wall_live: their count, or a bound on where they are):
      // the contacts that ended are forgotten and the rest moved down in order, a new contact
      // takes the next free slot. Which contacts have a slot (and their values) is what
      // first-free reuse would give: only where a slot lives differs, so one cache line is
      // touched for a particle on the floor, not all eight slots.
      WallHistory* slots = &wall[i * kWallSlots];
      const int bound = std::min<int>(v.wall_live[i], kWallSlots);
      int used = 0;
      for (int s = 0; s < bound; ++s) {
        if (slots[s].key == 0) continue;
        bool live = false;
        for (int hh = 0; hh < nh; ++hh) live |= hits[hh].key == slots[s].key;
        if (!live) { slots[s] = WallHistory{}; continue; }
        if (s != used) { slots[used] = slots[s]; slots[s] = WallHistory{}; }
        ++used;
      }
      const Vec3 vel(v.vx[i], v.vy[i], v.vz[i]), omega(v.wx[i], v.wy[i], v.wz[i]);
      for (int hh = 0; hh < nh; ++hh) {
        const WallHit& hit = hits[hh];
        WallHistory* wslot = nullptr;
        for (int s = 0; s < used && !wslot; ++s)
          if (slots[s].key == hit.key) wslot = &slots[s];
        if (!wslot && used < kWallSlots) { wslot = &slots[used++]; wslot->key = hit.key; }
        Vec3 xi = wslot ? Vec3(wslot->xi[0], wslot->xi[1], wslot->xi[2]) : Vec3(0, 0, 0);
        const Vec3 v_wall(0, 0, hit.wall_vz_mps);
        const Vec3 v_rel = vel - r * omega.cross(hit.normal) - v_wall;
        const ContactForce c = hertz_mindlin(wlaw, hit.overlap_m, hit.r_eff_m, v.mass[i], hit.normal, v_rel, xi, dt);
        if (wslot) { wslot->xi[0] = xi.x(); wslot->xi[1] = xi.y(); wslot->xi[2] = xi.z(); }
        const Vec3 torque = r * hit.normal.cross(c.tangential);
        f0 += c.force.x(); f1 += c.force.y(); f2 += c.force.z();
        t0 -= torque.x(); t1 -= torque.y(); t2 -= torque.z();
        dissipated += c.dissipated_j;
        elastic += c.elastic_j;
        work += c.force.dot(v_wall) * dt;  // power the moving wall puts into the particle
        note_overlap(guard, hit.overlap_m / r, id[i]);
      }
      v.wall_live[i] = static_cast<std::uint8_t>(used);
    }
    v.fx[i] = f0; v.fy[i] = f1; v.fz[i] = f2;
    v.tx[i] = t0; v.ty[i] = t1; v.tz[i] = t2;
    elastic_sum[i] = elastic;
    v.dissipated[i] += dissipated;
    v.work_in[i] += work;
  }
  if (!pc.kick) return;
  // 5. the second half kick, in a loop of its own (vectorised, see kick): no pair of this pass
  // reads a velocity once its owner is done, so kicking each particle there or here is the same
  half_kick(v, h, begin, end, walks_down(w, block));
  // 6. the sieve's cases, flagged for the serial pass (sieve()) that acts on them
  const double top = w.model.domain_top_m, bottom = w.model.domain_bottom_m;
  bool flag = false;
  for (std::uint32_t i = begin; i < end; ++i) {
    const double zi = v.z[i], r = v.radius[i];
    flag |= (zi > top) | (zi < bottom) | (zi + r < pc.below);
    if (Column && (Kind != kAnyKind || w.model.column)) {
      const double lim = w.model.column_radius_m + 0.5 * r;
      flag |= v.x[i] * v.x[i] + v.y[i] * v.y[i] > lim * lim * (1 - 1e-9);
    }
  }
  guard.sieve_flag = guard.sieve_flag || flag;
}

using BlockPass = void (*)(World&, const PassConstants&, int, Guard&);

template <int Kind>
BlockPass pick_pass(bool column, bool planes) {
  if (column) return planes ? &block_pass<Kind, true, true> : &block_pass<Kind, true, false>;
  return planes ? &block_pass<Kind, false, true> : &block_pass<Kind, false, false>;
}

BlockPass pick_pass(const Model& m, bool generic) {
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

// Passes B and C, and the guards of both.
void force_passes(World& w, Guard& guard, bool kick) {
  State& s = w.state;
  const Model& m = w.model;
  VerletList& list = s.neighbours;
  const std::size_t n = s.particles.size();
  w.cross_out.resize(8 * list.cross_pairs());
  w.elastic.resize(n);
  if (s.particles.wall_live.size() != n) s.particles.wall_live.assign(n, kWallSlots);
  if (w.constants_build != list.builds || w.pair_kind.size() != list.pairs()) {
    // once per list build: what each pair's contact needs that only the pair decides. Kinds of
    // particle (radius and mass, bit for bit) first: one entry per kind of pair, the same
    // numbers as one per pair (the same function of the same inputs), 36 bytes less per pair
    // to keep and stream; one per pair when there are more than kMaxSpecies kinds.
    const Particles& p = s.particles;
    std::array<std::uint64_t, 2 * World::kMaxSpecies> kind{};
    std::array<std::size_t, World::kMaxSpecies> first{};  // a particle of each kind
    int kinds = 0;
    bool table = true;
    w.species.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint64_t r = std::bit_cast<std::uint64_t>(p.radius[i]), ms = std::bit_cast<std::uint64_t>(p.mass[i]);
      int a = 0;
      while (a < kinds && !(kind[2 * a] == r && kind[2 * a + 1] == ms)) ++a;
      if (a == kinds) {
        if (kinds == World::kMaxSpecies) { table = false; break; }
        kind[2 * a] = r;
        kind[2 * a + 1] = ms;
        first[a] = i;
        ++kinds;
      }
      w.species[i] = static_cast<std::uint8_t>(a);
    }
    w.pair_kind.resize(list.pairs());
    if (table) {
      w.species_count = kinds;
      w.species_pairs.resize(static_cast<std::size_t>(kinds) * kinds);
      for (int a = 0; a < kinds; ++a)
        for (int b = 0; b < kinds; ++b) {
          const std::size_t i = first[a], j = first[b];
          w.species_pairs[a * kinds + b] = pair_constants(m.particle_law, p.radius[i], p.radius[j], p.mass[i], p.mass[j], m.dt_s);
        }
      for (std::size_t k = 0; k < list.pairs(); ++k)
        w.pair_kind[k] = static_cast<std::uint32_t>(w.species[list.owner[k]] * kinds + w.species[list.partner[k]]);
      std::vector<PairConstants>().swap(w.pair_constants);
    } else {
      w.species_count = 0;
      w.pair_constants.resize(list.pairs());
      for (std::size_t k = 0; k < list.pairs(); ++k) {
        const std::uint32_t i = list.owner[k], j = list.partner[k];
        w.pair_constants[k] = pair_constants(m.particle_law, p.radius[i], p.radius[j], p.mass[i], p.mass[j], m.dt_s);
        w.pair_kind[k] = static_cast<std::uint32_t>(k);
      }
    }
    w.constants_build = list.builds;
  }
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
  const BlockPass pass = pick_pass(m, w.generic_step);
  // one task per block, whichever thread claims it (ThreadPool::run_tasks); the guards per block
  std::array<Guard, kMaxThreads>& parts = w.thread_guards;
  const int blocks = list.blocks();
  for (int b = 0; b < blocks; ++b) parts[b] = Guard{};
  if (list.cross_pairs() > 0) {
    w.pool->run_tasks(blocks, [&](int b) {
      Guard local;  // on the thread's own stack: the guards side by side in parts share a cache line
      cross_pairs(w, list.block_start[b], list.block_start[b + 1], local);
      parts[b] = local;
    });
  }
  w.pool->run_tasks(blocks, [&](int b) {
    Guard local = parts[b];
    pass(w, pc, b, local);
    parts[b] = local;
  });
  for (int b = 0; b < blocks; ++b) combine(guard, parts[b]);
  if (!kick) {
    // A forces-only pass may be undone by its caller (reset_energy_ledger puts the histories
    // back): mark every history as possibly live, the next step tidies up.
    std::fill(list.touching.begin(), list.touching.end(), std::uint8_t{1});
    std::fill(s.particles.wall_live.begin(), s.particles.wall_live.end(), static_cast<std::uint8_t>(kWallSlots));
  }
}

// Pass A over one block: kick and drift, the largest displacement since the list was built,
// whether all is finite.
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
  // the largest displacement since the list was built; whether all is finite
  const double *__restrict x0 = particles.x0.data(), *__restrict y0 = particles.y0.data(), *__restrict z0 = particles.z0.data();
  const auto disp2 = [&](std::size_t i) {
    const double dx = p.x[i] - x0[i], dy = p.y[i] - y0[i], dz = p.z[i] - z0[i];
    return dx * dx + dy * dy + dz * dz;
  };
  // In kLanes running maxima, lane l taking every kLanes-th particle, so that the compiler
  // vectorises the scan (one running maximum is a chain it leaves scalar; the lanes made the
  // floor bed's step 5 % faster). For finite values the largest is the largest in any order,
  // and a NaN stops the step whatever the maximum. Finiteness without a compare:
  // 0 * d2 + 0 * (vx + vy + vz) is 0 (or -0) for finite values and NaN for an infinity or a
  // NaN, and a NaN stays in a sum.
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
  const bool finite = poison == 0;
  Guard local;  // (see force_passes)
  local.max_disp2 = max_d2;
  if (!finite) {  // the first (lowest id) particle that is not finite; the step stops
    const std::uint32_t* __restrict id = particles.id.data();
    for (std::size_t q = begin; q < end; ++q) {
      const double d2 = disp2(q);
      if ((!std::isfinite(d2) || !std::isfinite(p.vx[q] + p.vy[q] + p.vz[q])) && (local.nan_id < 0 || id[q] < local.nan_id))
        local.nan_id = id[q];
    }
  }
  return local;
}

// Pass A.
void kick_drift(World& w, Guard& guard) {
  const VerletList& list = w.state.neighbours;
  std::array<Guard, kMaxThreads>& parts = w.thread_guards;
  const int blocks = list.blocks();
  w.pool->run_tasks(blocks, [&](int b) { parts[b] = kick_drift_block(w, b); });
  for (int b = 0; b < blocks; ++b) combine(guard, parts[b]);
}

[[noreturn]] void stop(const World& w, long particle_id, const std::string& cause) {
  std::ostringstream os;
  os << "stability guard: step " << w.state.step << " (t = " << w.state.t_s << " s)";
  if (particle_id >= 0) os << ", particle " << particle_id;
  os << ": " << cause;
  throw StabilityError(os.str(), w.state.step, particle_id);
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

}  // namespace

void rebuild_neighbours(World& w) {
  State& s = w.state;
  if (s.alive.size() != s.particles.size()) s.alive.assign(s.particles.size(), 1);
  if (s.particles.wall_live.size() != s.particles.size()) s.particles.wall_live.assign(s.particles.size(), kWallSlots);
  build_verlet_list(s.neighbours, s.particles, s.alive);
}

void compute_forces(World& w, Guard& guard) { force_passes(w, guard, /*kick=*/false); }

void step_world(World& w) {
  State& s = w.state;
  Guard guard;
  kick_drift(w, guard);
  if (guard.nan_id >= 0) stop(w, guard.nan_id, "position or velocity is not a number (NaN/inf)");
  s.vibration.advance(w.model.dt_s);
  const double half_skin = 0.5 * s.neighbours.skin_m;
  if (guard.max_disp2 > half_skin * half_skin) rebuild_neighbours(w);
  Guard forces;
  force_passes(w, forces, /*kick=*/true);
  if (forces.worst_overlap > w.model.overlap_limit) {
    std::ostringstream os;
    os << "overlap " << forces.worst_overlap << " of its radius exceeds the limit " << w.model.overlap_limit
       << " (dt " << w.model.dt_s << " s, critical " << w.model.time_step.critical_s
       << " s; a smaller dt or a stiffer material would keep contacts shallow)";
    stop(w, forces.worst_overlap_id, os.str());
  }
  if (s.vibration.running) s.t_s = s.vibration.t_s;
  if (s.settled || !s.shutter_closed) ++s.step; else ++s.settle_steps;
  if (forces.sieve_flag) sieve(w);
  if (s.step % 1000 == 0 && s.step > 0) check_energy(w);
}

}  // namespace sievelab
