// Woven mesh (paper Eqs. 15-16): the closest point of a wire's centre line to a point, the
// kernel of its contacts. Exposed for the tests and the renderer.
#pragma once
#include "core/mesh/mesh.hpp"

namespace sievelab {

struct WovenClosestPoint {
  Vec3 point_m{0, 0, 0};  // on the centre line of the wire, mesh frame
  double distance_m = 0;  // from the query point to point_m
};

// Closest point on the centre line of wire `index` along `axis` (0 = x, 1 = y) to c, by
// safeguarded Newton-Raphson (woven_mesh.cpp explains the bracket and the convexity bound).
WovenClosestPoint woven_closest_point(const MeshGeometry& g, int axis, int index, const Vec3& c);

// sin(x) to within kSinEstimateError for |x| <= 1e4 rad, at a fraction of the library's cost:
// a bound for ruling wires out (woven_contacts), never a value a contact uses.
double sin_estimate(double x);
inline constexpr double kSinEstimateError = 1e-7;

// Effective Hertz radius of a sphere of radius r on a straight round wire of radius wire_radius_m
// (Johnson 1985, Sec. 4.2; see woven_mesh.cpp).
double sphere_wire_hertz_radius_m(double r, double wire_radius_m);

}  // namespace sievelab
