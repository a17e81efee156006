#include "core/sim/block_balance.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace sievelab {

void rebalance_blocks(BlockBalance& balance, VerletList& list) {
  const int blocks = list.blocks();
  if (blocks < 2 || blocks > kMaxBlocks) return;
  // the rate of each block's thread: particles per second of pass C
  double rate[kMaxBlocks] = {};
  double rate_sum = 0;
  bool all_timed = true;
  for (int b = 0; b < blocks; ++b) {
    const double n_b = static_cast<double>(list.block_start[b + 1] - list.block_start[b]);
    const double t_b = balance.pass_c[b].seconds;
    all_timed = all_timed && n_b > 0 && t_b > 0 && std::isfinite(t_b);
    rate[b] = all_timed ? n_b / t_b : 0;
    rate_sum += rate[b];
  }
  for (int b = 0; b < kMaxBlocks; ++b) balance.pass_c[b].seconds = 0;
  if (!all_timed || !(rate_sum > 0) || !std::isfinite(rate_sum)) return;
  const double equal = 1.0 / blocks;
  std::vector<double> share(static_cast<std::size_t>(blocks));
  double sum = 0;
  for (int b = 0; b < blocks; ++b) {
    const double old = list.block_share.size() == share.size() ? list.block_share[b] : equal;
    // the share that would have made every block take the same time: its rate's part of all
    share[b] = std::clamp(0.5 * (old + rate[b] / rate_sum), 0.5 * equal, 1.5 * equal);
    sum += share[b];
  }
  for (double& s : share) s /= sum;
  list.block_share = std::move(share);
}

}  // namespace sievelab
