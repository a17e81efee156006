#include "core/sim/particles.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace sievelab {
namespace {

// reorder keeps and permutes every array, the wall history (permuted in place) included, and
// drops the particles left out of the order.
TEST(Particles, ReorderCarriesTheWallHistoryWithTheParticle) {
  for (std::size_t n : {1u, 2u, 7u, 100u}) {
    Particles p;
    p.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      p.id[i] = static_cast<std::uint32_t>(i);
      p.x[i] = static_cast<double>(i);
      p.wall_live[i] = static_cast<std::uint8_t>(i % kWallSlots);
      for (int s = 0; s < kWallSlots; ++s) {
        WallHistory& h = p.wall[i * kWallSlots + s];
        h.key = 1000 * i + s;
        h.xi[0] = static_cast<double>(i) + 0.125 * s;
      }
    }
    // a scramble that drops every third particle
    std::vector<std::uint32_t> order;
    for (std::size_t k = 0; k < n; ++k) {
      const std::uint32_t i = static_cast<std::uint32_t>((k * 37 + 5) % n);
      bool seen = false;
      for (std::uint32_t o : order) seen |= o == i;
      if (!seen && (n < 3 || i % 3 != 1)) order.push_back(i);
    }
    for (int round = 0; round < 2; ++round) {  // twice: the work space is reused
      Particles q = p;
      q.reorder(order);
      ASSERT_EQ(q.size(), order.size());
      ASSERT_EQ(q.wall.size(), order.size() * kWallSlots);
      for (std::size_t k = 0; k < order.size(); ++k) {
        const std::size_t i = order[k];
        EXPECT_EQ(q.id[k], i);
        EXPECT_EQ(q.x[k], static_cast<double>(i));
        EXPECT_EQ(q.wall_live[k], i % kWallSlots);
        for (int s = 0; s < kWallSlots; ++s) {
          EXPECT_EQ(q.wall[k * kWallSlots + s].key, 1000 * i + s) << "n " << n << " k " << k << " s " << s;
          EXPECT_EQ(q.wall[k * kWallSlots + s].xi[0], static_cast<double>(i) + 0.125 * s);
        }
      }
    }
  }
}

}  // namespace
}  // namespace sievelab
