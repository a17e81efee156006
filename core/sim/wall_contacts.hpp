// One particle's contacts with the walls, the shutter, the planes and the mesh in pass C
// (core/sim/contact_pass.cpp): which it touches, in a fixed order, and their Hertz-Mindlin
// forces (paper Eqs. 1-10) with the tangential history kept in the particle's slots.
// Mesh kind, column and planes are template parameters: a scene without them has no code for
// them in its loop.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/mesh/mesh_features.hpp"
#include "core/sim/step_kernels.hpp"

namespace sievelab::step_detail {

struct WallHit {
  std::uint64_t key;
  Vec3 normal;       // from the wall to the particle centre
  double overlap_m;
  double r_eff_m;
  double wall_vz_mps;
};
inline constexpr int kMaxHits = kMaxMeshContacts + 2 + 16;

// Pass C's template parameter for the mesh: a kind, or kAnyKind for the generic pass that
// tests every feature at run time (the yardstick of the specialised ones, World::generic_step).
constexpr int kind_code(MeshKind k) { return static_cast<int>(k); }
inline constexpr int kAnyKind = -1;

// Everything pass C needs that is fixed for one step.
struct PassConstants {
  double dt, h, g;
  double zm, vzm;          // mesh (and column) position and velocity at t + dt
  double shutter_top;      // shutter top surface, lab frame
  bool shutter;
  bool kick;               // second half kick and sieve checks (false: forces only)
  double below;            // lab-frame z under which a particle has passed the mesh
};

// A particle's running sums in pass C: force (N), torque (N m), energies (J).
struct Sums {
  double f0, f1, f2, t0, t1, t2, dissipated, elastic;
};
// The same, one cache line each: pass C's record of the particles of a block.
struct alignas(64) PairSums : Sums {};

// Walls, shutter, planes and mesh touching particle i, in a fixed order, into hits.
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

// The used slots of a particle's wall history kept first (wall_live: their count, or a bound
// on where they are): the contacts that ended are forgotten and the rest moved down in order.
// Which contacts have a slot (and their values) is what first-free reuse would give: only
// where a slot lives differs, so one cache line is touched for a particle on the floor, not
// all eight slots. Returns the count of used slots.
inline int keep_live_slots(WallHistory* slots, int bound, const WallHit* hits, int nh) {
  int used = 0;
  for (int s = 0; s < bound; ++s) {
    if (slots[s].key == 0) continue;
    bool live = false;
    for (int hh = 0; hh < nh; ++hh) live |= hits[hh].key == slots[s].key;
    if (!live) { slots[s] = WallHistory{}; continue; }
    if (s != used) { slots[used] = slots[s]; slots[s] = WallHistory{}; }
    ++used;
  }
  return used;
}

// The forces of particle i's wall and mesh contacts, added to its sums (and work, J, the power
// the moving walls put into it over the step); a new contact takes the next free slot.
template <int Kind, bool Column, bool Planes>
inline void add_wall_forces(const Model& model, const View& v, const PassConstants& pc, std::size_t i, long id,
                            WallHistory* __restrict wall, WallHit* hits, Sums& sum, double& work, Guard& guard) {
  const int nh = wall_hits<Kind, Column, Planes>(model, v, pc, i, hits);
  if (nh == 0 && !v.wall_live[i]) return;
  const double r = v.radius[i], dt = pc.dt;
  WallHistory* slots = &wall[i * kWallSlots];
  int used = keep_live_slots(slots, std::min<int>(v.wall_live[i], kWallSlots), hits, nh);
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
    const ContactForce c = hertz_mindlin(model.wall_law, hit.overlap_m, hit.r_eff_m, v.mass[i], hit.normal, v_rel, xi, dt);
    if (wslot) { wslot->xi[0] = xi.x(); wslot->xi[1] = xi.y(); wslot->xi[2] = xi.z(); }
    const Vec3 torque = r * hit.normal.cross(c.tangential);
    sum.f0 += c.force.x(); sum.f1 += c.force.y(); sum.f2 += c.force.z();
    sum.t0 -= torque.x(); sum.t1 -= torque.y(); sum.t2 -= torque.z();
    sum.dissipated += c.dissipated_j;
    sum.elastic += c.elastic_j;
    work += c.force.dot(v_wall) * dt;
    note_overlap(guard, hit.overlap_m / r, id);
  }
  v.wall_live[i] = static_cast<std::uint8_t>(used);
}

}  // namespace sievelab::step_detail
