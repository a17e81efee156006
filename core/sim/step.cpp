// One fixed step, velocity Verlet (kick-drift-kick, symplectic for the conservative part):
//   1. kick half a step and drift            (paper Eqs. 11-14)
//   2. move the mesh and column to t + dt    (z = A sin(2 pi F t))
//   3. rebuild the neighbour list if some particle moved more than skin/2
//   4. contact forces: particle-particle, particle-wall, particle-mesh, gravity  (Eqs. 1-10)
//   5. kick the second half step
//   6. sieve: count and remove particles that passed below the mesh
// Forces use the half-step velocity for the dashpots (as LIGGGHTS' nve/sphere does).
#include <algorithm>
#include <array>
#include <cmath>
#include <mutex>
#include <sstream>

#include "core/sim/energy.hpp"
#include "core/sim/world.hpp"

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

void combine(Guard& into, const Guard& part, std::mutex& m) {
  std::lock_guard<std::mutex> lock(m);
  // max with ties broken by the smaller id: the same for any split of the work
  if (part.worst_overlap > into.worst_overlap ||
      (part.worst_overlap == into.worst_overlap && part.worst_overlap_id >= 0 &&
       (into.worst_overlap_id < 0 || part.worst_overlap_id < into.worst_overlap_id))) {
    into.worst_overlap = part.worst_overlap;
    into.worst_overlap_id = part.worst_overlap_id;
  }
  if (part.nan_id >= 0 && (into.nan_id < 0 || part.nan_id < into.nan_id)) into.nan_id = part.nan_id;
  into.max_disp2 = std::max(into.max_disp2, part.max_disp2);
}

void note_overlap(Guard& g, double ratio, long id) {
  if (ratio > g.worst_overlap || (ratio == g.worst_overlap && id < g.worst_overlap_id)) {
    g.worst_overlap = ratio;
    g.worst_overlap_id = id;
  }
}

// Particle-particle contacts over the half list; each pair's result goes to its own slot.
void pair_forces(World& w, Guard& guard, std::mutex& m) {
  Particles& p = w.state.particles;
  VerletList& list = w.state.neighbours;
  const ContactLaw law = w.model.particle_law;
  const double dt = w.model.dt_s;
  w.pair_out.resize(8 * list.pairs());
  double* out_all = w.pair_out.data();
  w.pool->parallel_for(p.size(), [&](std::size_t b, std::size_t e) {
    Guard local;
    for (std::size_t i = b; i < e; ++i) {
      for (std::uint32_t k = list.offset[i]; k < list.offset[i + 1]; ++k) {
        const std::uint32_t j = list.partner[k];
        double* out = out_all + 8 * static_cast<std::size_t>(k);
        double* xi_k = &list.xi[3 * static_cast<std::size_t>(k)];
        const Vec3 d(p.x[i] - p.x[j], p.y[i] - p.y[j], p.z[i] - p.z[j]);
        const double rsum = p.radius[i] + p.radius[j];
        const double dist2 = d.squaredNorm();
        if (dist2 >= rsum * rsum) {
          std::fill(out, out + 8, 0.0);
          xi_k[0] = xi_k[1] = xi_k[2] = 0;
          continue;
        }
        const double dist = std::sqrt(dist2);
        const Vec3 n = dist > 0 ? Vec3(d / dist) : Vec3(0, 0, 1);
        const double overlap = rsum - dist;
        const Vec3 wi(p.wx[i], p.wy[i], p.wz[i]), wj(p.wx[j], p.wy[j], p.wz[j]);
        const Vec3 v_rel = Vec3(p.vx[i] - p.vx[j], p.vy[i] - p.vy[j], p.vz[i] - p.vz[j]) -
                           (p.radius[i] * wi + p.radius[j] * wj).cross(n);
        const double r_eff = p.radius[i] * p.radius[j] / rsum;
        const double m_eff = p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j]);
        Vec3 xi(xi_k[0], xi_k[1], xi_k[2]);
        const ContactForce c = hertz_mindlin(law, overlap, r_eff, m_eff, n, v_rel, xi, dt);
        xi_k[0] = xi.x(); xi_k[1] = xi.y(); xi_k[2] = xi.z();
        const Vec3 nt = n.cross(c.tangential);
        out[0] = c.force.x(); out[1] = c.force.y(); out[2] = c.force.z();
        out[3] = nt.x(); out[4] = nt.y(); out[5] = nt.z();
        out[6] = c.dissipated_j;
        out[7] = c.elastic_j;
        note_overlap(local, overlap / std::min(p.radius[i], p.radius[j]), p.id[i]);
      }
    }
    combine(guard, local, m);
  });
}

// Walls, shutter, planes and mesh of one particle, in a fixed order.
int wall_hits(const World& w, std::size_t i, WallHit* hits) {
  const Model& model = w.model;
  const State& s = w.state;
  const Particles& p = s.particles;
  const double r = p.radius[i];
  const double zm = s.vibration.z_m(), vzm = s.vibration.vz_mps();
  int n = 0;
  if (model.column) {
    const double rho = std::hypot(p.x[i], p.y[i]);
    const double overlap = rho + r - model.column_radius_m;
    if (overlap > 0 && rho > 0)
      hits[n++] = {kKeyColumn, Vec3(-p.x[i] / rho, -p.y[i] / rho, 0), overlap, r, vzm};
  }
  if (s.shutter_closed) {
    const double overlap = (zm + model.shutter_z_m) + r - p.z[i];
    if (overlap > 0) hits[n++] = {kKeyShutter, Vec3(0, 0, 1), overlap, r, vzm};
  }
  for (std::size_t k = 0; k < model.planes.size(); ++k) {
    const Plane& pl = model.planes[k];
    const double dist = (Vec3(p.x[i], p.y[i], p.z[i]) - pl.point).dot(pl.normal);
    if (dist < r) hits[n++] = {kKeyPlane0 + k, pl.normal, r - dist, r, 0.0};
  }
  if (model.mesh.kind != MeshKind::none && p.z[i] - r < zm + model.mesh.top_z_m) {
    MeshContact mc[kMaxMeshContacts];
    const int m = mesh_contacts(model.mesh, Vec3(p.x[i], p.y[i], p.z[i] - zm), r, mc);
    for (int k = 0; k < m; ++k)
      hits[n++] = {kKeyMeshBit | mc[k].feature, mc[k].normal, mc[k].overlap_m, mc[k].hertz_radius_m, vzm};
  }
  return n;
}

// Gathers the pair results, adds gravity and the wall contacts, writes force and torque.
void particle_forces(World& w, Guard& guard, std::mutex& m) {
  Particles& p = w.state.particles;
  const VerletList& list = w.state.neighbours;
  const ContactLaw law = w.model.wall_law;
  const double dt = w.model.dt_s, g = w.model.g_mps2;
  w.elastic.resize(p.size());
  const double* pair_out = w.pair_out.data();
  w.pool->parallel_for(p.size(), [&](std::size_t b, std::size_t e) {
    Guard local;
    WallHit hits[kMaxHits];
    for (std::size_t i = b; i < e; ++i) {
      const double r = p.radius[i];
      Vec3 f(0, 0, 0), t(0, 0, 0);
      double dissipated = 0, elastic = 0, work = 0;
      for (std::uint32_t q = list.inc_offset[i]; q < list.inc_offset[i + 1]; ++q) {
        const std::uint32_t code = list.inc_pair[q];
        const double* o = pair_out + 8 * static_cast<std::size_t>(code & ~kPartnerBit);
        const Vec3 fk(o[0], o[1], o[2]);
        if (code & kPartnerBit) f -= fk; else f += fk;
        t -= r * Vec3(o[3], o[4], o[5]);
        dissipated += 0.5 * o[6];
        elastic += 0.5 * o[7];
      }
      f.z() -= p.mass[i] * g;

      const int nh = wall_hits(w, i, hits);
      WallHistory* slots = &p.wall[i * kWallSlots];
      for (int s = 0; s < kWallSlots; ++s) {  // forget contacts that ended
        if (slots[s].key == 0) continue;
        bool live = false;
        for (int h = 0; h < nh; ++h) live |= hits[h].key == slots[s].key;
        if (!live) slots[s] = WallHistory{};
      }
      const Vec3 v(p.vx[i], p.vy[i], p.vz[i]), omega(p.wx[i], p.wy[i], p.wz[i]);
      for (int h = 0; h < nh; ++h) {
        const WallHit& hit = hits[h];
        WallHistory* slot = nullptr;
        for (int s = 0; s < kWallSlots && !slot; ++s)
          if (slots[s].key == hit.key) slot = &slots[s];
        for (int s = 0; s < kWallSlots && !slot; ++s)
          if (slots[s].key == 0) { slot = &slots[s]; slot->key = hit.key; }
        Vec3 xi = slot ? Vec3(slot->xi[0], slot->xi[1], slot->xi[2]) : Vec3(0, 0, 0);
        const Vec3 v_wall(0, 0, hit.wall_vz_mps);
        const Vec3 v_rel = v - r * omega.cross(hit.normal) - v_wall;
        const ContactForce c = hertz_mindlin(law, hit.overlap_m, hit.r_eff_m, p.mass[i], hit.normal, v_rel, xi, dt);
        if (slot) { slot->xi[0] = xi.x(); slot->xi[1] = xi.y(); slot->xi[2] = xi.z(); }
        f += c.force;
        t -= r * hit.normal.cross(c.tangential);
        dissipated += c.dissipated_j;
        elastic += c.elastic_j;
        work += c.force.dot(v_wall) * dt;  // power the moving wall puts into the particle
        note_overlap(local, hit.overlap_m / r, p.id[i]);
      }
      p.fx[i] = f.x(); p.fy[i] = f.y(); p.fz[i] = f.z();
      p.tx[i] = t.x(); p.ty[i] = t.y(); p.tz[i] = t.z();
      w.elastic[i] = elastic;
      p.dissipated[i] += dissipated;
      p.work_in[i] += work;
    }
    combine(guard, local, m);
  });
}

void kick(World& w, Guard* guard, std::mutex& m, bool drift) {
  Particles& p = w.state.particles;
  const double dt = w.model.dt_s, h = 0.5 * dt;
  w.pool->parallel_for(p.size(), [&](std::size_t b, std::size_t e) {
    Guard local;
    for (std::size_t i = b; i < e; ++i) {
      p.vx[i] += h * p.fx[i] * p.inv_mass[i];
      p.vy[i] += h * p.fy[i] * p.inv_mass[i];
      p.vz[i] += h * p.fz[i] * p.inv_mass[i];
      p.wx[i] += h * p.tx[i] * p.inv_inertia[i];
      p.wy[i] += h * p.ty[i] * p.inv_inertia[i];
      p.wz[i] += h * p.tz[i] * p.inv_inertia[i];
      if (!drift) continue;
      p.x[i] += dt * p.vx[i];
      p.y[i] += dt * p.vy[i];
      p.z[i] += dt * p.vz[i];
      const double dx = p.x[i] - p.x0[i], dy = p.y[i] - p.y0[i], dz = p.z[i] - p.z0[i];
      const double d2 = dx * dx + dy * dy + dz * dz;
      if (!std::isfinite(d2) || !std::isfinite(p.vx[i] + p.vy[i] + p.vz[i])) {
        if (local.nan_id < 0 || p.id[i] < local.nan_id) local.nan_id = p.id[i];
      } else if (d2 > local.max_disp2) {
        local.max_disp2 = d2;
      }
    }
    if (guard) combine(*guard, local, m);
  });
}

[[noreturn]] void stop(const World& w, long particle_id, const std::string& cause) {
  std::ostringstream os;
  os << "stability guard: step " << w.state.step << " (t = " << w.state.t_s << " s)";
  if (particle_id >= 0) os << ", particle " << particle_id;
  os << ": " << cause;
  throw StabilityError(os.str(), w.state.step, particle_id);
}

// Counts and removes what passed below the mesh; checks that nothing left the domain.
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
  build_verlet_list(s.neighbours, s.particles, s.alive);
}

void compute_forces(World& w, Guard& guard) {
  std::mutex m;
  pair_forces(w, guard, m);
  particle_forces(w, guard, m);
}

void step_world(World& w) {
  State& s = w.state;
  std::mutex m;
  Guard guard;
  kick(w, &guard, m, /*drift=*/true);
  if (guard.nan_id >= 0) stop(w, guard.nan_id, "position or velocity is not a number (NaN/inf)");
  s.vibration.advance(w.model.dt_s);
  const double half_skin = 0.5 * s.neighbours.skin_m;
  if (guard.max_disp2 > half_skin * half_skin) rebuild_neighbours(w);
  Guard forces;
  compute_forces(w, forces);
  if (forces.worst_overlap > w.model.overlap_limit) {
    std::ostringstream os;
    os << "overlap " << forces.worst_overlap << " of its radius exceeds the limit " << w.model.overlap_limit
       << " (dt " << w.model.dt_s << " s, critical " << w.model.time_step.critical_s
       << " s; a smaller dt or a stiffer material would keep contacts shallow)";
    stop(w, forces.worst_overlap_id, os.str());
  }
  kick(w, nullptr, m, /*drift=*/false);
  if (s.vibration.running) s.t_s = s.vibration.t_s;
  if (s.settled || !s.shutter_closed) ++s.step; else ++s.settle_steps;
  sieve(w);
  if (s.step % 1000 == 0 && s.step > 0) check_energy(w);
}

}  // namespace sievelab
