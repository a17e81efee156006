// The step's specialised particle-particle kernel (core/sim/pair_kernel.hpp) must be the
// contact law of core/contact/contact_law.hpp to the last bit: every output of a million random
// contacts is compared bit for bit with hertz_mindlin. The cases cover stick and slip, a normal
// force clipped at zero (fast separation), no history and history out of the tangent plane,
// friction off, and overlaps and speeds over several decades.
#include "core/sim/pair_kernel.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <random>

namespace sievelab {
namespace {

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

TEST(PairKernel, BitForBitTheContactLaw) {
  std::mt19937_64 rng(20261212);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto log_uniform = [&](double lo, double hi) { return lo * std::pow(hi / lo, u(rng)); };
  auto signed_scale = [&](double lo, double hi) { return (u(rng) < 0.5 ? -1 : 1) * log_uniform(lo, hi); };
  int slipping = 0, clipped = 0, fresh = 0, mismatches = 0;
  for (int trial = 0; trial < 1000000; ++trial) {
    ContactLaw law;
    law.e_star_pa = log_uniform(1e6, 1e11);
    law.g_star_pa = law.e_star_pa * (0.3 + 0.2 * u(rng));
    law.alpha = u(rng) < 0.1 ? 0.0 : 1.5 * u(rng);
    law.friction = u(rng) < 0.15 ? 0.0 : u(rng);
    const double dt = u(rng) < 0.5 ? 1e-5 : log_uniform(1e-7, 1e-4);
    const double ri = log_uniform(1e-3, 1e-2), rj = log_uniform(1e-3, 1e-2);
    const double mi = 2550 * 4.18879 * ri * ri * ri, mj = 2550 * 4.18879 * rj * rj * rj;
    const PairConstants pc = pair_constants(law, ri, rj, mi, mj, dt);
    const double overlap = log_uniform(1e-10, 0.2 * std::min(ri, rj));
    // the normal as the step makes it: a centre distance divided by its length
    const Vec3 d(signed_scale(1e-4, 1e-2), signed_scale(1e-4, 1e-2), signed_scale(1e-4, 1e-2));
    const double dist = std::sqrt(d.squaredNorm());
    const Vec3 n = d / dist;
    const double speed = log_uniform(1e-6, 3.0);
    const Vec3 v_rel(speed * (2 * u(rng) - 1), speed * (2 * u(rng) - 1), speed * (2 * u(rng) - 1));
    Vec3 xi(0, 0, 0);
    if (u(rng) < 0.75) {
      const double len = log_uniform(1e-12, 1e-4);
      xi = Vec3(len * (2 * u(rng) - 1), len * (2 * u(rng) - 1), u(rng) < 0.2 ? 0.0 : len * (2 * u(rng) - 1));
    } else {
      ++fresh;
    }
    double xi_kernel[3] = {xi.x(), xi.y(), xi.z()};
    const ContactForce ref = hertz_mindlin(law, overlap, pc.r_eff_m, pc.m_eff_kg, n, v_rel, xi, dt);
    PairForce got;
    const double n_arr[3] = {n.x(), n.y(), n.z()}, v_arr[3] = {v_rel.x(), v_rel.y(), v_rel.z()};
    pair_kernel(law, pc, overlap, n_arr, v_arr, xi_kernel, dt, got);
    bool same = same_bits(ref.dissipated_j, got.dissipated_j) && same_bits(ref.elastic_j, got.elastic_j);
    for (int c = 0; c < 3; ++c)
      same = same && same_bits(ref.force[c], got.force[c]) && same_bits(ref.tangential[c], got.tangential[c]) &&
             same_bits(xi[c], xi_kernel[c]);
    if (!same && ++mismatches <= 3)
      ADD_FAILURE() << "trial " << trial << ": force " << ref.force.transpose() << " vs " << got.force[0] << " "
                    << got.force[1] << " " << got.force[2] << ", dissipated " << ref.dissipated_j << " vs "
                    << got.dissipated_j << ", elastic " << ref.elastic_j << " vs " << got.elastic_j;
    const double fn = ref.force.dot(n) - ref.tangential.dot(n);
    clipped += fn == 0;
    slipping += law.friction > 0 && ref.tangential.norm() >= 0.999999 * law.friction * fn && fn > 0;
  }
  EXPECT_EQ(mismatches, 0);
  // the cases the comparison must have seen
  EXPECT_GT(slipping, 10000);
  EXPECT_GT(clipped, 10000);
  EXPECT_GT(fresh, 100000);
}

}  // namespace
}  // namespace sievelab

namespace sievelab {
namespace {

// The step builds the kernel's inputs and the pair torque with scalar cross products and a
// componentwise normal (core/sim/step.cpp pair_contact); they must be Eigen's to the bit too.
TEST(PairKernel, ScalarCrossAndNormalAreEigens) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int mismatches = 0;
  for (int trial = 0; trial < 200000; ++trial) {
    const Vec3 a(u(rng), 1e-3 * u(rng), 1e3 * u(rng)), d(u(rng), u(rng), 1e-2 * u(rng));
    const double dist = std::sqrt(d.squaredNorm());
    const Vec3 n = d / dist;
    const double n_s[3] = {d.x() / dist, d.y() / dist, d.z() / dist};
    const Vec3 c = a.cross(n);
    const double c_s[3] = {a.y() * n_s[2] - a.z() * n_s[1], a.z() * n_s[0] - a.x() * n_s[2],
                           a.x() * n_s[1] - a.y() * n_s[0]};
    for (int k = 0; k < 3; ++k)
      mismatches += !same_bits(n[k], n_s[k]) || !same_bits(c[k], c_s[k]);
  }
  EXPECT_EQ(mismatches, 0);
}

}  // namespace
}  // namespace sievelab
