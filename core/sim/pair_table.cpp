// The pair constants of the listed pairs (core/sim/pair_kernel.hpp), built with the list:
// they depend only on the two particles' radius and mass, which the step never changes.
//
// Kinds of particle (radius and mass, bit for bit) first: one entry per kind of pair, the same
// numbers as one per pair (the same function of the same inputs), 36 bytes less per pair to
// keep and stream; one per pair when there are more than PairTable::kMaxSpecies kinds.
#include <array>
#include <bit>

#include "core/sim/step_passes.hpp"

namespace sievelab {

namespace {

// Each particle's kind into t.species; false when there are more than kMaxSpecies kinds.
// first[a]: a particle of kind a.
bool find_species(const Particles& p, PairTable& t, std::array<std::size_t, PairTable::kMaxSpecies>& first,
                  int& kinds) {
  std::array<std::uint64_t, 2 * PairTable::kMaxSpecies> kind{};
  kinds = 0;
  t.species.resize(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::uint64_t r = std::bit_cast<std::uint64_t>(p.radius[i]), ms = std::bit_cast<std::uint64_t>(p.mass[i]);
    int a = 0;
    while (a < kinds && !(kind[2 * a] == r && kind[2 * a + 1] == ms)) ++a;
    if (a == kinds) {
      if (kinds == PairTable::kMaxSpecies) return false;
      kind[2 * a] = r;
      kind[2 * a + 1] = ms;
      first[a] = i;
      ++kinds;
    }
    t.species[i] = static_cast<std::uint8_t>(a);
  }
  return true;
}

}  // namespace

void build_pair_table(World& w) {
  const Model& m = w.model;
  const Particles& p = w.state.particles;
  const VerletList& list = w.state.neighbours;
  PairTable& t = w.pair_table;
  std::array<std::size_t, PairTable::kMaxSpecies> first{};
  int kinds = 0;
  t.kind.resize(list.pairs());
  if (find_species(p, t, first, kinds)) {
    t.species_count = kinds;
    t.species_pairs.resize(static_cast<std::size_t>(kinds) * kinds);
    for (int a = 0; a < kinds; ++a)
      for (int b = 0; b < kinds; ++b) {
        const std::size_t i = first[a], j = first[b];
        t.species_pairs[a * kinds + b] = pair_constants(m.particle_law, p.radius[i], p.radius[j], p.mass[i], p.mass[j], m.dt_s);
      }
    for (std::size_t k = 0; k < list.pairs(); ++k)
      t.kind[k] = static_cast<std::uint32_t>(t.species[list.owner[k]] * kinds + t.species[list.partner[k]]);
    std::vector<PairConstants>().swap(t.per_pair);
  } else {
    t.species_count = 0;
    t.per_pair.resize(list.pairs());
    for (std::size_t k = 0; k < list.pairs(); ++k) {
      const std::uint32_t i = list.owner[k], j = list.partner[k];
      t.per_pair[k] = pair_constants(m.particle_law, p.radius[i], p.radius[j], p.mass[i], p.mass[j], m.dt_s);
      t.kind[k] = static_cast<std::uint32_t>(k);
    }
  }
}

}  // namespace sievelab
