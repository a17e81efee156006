// The energy ledger: what the particles hold (kinetic, potential, elastic in their contacts),
// what the moving walls and mesh put in, what damping and friction took out, and what sieved
// particles carried away. Exact bookkeeping makes the residual a measure of integration error.
#pragma once
#include <cstddef>

#include "core/sim/simulation.hpp"

namespace sievelab {

class World;

double particle_energy_j(const World& w, std::size_t i);  // kinetic + potential of one particle
EnergyLedger energy_ledger(const World& w);
void reset_energy_ledger(World& w);                       // t = 0: zero the tallies, note E0

// Guard: energy that grew with no source. Trips (StabilityError) when the residual exceeds
// kEnergyGrowthLimit of the energy that has flowed through the system.
inline constexpr double kEnergyGrowthLimit = 0.5;
void check_energy(const World& w);

}  // namespace sievelab
