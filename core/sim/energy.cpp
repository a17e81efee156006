#include "core/sim/energy.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/sim/world.hpp"

namespace sievelab {

double particle_energy_j(const World& w, std::size_t i) {
  const Particles& p = w.state.particles;
  const double v2 = p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i];
  const double w2 = p.wx[i] * p.wx[i] + p.wy[i] * p.wy[i] + p.wz[i] * p.wz[i];
  return 0.5 * p.mass[i] * v2 + 0.5 * w2 / p.inv_inertia[i] + p.mass[i] * w.model.g_mps2 * p.z[i];
}

EnergyLedger energy_ledger(const World& w) {
  const Particles& p = w.state.particles;
  EnergyLedger l;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double pe = p.mass[i] * w.model.g_mps2 * p.z[i];
    l.potential_j += pe;
    l.kinetic_j += particle_energy_j(w, i) - pe;
    l.work_in_j += p.work_in[i];
    l.dissipated_j += p.dissipated[i];
  }
  // The whole vector: after a particle is sieved the list is rebuilt and the particles reordered
  // while `elastic` keeps the order (and length) of the last force pass; its sum is still right.
  for (double e : w.elastic) l.elastic_j += e;
  // particles that left carried their energy with them: count it as if still here
  l.kinetic_j += w.state.removed_energy_j;
  l.work_in_j += w.state.removed_work_j;
  l.dissipated_j += w.state.removed_dissipated_j;
  l.initial_j = w.state.initial_energy_j;
  return l;
}

void reset_energy_ledger(World& w) {
  Particles& p = w.state.particles;
  // forces of the state at t = 0 (a just-opened shutter gone); the histories stay as they were,
  // since a force pass also advances them by one step's slip
  // (only the used slots and the pairs with a history are kept aside: a full copy of both
  // would be a third of the peak memory at large N)
  VerletList& list = w.state.neighbours;
  // (by their bits: a -0 component is kept as it was)
  auto nonzero = [&](std::size_t k) {
    return (std::bit_cast<std::uint64_t>(list.xi[3 * k]) | std::bit_cast<std::uint64_t>(list.xi[3 * k + 1]) |
            std::bit_cast<std::uint64_t>(list.xi[3 * k + 2])) != 0;
  };
  std::size_t used = 0, held = 0;
  for (const WallHistory& h : p.wall) used += h.key != 0;
  for (std::size_t k = 0; k < list.pairs(); ++k) held += nonzero(k);
  std::vector<std::pair<std::size_t, WallHistory>> wall_xi;
  wall_xi.reserve(used);
  for (std::size_t k = 0; k < p.wall.size(); ++k)
    if (p.wall[k].key != 0) wall_xi.emplace_back(k, p.wall[k]);
  std::vector<std::uint32_t> pair_k;
  std::vector<double> pair_xi;
  pair_k.reserve(held);
  pair_xi.reserve(3 * held);
  for (std::size_t k = 0; k < list.pairs(); ++k)
    if (nonzero(k)) {
      pair_k.push_back(static_cast<std::uint32_t>(k));
      pair_xi.insert(pair_xi.end(), &list.xi[3 * k], &list.xi[3 * k] + 3);
    }
  Guard ignored;
  compute_forces(w, ignored);
  // what the pass wrote is undone: every pair and slot back to its value before it (bit for
  // bit: a zero stays zero, the rest is copied back)
  std::fill(list.xi.begin(), list.xi.end(), 0.0);
  for (std::size_t m = 0; m < pair_k.size(); ++m)
    for (int d = 0; d < 3; ++d) list.xi[3 * pair_k[m] + d] = pair_xi[3 * m + d];
  std::fill(p.wall.begin(), p.wall.end(), WallHistory{});
  for (const auto& [k, h] : wall_xi) p.wall[k] = h;
  for (std::size_t i = 0; i < p.size(); ++i) { p.work_in[i] = 0; p.dissipated[i] = 0; }
  w.state.removed_energy_j = w.state.removed_work_j = w.state.removed_dissipated_j = 0;
  const EnergyLedger l = energy_ledger(w);
  w.state.initial_energy_j = l.kinetic_j + l.potential_j + l.elastic_j;
}

void check_energy(const World& w) {
  const EnergyLedger l = energy_ledger(w);
  const Particles& p = w.state.particles;
  double bed_scale = 0;  // potential of each particle one radius up: the smallest energy that matters
  for (std::size_t i = 0; i < p.size(); ++i) bed_scale += p.mass[i] * std::abs(w.model.g_mps2) * p.radius[i];
  // Every term by its size: the scale measures energy that moved, in either direction. Work in
  // is negative when a particle lands on a mesh moving down; the kinetic term holds the energy
  // sieved particles carried away, with their potential energy relative to z = 0 (negative
  // below it): with signs the scale could fall below zero and any residual would trip.
  const double scale = std::abs(l.work_in_j) + std::abs(l.dissipated_j) + std::abs(l.kinetic_j) +
                       std::abs(l.elastic_j) + bed_scale + 1e-12;
  const double residual = l.residual_j();
  if (!(residual <= kEnergyGrowthLimit * scale)) {
    std::ostringstream os;
    os << "stability guard: step " << w.state.step << " (t = " << w.state.t_s
       << " s): energy grew with no source: residual " << residual << " J against "
       << scale << " J that flowed (work in " << l.work_in_j << " J, dissipated " << l.dissipated_j
       << " J); dt " << w.model.dt_s << " s, critical " << w.model.time_step.critical_s << " s";
    throw StabilityError(os.str(), w.state.step, -1);
  }
}

EnergyBalance energy_balance(const EnergyLedger& l) {
  EnergyBalance b;
  b.residual_j = l.residual_j();
  b.reference_j = std::max(std::abs(l.work_in_j), l.dissipated_j + l.kinetic_j + l.elastic_j);
  if (!std::isfinite(b.residual_j)) b.relative = NAN;
  else b.relative = b.reference_j > 0 ? b.residual_j / b.reference_j : 0.0;
  // NaN (a blown-up run) warns too
  b.warning = !(std::abs(b.relative) <= kEnergyWarningFraction);
  char text[256];
  std::snprintf(text, sizeof text, "energy balance: residual %.3g J = %.3g%% of %.3g J put through", b.residual_j,
                100 * b.relative, b.reference_j);
  b.message = text;
  if (b.warning) {
    std::snprintf(text, sizeof text, " - above the %.3g%% threshold: the time step is too coarse for these "
                  "contacts (try a smaller time.dt_s; `sievelab converge` shows what it costs)",
                  100 * kEnergyWarningFraction);
    b.message += text;
  }
  return b;
}

}  // namespace sievelab
