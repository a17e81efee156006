#include "core/contact/restitution.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace sievelab {
namespace {

// The inversion is a bisection on the monotone e(alpha) of the dimensionless ODE: it must be
// its exact inverse (to the bisection's 1e-9) for every e in (0, 1].
TEST(AlphaOfRestitution, InvertsTheContactOde) {
  for (double e : {0.01, 0.1, 0.3, 0.5, 0.7, 0.9, 0.99}) {
    const double alpha = alpha_of_restitution(e);
    EXPECT_GT(alpha, 0);
    EXPECT_NEAR(restitution_of_alpha(alpha), e, 1e-6) << "e = " << e;
  }
  EXPECT_EQ(alpha_of_restitution(1.0), 0.0);
}

TEST(AlphaOfRestitution, MonotoneAndRefusesOutsideRange) {
  EXPECT_GT(alpha_of_restitution(0.2), alpha_of_restitution(0.8));
  EXPECT_THROW(alpha_of_restitution(0.0), std::domain_error);
  EXPECT_THROW(alpha_of_restitution(1.5), std::domain_error);
}

// Undamped: the ODE's own restitution is 1 to the integrator's accuracy.
TEST(RestitutionOfAlpha, UndampedIsElastic) {
  EXPECT_NEAR(restitution_of_alpha(1e-12), 1.0, 1e-6);
}

}  // namespace
}  // namespace sievelab
