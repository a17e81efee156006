#include "core/sim/energy.hpp"

#include <cmath>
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
    l.elastic_j += i < w.elastic.size() ? w.elastic[i] : 0.0;
    l.work_in_j += p.work_in[i];
    l.dissipated_j += p.dissipated[i];
  }
  // particles that left carried their energy with them: count it as if still here
  l.kinetic_j += w.state.removed_energy_j;
  l.work_in_j += w.state.removed_work_j;
  l.dissipated_j += w.state.removed_dissipated_j;
  l.initial_j = w.state.initial_energy_j;
  return l;
}

void reset_energy_ledger(World& w) {
  Particles& p = w.state.particles;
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
  const double scale = l.work_in_j + l.dissipated_j + l.kinetic_j + l.elastic_j + bed_scale + 1e-12;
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

}  // namespace sievelab
