// The passes that make up one step (core/sim/step.cpp calls them in the paper's order), each a
// task over the blocks of the neighbour list (verlet_list.hpp), whichever thread runs it.
#pragma once
#include "core/sim/world.hpp"

namespace sievelab {

namespace step_detail {
struct PassConstants;
}

// Pass A: kick half a step and drift (paper Eqs. 11-14); into guard the largest displacement
// since the list was built and the first particle that is not finite (core/sim/step_passes.cpp).
void integrate_first_half(World& w, Guard& guard);

// Passes B and C: the contact forces, gravity and, with kick, the second half kick and the
// sieve's checks; into guard the deepest overlap and whether the sieve has work. With a
// clock, the time up to the end of pass B goes to Stage::pair_contacts.
void contact_forces(World& w, Guard& guard, bool kick, StageClock* clock = nullptr);

// Per list build: the pair constants of every listed pair (core/sim/pair_table.cpp).
void build_pair_table(World& w);

// The pass kernels (core/sim/contact_pass.cpp): pass B over one block, and pass C's function
// for the scene (specialised on its mesh kind, column and planes, or the generic one).
void cross_pairs(World& w, int block, Guard& guard);
using BlockPass = void (*)(World&, const step_detail::PassConstants&, int, Guard&);
BlockPass pick_block_pass(const Model& m, bool generic);

}  // namespace sievelab
