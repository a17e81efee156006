// Pass C's scan of the listed pairs (next_pair_to_evaluate, core/sim/step_kernels.hpp) must stop
// at every pair pair_contact has work for — a contact to evaluate, or an ended contact whose
// spring it forgets — and at no other: a pair it skipped wrongly would keep a stale spring or
// lose a force. Checked over random beds, with touching and stale flags, exact contact
// (distance equal to the radii's sum) and a position that is not a number.
#include "core/sim/step_kernels.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

namespace sievelab::step_detail {
namespace {

struct Bed {
  std::vector<double> x, y, z, zero, radius, xi;
  std::vector<std::uint8_t> touching;
  std::vector<std::uint32_t> partner, offset;
  View view() {
    View v{};
    v.x = x.data(); v.y = y.data(); v.z = z.data();
    v.vx = v.vy = v.vz = v.wx = v.wy = v.wz = zero.data();
    v.radius = radius.data();
    v.xi = xi.data();
    v.touching = touching.data();
    v.partner = partner.data();
    v.offset = offset.data();
    v.cross_begin = offset.data() + 1;  // every listed pair of an owner inside its block
    return v;
  }
};

Bed random_bed(std::mt19937_64& rng, int n) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Bed b;
  b.zero.assign(n, 0.0);
  for (int i = 0; i < n; ++i) {
    b.x.push_back(0.03 * u(rng));
    b.y.push_back(0.03 * u(rng));
    b.z.push_back(0.03 * u(rng));
    b.radius.push_back(u(rng) < 0.5 ? 0.0035 : 0.00525);
  }
  b.offset.push_back(0);
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      if (u(rng) < 0.3) {
        b.partner.push_back(static_cast<std::uint32_t>(j));
        b.touching.push_back(u(rng) < 0.3 ? 1 : 0);
        for (int c = 0; c < 3; ++c) b.xi.push_back(b.touching.back() ? 1e-6 : 0.0);
      }
    }
    b.offset.push_back(static_cast<std::uint32_t>(b.partner.size()));
  }
  return b;
}

// Whether pair_contact does anything for pair k of owner i: evaluates a contact or forgets a
// spring (on a copy of the bed's histories).
bool has_work(Bed& b, std::uint32_t i, std::uint32_t k) {
  const std::vector<double> xi = b.xi;
  const std::vector<std::uint8_t> touching = b.touching;
  const View v = b.view();
  ContactLaw law;
  const PairConstants pc = pair_constants(law, b.radius[i], b.radius[v.partner[k]], 1e-3, 1e-3, 1e-5);
  PairResult out;
  const bool contact = pair_contact(v, law, pc, 1e-5, i, v.partner[k], k, out);
  const bool changed = xi != b.xi || touching != b.touching;
  b.xi = xi;
  b.touching = touching;
  return contact || changed;
}

void expect_scan_stops_where_pair_contact_works(Bed& b) {
  const View v = b.view();
  const std::uint32_t n = static_cast<std::uint32_t>(b.x.size());
  int stops = 0, works = 0;
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t end = v.cross_begin[i];
    std::vector<std::uint32_t> scanned, expected;
    for (std::uint32_t k = next_pair_to_evaluate(v, v.x[i], v.y[i], v.z[i], v.radius[i], v.offset[i], end); k < end;
         k = next_pair_to_evaluate(v, v.x[i], v.y[i], v.z[i], v.radius[i], k + 1, end))
      scanned.push_back(k);
    for (std::uint32_t k = v.offset[i]; k < end; ++k)
      if (has_work(b, i, k)) expected.push_back(k);
    EXPECT_EQ(scanned, expected) << "owner " << i;
    stops += static_cast<int>(scanned.size());
    works += static_cast<int>(expected.size());
  }
  EXPECT_EQ(stops, works);
  // the bed must have both kinds of pair, or the comparison shows nothing
  EXPECT_GT(works, 0);
  EXPECT_LT(works, static_cast<int>(b.partner.size()));
}

TEST(NextPairToEvaluate, StopsAtEveryPairPairContactHasWorkForAndNoOther) {
  std::mt19937_64 rng(20261225);
  for (int bed = 0; bed < 20; ++bed) {
    Bed b = random_bed(rng, 60);
    expect_scan_stops_where_pair_contact_works(b);
  }
}

TEST(NextPairToEvaluate, ExactContactAndNotANumberAsPairContactHasThem) {
  std::mt19937_64 rng(7);
  Bed b = random_bed(rng, 40);
  // owner 0's first partner exactly at the radii's sum (not touching: dist^2 >= rsum^2), its
  // second at a position that is not a number (evaluated by pair_contact, so not skipped)
  ASSERT_GE(b.offset[1], 2u);
  const std::uint32_t j0 = b.partner[0], j1 = b.partner[1];
  b.x[0] = b.y[0] = b.z[0] = 0;
  b.x[j0] = b.radius[0] + b.radius[j0];  // dx = -(r0 + rj) exactly
  b.y[j0] = b.z[j0] = 0;
  b.touching[0] = 0;
  b.x[j1] = std::numeric_limits<double>::quiet_NaN();
  b.touching[1] = 0;
  expect_scan_stops_where_pair_contact_works(b);
  const View v = b.view();
  EXPECT_EQ(next_pair_to_evaluate(v, v.x[0], v.y[0], v.z[0], v.radius[0], 0, b.offset[1]), 1u);
}

}  // namespace
}  // namespace sievelab::step_detail
