#include "core/contact/contact_law.hpp"

namespace sievelab {

double effective_youngs_modulus(double e1, double nu1, double e2, double nu2, bool rigid2) {
  double inv = (1 - nu1 * nu1) / e1;
  if (!rigid2) inv += (1 - nu2 * nu2) / e2;
  return 1.0 / inv;
}

double effective_shear_modulus(double e1, double nu1, double e2, double nu2, bool rigid2) {
  // Mindlin: 1/G* = 2(2-nu1)(1+nu1)/E1 + 2(2-nu2)(1+nu2)/E2 = (2-nu1)/G1 + (2-nu2)/G2
  double inv = 2 * (2 - nu1) * (1 + nu1) / e1;
  if (!rigid2) inv += 2 * (2 - nu2) * (1 + nu2) / e2;
  return 1.0 / inv;
}

}  // namespace sievelab
