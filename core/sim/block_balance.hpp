// Where the step's blocks are cut: each block's share of the particles, so that the threads
// that run them finish pass C together.
//
// Why: every pass ends at a barrier, so the step is as slow as its slowest block. Blocks of
// equal length take equal time only on equal cores; on a shared host one core is often slower
// (on the project's VM, the woven bed on one thread pinned to core 0 stepped at 0.25-0.27 of
// real time, on core 1 at 0.325), and pass C on two threads then took 14.8 us on one block and
// 22.3 on the other. More, shorter blocks would let the faster thread take more of them, but
// every block boundary costs cache lines that move between the cores (a round trip there is
// ~400 ns: sievelab_split_probe --line-only); four blocks stepped 15 % slower than two.
// Instead the two blocks stay, and the cut moves: at each rebuild of the list, each block's
// share follows the rate (particles per second) at which its thread ran pass C since the last.
//
// The bits do not depend on where the blocks are cut: every sum runs over the particle's pairs
// in the list's order (incoming by owner, then its own), whichever block the pair falls in
// (contact_pass.cpp), so the cut may follow the clock
// (PinnedHash.AnyCutOfTheBlocksKeepsTheBits).
#pragma once
#include <array>
#include <chrono>

#include "core/neighbor/verlet_list.hpp"

namespace sievelab {

struct BlockBalance {
  // each block's own cache line: the threads write their blocks' times side by side
  struct alignas(64) BlockTime {
    double seconds = 0;
  };
  std::array<BlockTime, kMaxBlocks> pass_c{};  // wall time of pass C per block since the last cut
};

// Times one block's pass C into balance (the thread that ran it writes only its block's line).
class BlockTimer {
 public:
  using Clock = std::chrono::steady_clock;
  BlockTimer(BlockBalance* balance, int block) : balance_(balance), block_(block) {
    if (balance_) start_ = Clock::now();
  }
  ~BlockTimer() {
    if (balance_) balance_->pass_c[block_].seconds += std::chrono::duration<double>(Clock::now() - start_).count();
  }
  BlockTimer(const BlockTimer&) = delete;
  BlockTimer& operator=(const BlockTimer&) = delete;

 private:
  BlockBalance* balance_;
  int block_;
  Clock::time_point start_{};
};

// The shares for the next cut (into list.block_share) from the times since the last and the
// blocks the list has now; the times start again. Each block's share becomes the mean of its
// old share and the one that would have made the blocks take equal time, within [1/2, 3/2] of
// an equal share; blocks that were not all timed (one thread, steps on one thread) keep the
// shares they have.
void rebalance_blocks(BlockBalance& balance, VerletList& list);

}  // namespace sievelab
