// Neighbour search: a cell list builds a half Verlet list (pairs i < j closer than
// r_i + r_j + skin); it is rebuilt when some particle has moved more than skin/2 since the
// last build, so no contact is missed in between. At each build the particles are sorted by
// cell (memory locality) and sieved ones are dropped; the tangential history of every pair in
// contact is carried over by the particles' stable ids.
#pragma once
#include <cstdint>
#include <vector>

#include "core/sim/particles.hpp"

namespace sievelab {

struct VerletList {
  double skin_m = 0;
  // pairs in CSR form over the owner i: pairs of i are [offset[i], offset[i+1]), partner j > i
  std::vector<std::uint32_t> offset;   // (n + 1)
  std::vector<std::uint32_t> owner;    // (pairs)
  std::vector<std::uint32_t> partner;  // (pairs)
  std::vector<double> xi;              // (pairs x 3) tangential history
  // incidence for the gather: pairs touching particle p are inc_pair[inc_offset[p] .. inc_offset[p+1]),
  // in increasing pair order; the high bit marks p as the partner (j) of the pair
  std::vector<std::uint32_t> inc_offset;  // (n + 1)
  std::vector<std::uint32_t> inc_pair;    // (2 x pairs)
  std::uint64_t builds = 0;

  std::size_t pairs() const { return owner.size(); }
};

inline constexpr std::uint32_t kPartnerBit = 0x80000000u;

// Rebuilds the list. Particles with alive[i] == 0 are removed; the rest are reordered by cell.
// alive is resized to the new particle count (all 1).
void build_verlet_list(VerletList& list, Particles& p, std::vector<std::uint8_t>& alive);

}  // namespace sievelab
