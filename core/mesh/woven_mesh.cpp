// Woven mesh: round wires of diameter d_m whose centre lines follow the paper's Eqs. 15-16.
//
// Geometry (mesh frame, aperture (0, 0) centred on the axis, pitch P = w + d_m):
//   x-wire j (runs along x) at y = (j + 1/2) P:  z =  p (-1)^j sin(q x)
//   y-wire i (runs along y) at x = (i + 1/2) P:  z = -p (-1)^i sin(q y)
// with p = d_m/2 and q = pi/P. At the crossing of x-wire j and y-wire i, q x = pi (i + 1/2), so
// sin(q x) = (-1)^i and likewise sin(q y) = (-1)^j: the x-wire is at p (-1)^(i+j), the y-wire at
// -p (-1)^(i+j), 2p = d_m apart — they touch — and the over/under order flips from one crossing
// to the next along every wire (neighbouring wires in antiphase). The paper writes one direction
// as p sin(q kappa) and the other as p cos(q kappa): the same family of curves with the origin
// half a pitch away (on a wire midway between two crossings); with our origin at an aperture
// centre both come out as sines. The surface spans z in [-(p + d_m/2), p + d_m/2] = [-d_m, d_m].
//
// Contact: the sphere touches a wire when the distance from its centre to the wire's centre
// line is below r + d_m/2 (a tube of radius d_m/2 about the centre line; the tube is regular
// because its radius d_m/2 is below the centre line's least radius of curvature 1/(p q^2)).
// The closest point is found by Newton-Raphson as in the paper (after Eq. 16), safeguarded.
#include "core/mesh/woven_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/mesh/mesh_features.hpp"
#include "core/util/cpu_clones.hpp"

namespace sievelab {

namespace {

// Closest point of the plane curve z = A sin(q kappa) to (ck, cz).
//
// f(k) = (k - ck)^2 + (A sin(qk) - cz)^2 is the squared distance (the offset across the wire is
// constant and drops out). With s = sin(qk), c = cos(qk), dz = A s - cz, its derivatives are
//   g   = f'/2  = (k - ck) + A q c dz
//   g'  = f''/2 = 1 + A^2 q^2 c^2 - A q^2 s dz   >= 1 - |dz| |A| q^2,  |dz| <= |A| + |cz|
//   g''         = -3 A^2 q^3 s c - A q^3 c dz.
// So if (|A| + |cz|) |A| q^2 < 1 then f is strictly convex on the whole line, g is increasing
// and has exactly one root. Every stationary point satisfies |k - ck| = |A q c dz| <= B with
// B = |A| q (|A| + |cz|), so g(ck - B) <= 0 <= g(ck + B): [ck - B, ck + B] is a safe bracket.
// The iteration starts at ck, takes Halley steps (Newton's method with the curvature term, cubic
// convergence: about 2.5 evaluations per wire from a start up to 3 mm away) and replaces any
// step that would leave the shrinking bracket, or any point where g' <= 0, by bisection, so it
// converges whatever the start. It stops once a step is below 1e-6 m: with cubic convergence the
// iterate it returns is then within ~ (g''/g')^2 step^3 ~ 1e-14 m of the root (4e-14 m at most
// over 1e5 random centres in |z| < 8 mm; the test holds it to 1e-9 m). For the woven mesh
// of the paper the convex case covers every centre within |cz| < 1/(p q^2) - p = 9.7 mm of the
// mid-plane, i.e. every sphere up to 15 mm in diameter that can touch a wire at all.
//
// Outside it (large spheres high up) f may have several local minima; they all lie in the same
// bracket, which is then scanned in steps of P/16 (g changes sign at most a few times per
// period P = pi/q) and each sign change from - to + refined by the same safeguarded iteration;
// the lowest f wins.
constexpr double kStepTolerance_m = 1e-6;
constexpr int kMaxIterations = 60;

struct Wave {
  double A, q, ck, cz;
};

// sin and cos of q k_new from those of q k (in s, c), dk = k_new - k: a rotation by t = q dk,
// by Taylor series while |t| < 0.1 (truncation error below t^11/11! = 3e-19), else by the
// library. Most iterates after the first are a small step from the last, so this saves most of
// the trigonometry of the iteration.
inline void advance_phase(const Wave& w, double k_new, double dk, double& s, double& c) {
  const double t = w.q * dk;
  if (std::abs(t) < 0.1) {
    const double t2 = t * t;
    const double st = t * (1 - t2 / 6 * (1 - t2 / 20 * (1 - t2 / 42 * (1 - t2 / 72))));
    const double ct = 1 - t2 / 2 * (1 - t2 / 12 * (1 - t2 / 30 * (1 - t2 / 56 * (1 - t2 / 90))));
    const double s_new = s * ct + c * st;
    c = c * ct - s * st;
    s = s_new;
  } else {
    s = std::sin(w.q * k_new);
    c = std::cos(w.q * k_new);
  }
}

struct Root {
  double k, sin_qk;
};

// Root of g in [lo, hi] with g(lo) <= 0 <= g(hi), starting from k where sin(qk) = s, cos(qk) = c.
Root safeguarded_root(const Wave& w, double lo, double hi, double k, double s, double c) {
  const double Aq = w.A * w.q, Aq2 = Aq * w.q, Aq3 = Aq2 * w.q;
  for (int it = 0; it < kMaxIterations; ++it) {
    const double dz = w.A * s - w.cz;
    const double g = (k - w.ck) + Aq * c * dz;
    const double dg = 1.0 + Aq * Aq * c * c - Aq2 * s * dz;
    if (g < 0) lo = k; else hi = k;
    double next = 0.5 * (lo + hi);
    if (dg > 0) {
      const double ddg = -3.0 * Aq * Aq2 * s * c - Aq3 * c * dz;
      const double denominator = 2.0 * dg * dg - g * ddg;
      const double step = denominator > 0 ? 2.0 * g * dg / denominator : g / dg;
      if (std::abs(step) < kStepTolerance_m) {
        advance_phase(w, k - step, -step, s, c);
        return {k - step, s};
      }
      if (k - step > lo && k - step < hi) next = k - step;
    }
    if (hi - lo < kStepTolerance_m) return {next, std::sin(w.q * next)};
    advance_phase(w, next, next - k, s, c);
    k = next;
  }
  return {k, s};
}

// s0, c0: sin and cos of q ck (shared by all wires along one axis).
Root closest_kappa(const Wave& w, double s0, double c0) {
  const double p = std::abs(w.A);
  const double reach = p + std::abs(w.cz);
  const double bracket = p * w.q * reach;
  if (reach * p * w.q * w.q < 1.0) return safeguarded_root(w, w.ck - bracket, w.ck + bracket, w.ck, s0, c0);

  const auto g_at = [&](double k) {
    return (k - w.ck) + w.A * w.q * std::cos(w.q * k) * (w.A * std::sin(w.q * k) - w.cz);
  };
  const double period = std::numbers::pi / w.q;
  const int steps = static_cast<int>(std::ceil(2.0 * bracket / (period / 16.0))) + 1;
  const double h = 2.0 * bracket / steps;
  Root best{w.ck, s0};
  double best_f = std::numeric_limits<double>::infinity();
  double a = w.ck - bracket;
  double ga = g_at(a);
  for (int n = 1; n <= steps; ++n) {
    const double b = w.ck - bracket + n * h;
    const double gb = g_at(b);
    if (ga <= 0 && gb >= 0) {
      const double m = 0.5 * (a + b);
      const Root root = safeguarded_root(w, a, b, m, std::sin(w.q * m), std::cos(w.q * m));
      const double dz = w.A * root.sin_qk - w.cz;
      const double f = (root.k - w.ck) * (root.k - w.ck) + dz * dz;
      if (f < best_f) { best_f = f; best = root; }
    }
    a = b;
    ga = gb;
  }
  return best;
}

inline double wire_amplitude_m(const MeshGeometry& g, int axis, int index) {
  const double parity = (index & 1) ? -1.0 : 1.0;
  return (axis == 0 ? parity : -parity) * g.wave_amplitude_m;
}

// Whether some wire of [first, last] along `axis` may pass woven_contacts' cheap test, judged
// with s_est, an estimate of sin(q ck) within kSinEstimateError (see there).
inline bool any_wire_within(const MeshGeometry& g, int axis, int first, int last, double c_across, double cz,
                            double s_est, double reach2, double inv_1_plus_slope2) {
  const double slack_m = kSinEstimateError * g.wave_amplitude_m;
  const double bound2 = reach2 * (1 + 1e-9);
  for (int index = first; index <= last; ++index) {
    const double dy = c_across - (index + 0.5) * g.pitch_m;
    const double dz = std::max(0.0, std::abs(wire_amplitude_m(g, axis, index) * s_est - cz) - slack_m);
    if (dy * dy + dz * dz * inv_1_plus_slope2 < bound2) return true;
  }
  return false;
}

// Closest point of wire (axis, index) to c, given sin and cos of q * (c's coordinate along it).
WovenClosestPoint closest_on_wire(const MeshGeometry& g, int axis, int index, const Vec3& c,
                                  double s0, double c0) {
  const Wave w{wire_amplitude_m(g, axis, index), g.wave_number_prad, axis == 0 ? c.x() : c.y(), c.z()};
  const Root root = closest_kappa(w, s0, c0);
  const double k = root.k, z = w.A * root.sin_qk;
  const double across = (index + 0.5) * g.pitch_m;
  WovenClosestPoint out;
  out.point_m = axis == 0 ? Vec3(k, across, z) : Vec3(across, k, z);
  out.distance_m = (c - out.point_m).norm();
  return out;
}

}  // namespace

// x = k pi + t with |t| <= pi/2 (k the nearest integer to x/pi; for |x| <= 1e4 the rounding
// of k pi is below 1e-12), sin x = (-1)^k sin t, and sin t by its Taylor series to t^11, whose
// remainder is below (pi/2)^13 / 13! = 5.7e-8 (tests/core/mesh_woven_test.cpp checks the
// bound against the library's sine).
double sin_estimate(double x) {
  const double k = std::floor(x * std::numbers::inv_pi + 0.5);
  const double t = x - k * std::numbers::pi, t2 = t * t;
  const double s = t * (1 - t2 / 6 * (1 - t2 / 20 * (1 - t2 / 42 * (1 - t2 / 72 * (1 - t2 / 110)))));
  return (static_cast<long long>(k) & 1) ? -s : s;
}

WovenClosestPoint woven_closest_point(const MeshGeometry& g, int axis, int index, const Vec3& c) {
  const double along = g.wave_number_prad * (axis == 0 ? c.x() : c.y());
  return closest_on_wire(g, axis, index, c, std::sin(along), std::cos(along));
}

// Sphere on a round wire: Johnson, Contact Mechanics (1985), Sec. 4.2. The principal relative
// radii of a sphere (radius r) on a cylinder (radius rc) are R' = r along the wire and
// R'' = r rc / (r + rc) across it; the equivalent radius is Re = sqrt(R' R''). We use Re as the
// Hertz radius of a circular contact and ignore Johnson's correction factors for the contact's
// ellipticity (near one for the moderately elongated contacts here, R'/R'' = 1 + r/rc = 4.3 for
// the paper's 7 mm spheres on 2.125 mm wires, 5.9 for the 10.5 mm ones), and the wire's gentle
// wave curvature along its length (radius >= 1/(p q^2) = 10.8 mm, against the wire's own 1.06 mm).
double sphere_wire_hertz_radius_m(double r, double wire_radius_m) {
  return std::sqrt(r * (r * wire_radius_m / (r + wire_radius_m)));
}

SIEVELAB_FLATTEN SIEVELAB_CPU_CLONES void woven_contacts(const MeshGeometry& g, const Vec3& c, double r, MeshContactList& list) {
  const double wire_radius = 0.5 * g.wire_m;
  const double reach = r + wire_radius;  // contact when centre-line distance < reach
  // Bounding slab of every wire in z: the centre lines stay within |z| <= p.
  if (std::abs(c.z()) - g.wave_amplitude_m >= reach) return;
  const double reach2 = reach * reach;
  const double hertz = sphere_wire_hertz_radius_m(r, wire_radius);
  const double P = g.pitch_m;
  const double slope = g.wave_amplitude_m * g.wave_number_prad;  // steepest centre-line slope p q
  const double inv_1_plus_slope2 = 1.0 / (1.0 + slope * slope);
  for (int axis = 0; axis < 2; ++axis) {
    // Wires along `axis` sit at across = (index + 1/2) P; only those whose slab
    // |across - c_across| < reach the sphere overlaps are looked at.
    const double c_across = axis == 0 ? c.y() : c.x();
    const int first = static_cast<int>(std::ceil((c_across - reach) / P - 0.5));
    const int last = static_cast<int>(std::floor((c_across + reach) / P - 0.5));
    if (first > last) continue;
    const double q_along = g.wave_number_prad * (axis == 0 ? c.x() : c.y());
    // Cheap rejection before the Newton work: the centre line's height changes by at most
    // p q |dk| over a distance dk along it, so the squared distance is at least
    //   dy^2 + (z(ck) - cz)^2 / (1 + p^2 q^2)      (minimise t^2 + (D - p q t)^2 over t).
    // Nine wires in ten fail it, so it is first made with sin_estimate, |z(ck) - cz| taken
    // kSinEstimateError p smaller and the bound 1e-9 wider than the rounding of either: an axis
    // whose wires all fail it then would fail the exact test too, and skips the library's
    // sine and cosine (in the default scene most of those a step computes); the others go on as
    // before. (Beyond |q ck| = 1e4 the estimate's bound is not shown: the library decides.)
    if (std::abs(q_along) <= 1e4 &&
        !any_wire_within(g, axis, first, last, c_across, c.z(), sin_estimate(q_along), reach2, inv_1_plus_slope2))
      continue;
    const double s0 = std::sin(q_along), c0 = std::cos(q_along);  // shared by these wires
    for (int index = first; index <= last; ++index) {
      const double dy = c_across - (index + 0.5) * P;
      const double dz0 = wire_amplitude_m(g, axis, index) * s0 - c.z();
      if (dy * dy + dz0 * dz0 * inv_1_plus_slope2 >= reach2) continue;
      const WovenClosestPoint w = closest_on_wire(g, axis, index, c, s0, c0);
      if (w.distance_m * w.distance_m >= reach2) continue;
      MeshContact k;
      k.feature = mesh_feature_id(MeshFeatureType::woven_wire, axis, index, 0);
      k.normal = w.distance_m > 0 ? Vec3((c - w.point_m) / w.distance_m) : Vec3(0, 0, 1);
      k.overlap_m = reach - w.distance_m;
      k.point_m = w.point_m + wire_radius * k.normal;
      k.hertz_radius_m = hertz;
      list.add(k);
    }
  }
}

}  // namespace sievelab
