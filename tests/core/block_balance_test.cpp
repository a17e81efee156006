// Where the step's blocks are cut (core/sim/block_balance.hpp): the faster block's thread gets
// more particles, by half the way to equal times at each cut and within [1/2, 3/2] of an equal
// share; blocks that were not all timed keep their shares; and the list cuts where the shares
// say.
#include "core/sim/block_balance.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "core/sim/simulation.hpp"
#include "core/sim/world.hpp"
#include "test_scenes.hpp"

namespace sievelab {
namespace {

VerletList list_with_blocks(std::vector<std::uint32_t> starts) {
  VerletList list;
  list.block_start = std::move(starts);
  return list;
}

TEST(BlockBalance, TheFasterBlockGetsMoreHalfWayToEqualTimes) {
  VerletList list = list_with_blocks({0, 500, 1000});
  BlockBalance balance;
  balance.pass_c[0].seconds = 1.0;  // 500 particles a second
  balance.pass_c[1].seconds = 2.0;  // 250
  rebalance_blocks(balance, list);
  ASSERT_EQ(list.block_share.size(), 2u);
  // equal times want 2/3 and 1/3; half way from 1/2
  EXPECT_NEAR(list.block_share[0], 0.5 * (0.5 + 2.0 / 3), 1e-12);
  EXPECT_NEAR(list.block_share[1], 0.5 * (0.5 + 1.0 / 3), 1e-12);
  EXPECT_EQ(balance.pass_c[0].seconds, 0);  // the times start again
  EXPECT_EQ(balance.pass_c[1].seconds, 0);
  // the next cut goes on from the shares it has
  const double before = list.block_share[0];
  list.block_start = {0, 600, 1000};
  balance.pass_c[0].seconds = 1.0;  // now 600 and 400 a second: equal times want 0.6
  balance.pass_c[1].seconds = 1.0;
  rebalance_blocks(balance, list);
  EXPECT_NEAR(list.block_share[0], 0.5 * (before + 0.6), 1e-12);
}

TEST(BlockBalance, SharesStayWithinHalfAndOneAndAHalfOfEqual) {
  VerletList list = list_with_blocks({0, 500, 1000});
  BlockBalance balance;
  for (int cut = 0; cut < 20; ++cut) {
    balance.pass_c[0].seconds = 1.0;
    balance.pass_c[1].seconds = 1000.0;
    rebalance_blocks(balance, list);
  }
  EXPECT_NEAR(list.block_share[0], 0.75, 1e-12);
  EXPECT_NEAR(list.block_share[1], 0.25, 1e-12);
}

TEST(BlockBalance, BlocksNotAllTimedKeepTheirShares) {
  VerletList list = list_with_blocks({0, 500, 1000});
  list.block_share = {0.6, 0.4};
  BlockBalance balance;  // nothing timed: one thread, or steps on one thread alone
  rebalance_blocks(balance, list);
  EXPECT_EQ(list.block_share, (std::vector<double>{0.6, 0.4}));
  balance.pass_c[0].seconds = 1.0;  // one block timed only
  rebalance_blocks(balance, list);
  EXPECT_EQ(list.block_share, (std::vector<double>{0.6, 0.4}));
  EXPECT_EQ(balance.pass_c[0].seconds, 0);
  list.block_start = {0, 0, 1000};  // an empty block has no rate
  balance.pass_c[0].seconds = balance.pass_c[1].seconds = 1.0;
  rebalance_blocks(balance, list);
  EXPECT_EQ(list.block_share, (std::vector<double>{0.6, 0.4}));
}

// The list cuts its blocks where block_share says (rounded to whole particles), and equally
// when the shares are not one per block.
TEST(BlockBalance, TheListCutsWhereTheSharesSay) {
  Scene scene = test::empty_scene();
  for (int i = 0; i < 10; ++i) scene.particle.push_back(test::ball(0.02 * i, 0, 0.01, 0, 0, 0, 0.01));
  Simulation sim(scene, SimulationOptions{2, false});
  World& w = sim.world();
  w.pool->set_solo(true);  // the pool alone: its two blocks on one thread, nothing timed
  w.balance = BlockBalance{};  // (the first forces ran on both threads, timed)
  VerletList& list = w.state.neighbours;
  ASSERT_EQ(list.blocks(), 2);
  EXPECT_EQ(list.block_start, (std::vector<std::uint32_t>{0, 5, 10}));
  list.block_share = {0.3, 0.7};
  rebuild_neighbours(w);  // (steps on one thread of the two: nothing timed, the shares stay)
  EXPECT_EQ(list.block_start, (std::vector<std::uint32_t>{0, 3, 10}));
  list.block_share = {0.5, 0.25, 0.25};  // three shares for two blocks: equal
  rebuild_neighbours(w);
  EXPECT_EQ(list.block_start, (std::vector<std::uint32_t>{0, 5, 10}));
}

// A pool of one thread has nothing to split: every particle in the first block, whatever the
// shares say.
TEST(BlockBalance, OneThreadOneBlock) {
  Scene scene = test::empty_scene();
  for (int i = 0; i < 10; ++i) scene.particle.push_back(test::ball(0.02 * i, 0, 0.01, 0, 0, 0, 0.01));
  Simulation sim(scene, SimulationOptions{1, false});
  World& w = sim.world();
  VerletList& list = w.state.neighbours;
  EXPECT_EQ(list.block_start, (std::vector<std::uint32_t>{0, 10, 10}));
  list.block_share = {0.3, 0.7};
  rebuild_neighbours(w);
  EXPECT_EQ(list.block_start, (std::vector<std::uint32_t>{0, 10, 10}));
}

}  // namespace
}  // namespace sievelab
