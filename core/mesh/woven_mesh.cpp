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

#include <cmath>
#include <limits>
#include <numbers>

#include "core/mesh/mesh_features.hpp"

namespace sievelab {

namespace {

// Closest point of the plane curve z = A sin(q kappa) to (ck, cz); returns kappa.
//
// f(k) = (k - ck)^2 + (A sin(qk) - cz)^2 is the squared distance (the offset across the wire is
// constant and drops out). Its half-derivative and half-second derivative are
//   g(k)  = (k - ck) + A q cos(qk) (A sin(qk) - cz)
//   g'(k) = 1 + A^2 q^2 cos^2(qk) - A q^2 sin(qk) (A sin(qk) - cz)
//        >= 1 - |dz| |A| q^2,  dz = A sin(qk) - cz,  |dz| <= |A| + |cz|.
// So if (|A| + |cz|) |A| q^2 < 1 then f is strictly convex on the whole line, g is increasing
// and has exactly one root. Every stationary point satisfies |k - ck| = |A q cos dz| <= B with
// B = |A| q (|A| + |cz|), so g(ck - B) <= 0 <= g(ck + B): [ck - B, ck + B] is a safe bracket.
// Newton steps that would leave the (shrinking) bracket are replaced by bisection (the classic
// "rtsafe"), which converges whatever the start. For the woven mesh of the paper the convex
// case covers every centre within |cz| < 1/(p q^2) - p = 9.7 mm of the mid-plane, i.e. every
// sphere up to 15 mm in diameter that can touch a wire at all.
//
// Outside it (large spheres high up) f may have several local minima; they all lie in the same
// bracket, which is then scanned in steps of P/16 (g changes sign at most a few times per
// period P = pi/q) and each sign change from - to + refined by the same safeguarded iteration;
// the lowest f wins.
constexpr double kKappaTolerance_m = 1e-13;
constexpr int kMaxIterations = 60;

struct WaveEval {
  double g, dg, s;
};

inline WaveEval eval_wave(double A, double q, double ck, double cz, double k) {
  const double s = std::sin(q * k);
  const double c = std::cos(q * k);
  const double dz = A * s - cz;
  return {(k - ck) + A * q * c * dz, 1.0 + A * A * q * q * c * c - A * q * q * s * dz, s};
}

// Root of g in [lo, hi] with g(lo) <= 0 <= g(hi), starting from k.
double safeguarded_root(double A, double q, double ck, double cz, double lo, double hi, double k) {
  for (int it = 0; it < kMaxIterations; ++it) {
    const WaveEval e = eval_wave(A, q, ck, cz, k);
    if (e.g < 0) lo = k; else hi = k;
    double next = e.dg > 0 ? k - e.g / e.dg : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const double step = next - k;
    k = next;
    if (std::abs(step) < kKappaTolerance_m || hi - lo < kKappaTolerance_m) break;
  }
  return k;
}

double closest_kappa(double A, double q, double ck, double cz) {
  const double p = std::abs(A);
  const double reach = p + std::abs(cz);
  const double bracket = p * q * reach;
  if (reach * p * q * q < 1.0) return safeguarded_root(A, q, ck, cz, ck - bracket, ck + bracket, ck);

  const double period = std::numbers::pi / q;
  const int steps = static_cast<int>(std::ceil(2.0 * bracket / (period / 16.0))) + 1;
  const double h = 2.0 * bracket / steps;
  double best_k = ck, best_f = std::numeric_limits<double>::infinity();
  double a = ck - bracket;
  double ga = eval_wave(A, q, ck, cz, a).g;
  for (int n = 1; n <= steps; ++n) {
    const double b = ck - bracket + n * h;
    const double gb = eval_wave(A, q, ck, cz, b).g;
    if (ga <= 0 && gb >= 0) {
      const double k = safeguarded_root(A, q, ck, cz, a, b, 0.5 * (a + b));
      const double dz = A * std::sin(q * k) - cz;
      const double f = (k - ck) * (k - ck) + dz * dz;
      if (f < best_f) { best_f = f; best_k = k; }
    }
    a = b;
    ga = gb;
  }
  return best_k;
}

inline double wire_amplitude_m(const MeshGeometry& g, int axis, int index) {
  const double parity = (index & 1) ? -1.0 : 1.0;
  return (axis == 0 ? parity : -parity) * g.wave_amplitude_m;
}

}  // namespace

WovenClosestPoint woven_closest_point(const MeshGeometry& g, int axis, int index, const Vec3& c) {
  const double A = wire_amplitude_m(g, axis, index);
  const double q = g.wave_number_prad;
  const double across = (index + 0.5) * g.pitch_m;
  const double along_c = axis == 0 ? c.x() : c.y();
  const double k = closest_kappa(A, q, along_c, c.z());
  const double z = A * std::sin(q * k);
  WovenClosestPoint out;
  out.point_m = axis == 0 ? Vec3(k, across, z) : Vec3(across, k, z);
  out.distance_m = (c - out.point_m).norm();
  return out;
}

// Sphere on a round wire: Johnson, Contact Mechanics (1985), Sec. 4.2. The principal relative
// radii of a sphere (radius r) on a cylinder (radius rc) are R' = r along the wire and
// R'' = r rc / (r + rc) across it; the equivalent radius is Re = sqrt(R' R''). We use Re as the
// Hertz radius of a circular contact and ignore Johnson's ellipticity correction factors
// (F1, F2 of Fig. 4.4 differ from 1 by a few per cent for R'/R'' < 5, e.g. 4.3 for the paper's
// 7 mm spheres on 2.125 mm wires), and the wire's gentle wave curvature along its length
// (radius >= 1/(p q^2) = 10.8 mm, large against the wire's own 1.06 mm).
double sphere_wire_hertz_radius_m(double r, double wire_radius_m) {
  return std::sqrt(r * (r * wire_radius_m / (r + wire_radius_m)));
}

void woven_contacts(const MeshGeometry& g, const Vec3& c, double r, MeshContactList& list) {
  const double wire_radius = 0.5 * g.wire_m;
  const double reach = r + wire_radius;  // contact when centre-line distance < reach
  // Bounding slab of every wire in z: the centre lines stay within |z| <= p.
  if (std::abs(c.z()) - g.wave_amplitude_m >= reach) return;
  const double reach2 = reach * reach;
  const double hertz = sphere_wire_hertz_radius_m(r, wire_radius);
  const double P = g.pitch_m;
  for (int axis = 0; axis < 2; ++axis) {
    // Wires along `axis` sit at across = (index + 1/2) P; only those whose slab
    // |across - c_across| < reach the sphere overlaps get the Newton work.
    const double c_across = axis == 0 ? c.y() : c.x();
    const int first = static_cast<int>(std::ceil((c_across - reach) / P - 0.5));
    const int last = static_cast<int>(std::floor((c_across + reach) / P - 0.5));
    for (int index = first; index <= last; ++index) {
      const WovenClosestPoint w = woven_closest_point(g, axis, index, c);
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
