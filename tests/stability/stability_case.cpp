#include "stability_case.hpp"

#include <cmath>
#include <optional>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>

#include "core/sim/energy.hpp"
#include "core/sim/world.hpp"

namespace sievelab::stability {

Scene small_bed() {
  Scene s;
  s.name = "stability";
  s.column.diameter_m = 0.06;
  s.particles.small_count = 30;
  s.particles.large_count = 30;
  s.particles.settle = false;
  s.particles.seed = 3;
  return s;
}

namespace {

void check(const World& w, Outcome& o) {
  const Particles& p = w.state.particles;
  const Model& m = w.model;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double sum = p.x[i] + p.y[i] + p.z[i] + p.vx[i] + p.vy[i] + p.vz[i] + p.wx[i] + p.wy[i] + p.wz[i];
    if (!std::isfinite(sum)) o.all_finite = false;
    if (m.column && std::hypot(p.x[i], p.y[i]) > m.column_radius_m) ++o.outside_wall;
    if (p.z[i] > m.domain_top_m || p.z[i] < m.domain_bottom_m) ++o.outside_domain;
  }
  const EnergyLedger l = energy_ledger(w);
  const EnergyBalance b = energy_balance(l);
  const double excess = l.kinetic_j + l.potential_j + l.elastic_j - l.initial_j - l.work_in_j;
  if (b.reference_j > 0) o.worst_excess = std::max(o.worst_excess, excess / b.reference_j);
  if (!std::isfinite(excess)) o.worst_excess = NAN;
  o.large_leaked = w.state.large_leaked;
  o.small_sieved = w.state.small_sieved;
}

}  // namespace

Outcome run_case(const Scene& scene, double duration_s, bool allow_unstable, int threads) {
  Outcome o;
  std::optional<Simulation> sim;
  try {
    sim.emplace(scene, SimulationOptions{threads, allow_unstable});
  } catch (const SceneError& e) {
    o.refused = true;
    o.refusal = e.what();
    o.refused_key = e.key();
    return o;
  } catch (const StabilityError& e) {
    o.refused = true;
    o.refusal = e.what();
    return o;
  }
  o.dt_s = sim->time_step().dt_s;
  o.warnings = sim->warnings();
  const World& w = sim->world();
  o.particles_start = sim->particle_count();
  try {
    sim->settle();
    while (sim->time_s() + 0.5 * o.dt_s < duration_s) {
      sim->step();
      if (sim->step_count() % kCheckEvery == 0) check(w, o);
    }
  } catch (const StabilityError& e) {
    o.stopped = true;
    o.stop = e.what();
  }
  check(w, o);
  o.steps = sim->step_count();
  o.last_sample = sim->sample();
  o.particles_end = sim->particle_count();
  const EnergyBalance b = energy_balance(sim->energy());
  o.residual_relative = b.relative;
  o.work_in_j = sim->energy().work_in_j;
  return o;
}

std::string Outcome::describe() const {
  std::ostringstream os;
  if (refused) return "refused: " + refusal;
  os << (stopped ? "stopped: " + stop + "; " : "") << steps << " steps of " << dt_s << " s, finite " << all_finite
     << ", worst energy excess " << worst_excess << ", final residual " << residual_relative << ", work in "
     << work_in_j << " J, large leaked " << large_leaked << ", outside wall " << outside_wall
     << ", outside domain " << outside_domain << ", particles " << particles_start << " -> " << particles_end;
  return os.str();
}

bool follow_advice(Scene& scene, const std::string& refusal) {
  bool any = false;
  auto last_value = [&](const std::string& key, double& out) {
    const std::regex re(std::regex_replace(key, std::regex("\\."), "\\.") + " = ([0-9.eE+-]+)");
    bool found = false;
    for (auto it = std::sregex_iterator(refusal.begin(), refusal.end(), re); it != std::sregex_iterator(); ++it) {
      out = std::stod((*it)[1]);
      found = true;
    }
    return found;
  };
  double v;
  if (last_value("time.dt_s", v)) scene.time.dt_s = v, scene.time.dt_auto = false, any = true;
  if (last_value("material.youngs_modulus_pa", v)) {
    scene.material.youngs_modulus_pa = v;
    any = true;
  }
  if (last_value("wall.youngs_modulus_pa", v)) scene.wall.youngs_modulus_pa = v, any = true;
  return any;
}

void expect_stable(const Outcome& o, int min_steps, bool leaks_allowed) {
  ::testing::Test::RecordProperty("outcome", o.describe());
  ASSERT_FALSE(o.refused) << o.refusal;
  EXPECT_FALSE(o.stopped) << o.stop;
  EXPECT_GE(o.steps, static_cast<std::uint64_t>(min_steps)) << o.describe();
  EXPECT_TRUE(o.all_finite) << o.describe();
  const Sample& s = o.last_sample;
  EXPECT_TRUE(std::isfinite(s.residue + s.blocked_fraction + s.rel_velocity_mps + s.small_bottom_fraction))
      << "residue " << s.residue << ", blocked " << s.blocked_fraction << ", rel velocity " << s.rel_velocity_mps;
  EXPECT_LE(o.worst_excess, kEnergyWarningFraction) << o.describe();
  EXPECT_LE(std::abs(o.residual_relative), kEnergyWarningFraction) << "the run would warn: " << o.describe();
  if (!leaks_allowed) {
    EXPECT_EQ(o.large_leaked, 0) << o.describe();
  }
  EXPECT_EQ(o.particles_start - o.particles_end, o.small_sieved + o.large_leaked) << "every particle gone is counted";
  EXPECT_EQ(o.outside_wall, 0) << o.describe();
  EXPECT_EQ(o.outside_domain, 0) << o.describe();
  EXPECT_GT(o.work_in_j, 0) << o.describe();
}

}  // namespace sievelab::stability
