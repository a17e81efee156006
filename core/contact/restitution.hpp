// The damping coefficient that gives a requested coefficient of restitution for the
// Hertz + Tsuji contact of contact_law.hpp.
#pragma once

namespace sievelab {

// Restitution of the dimensionless contact X'' = -X^(3/2) - alpha X^(1/4) X', X(0)=0, X'(0)=1:
// minus the velocity at the moment the (clipped) force returns to zero. Any impact speed, mass,
// radius and modulus reduce to this equation with X = delta/L, T = t v0/L, L = (m* v0^2/K)^(2/5).
double restitution_of_alpha(double alpha);

// Inverse: alpha(e) for e in (0, 1]; alpha(1) = 0. Exact to 1e-9 in e. Throws std::domain_error
// outside (0, 1].
double alpha_of_restitution(double e);

}  // namespace sievelab
