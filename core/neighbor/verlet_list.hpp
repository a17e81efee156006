// Neighbour search: a cell list builds a half Verlet list (pairs i < j closer than
// r_i + r_j + skin); it is rebuilt when some particle has moved more than skin/2 since the
// last build, so no contact is missed in between. At each build the particles are sorted by
// cell (memory locality) and sieved ones are dropped; the tangential history of every pair in
// contact is carried over to the same two particles (renumbered by the sort).
//
// Blocks (for a force pass that is the same on any number of threads): the sorted particles
// are cut into a number of contiguous blocks chosen from the particle count alone, of the
// lengths block_share asks for (equal by default; the step sets it, core/sim/block_balance.hpp),
// or with one_block all in the first (the step's choice while one thread runs them all).
// Cells are ordered with x slowest, so a block is a slab across the column and few pairs
// cross from one block into the next. A pair whose two particles lie in one block is summed
// straight into both particles (owner order), a "cross" pair's result goes through a slot that
// the later block reads first; the summation order of every force is fixed by the list alone,
// wherever the blocks are cut.
#pragma once
#include <cstdint>
#include <utility>
#include <vector>

#include "core/sim/particles.hpp"

namespace sievelab {

struct VerletList {
  double skin_m = 0;
  // pairs in CSR form over the owner i: pairs of i are [offset[i], offset[i+1]), partners j > i
  // in increasing order; [cross_begin[i], offset[i+1]) are those whose partner is in a later block
  std::vector<std::uint32_t> offset;       // (n + 1)
  std::vector<std::uint32_t> owner;        // (pairs)
  // (the arrays the force passes write or read per pair: spaced, see core/util/spaced_array.hpp)
  SpacedArray<std::uint32_t> partner;      // (pairs)
  SpacedArray<double> xi;                  // (pairs x 3) tangential history, 0 when not touching
  SpacedArray<std::uint8_t> touching;      // (pairs) xi may be non-zero (0: it is zero)
  std::vector<std::uint32_t> block_start;  // (blocks + 1) first particle of each block
  // (blocks) each block's share of the particles at the next build, summing to 1; ignored
  // (equal shares) unless it has one per block
  std::vector<double> block_share;
  // every particle in the first block, the others empty (set by the step while one thread runs
  // them all: with nothing to split, a cut only adds cross pairs and pass B); before block_share
  bool one_block = false;
  std::vector<std::uint32_t> cross_begin;  // (n)
  std::vector<std::uint32_t> cross_slot;   // (n) slot of i's first cross pair; the rest follow
  // cross pairs by partner: those of particle p are cross_in[cross_in_offset[p] ..
  // cross_in_offset[p+1]), slot numbers in increasing owner order
  std::vector<std::uint32_t> cross_in_offset;  // (n + 1)
  std::vector<std::uint32_t> cross_in;         // (cross pairs)
  std::vector<std::uint32_t> cross_pair;       // (cross pairs) slot -> pair index
  std::uint64_t builds = 0;

  // work space of the rebuild, kept so that a rebuild allocates nothing once warm
  struct Scratch {
    struct Held {
      std::uint32_t owner, partner;  // the pair by its particles' indices before the rebuild
      double xi[3];
    };
    std::vector<Held> old;  // the pairs with a history
    std::vector<std::uint32_t> living, cell_start, cell_index, order, fill;
    std::vector<std::uint32_t> renumber;  // (particles before the rebuild) new index, or kGone
    std::vector<std::uint32_t> near;      // (particles + 1) one owner's partners as they are found
  } scratch;

  std::size_t pairs() const { return owner.size(); }
  std::size_t cross_pairs() const { return cross_pair.size(); }
  int blocks() const { return static_cast<int>(block_start.size()) - 1; }
};

// Blocks for n particles: 2 up to 16,384 particles, then one more pair per 16,384 (at most
// kMaxBlocks); a function of n alone, never of the thread count.
inline constexpr int kMaxBlocks = 64;
int block_count(std::size_t n);

// Rebuilds the list. Particles with alive[i] == 0 are removed; the rest are reordered by cell.
// alive is resized to the new particle count (all 1).
void build_verlet_list(VerletList& list, Particles& p, std::vector<std::uint8_t>& alive);

// Cuts the n particles of the list into blocks again, as a build would (one_block,
// block_share), and with them which pairs cross and their slots; the pairs, their order and
// histories stay, so the steps' bits do too. Nothing before the first build.
void recut_blocks(VerletList& list, std::size_t n);

}  // namespace sievelab
