// SpacedArray (core/util/spaced_array.hpp): arrays allocated one after another share no page
// and start at different offsets into a page; large ones are plain allocations. (Whether
// the spacing pays is measured by the benchmarks, not here.)
#include "core/util/spaced_array.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <set>

namespace sievelab {
namespace {

std::uintptr_t page_of(const void* p) { return reinterpret_cast<std::uintptr_t>(p) / kPageBytes; }

TEST(SpacedArray, ArraysShareNoPageAndAreStaggered) {
  std::vector<SpacedArray<double>> arrays;
  arrays.reserve(24);
  for (int k = 0; k < 24; ++k) arrays.emplace_back(844, 1.0 * k);  // one particle array of the default bed each
  std::set<std::uintptr_t> offsets;
  for (int k = 0; k < 24; ++k) {
    const SpacedArray<double>& a = arrays[k];
    EXPECT_EQ(a.front(), 1.0 * k);
    EXPECT_EQ(a.back(), 1.0 * k);
    offsets.insert(reinterpret_cast<std::uintptr_t>(a.data()) % kPageBytes);
    for (int m = 0; m < 24; ++m) {
      if (m == k) continue;
      const SpacedArray<double>& b = arrays[m];
      // no page of a's data is a page of b's, nor the page right after either one's end
      const std::uintptr_t a0 = page_of(a.data()), a1 = page_of(a.data() + a.size() - 1) + 1;
      const std::uintptr_t b0 = page_of(b.data()), b1 = page_of(b.data() + b.size() - 1) + 1;
      EXPECT_TRUE(a1 < b0 || b1 < a0) << "arrays " << k << " and " << m;
    }
  }
  EXPECT_GE(offsets.size(), 20u) << "starts are staggered within their pages";
}

TEST(SpacedArray, GrowsShrinksAndSwapsLikeAVector) {
  SpacedArray<std::uint32_t> a;
  for (std::uint32_t k = 0; k < 100000; ++k) a.push_back(k);  // through the large, plain blocks
  a.resize(10);
  a.shrink_to_fit();
  SpacedArray<std::uint32_t> b(3, 7);
  a.swap(b);
  ASSERT_EQ(a.size(), 3u);
  ASSERT_EQ(b.size(), 10u);
  EXPECT_EQ(a[2], 7u);
  EXPECT_EQ(b[9], 9u);
}

}  // namespace
}  // namespace sievelab
