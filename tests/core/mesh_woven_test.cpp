// Woven mesh geometry (core/mesh/woven_mesh.cpp): the Newton-Raphson closest point against a
// brute-force search, the wires touching at every crossing and never interpenetrating.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "core/mesh/mesh.hpp"
#include "core/mesh/mesh_features.hpp"
#include "core/mesh/woven_mesh.hpp"

namespace sievelab {
namespace {

MeshGeometry paper_woven() {
  MeshSection m;
  m.kind = MeshKind::woven;  // w = 8.5 mm, d_m = 2.125 mm (Table 1)
  return make_mesh_geometry(m, 0.1);
}

Vec3 wire_point(const MeshGeometry& g, int axis, int index, double kappa) {
  const double across = (index + 0.5) * g.pitch_m;
  const double z = woven_centre_z_m(g, axis, index, kappa);
  return axis == 0 ? Vec3(kappa, across, z) : Vec3(across, kappa, z);
}

// Brute force: the squared distance sampled every 5 um over one pitch either side of the
// query's own coordinate (wider than the bracket p q (p + |z|) <= 3 mm for |z| <= 30 mm), then the best sample
// refined by golden section in its +-1 sample neighbourhood. Returns kappa.
double brute_force_kappa(const MeshGeometry& g, int axis, int index, const Vec3& c) {
  const double along = axis == 0 ? c.x() : c.y();
  const double span = g.pitch_m, h = 5e-6;
  const auto f = [&](double k) { return (wire_point(g, axis, index, k) - c).squaredNorm(); };
  double best = along - span, best_f = f(best);
  for (double k = along - span; k <= along + span; k += h) {
    const double fk = f(k);
    if (fk < best_f) { best_f = fk; best = k; }
  }
  const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
  double lo = best - h, hi = best + h;
  while (hi - lo > 1e-14) {
    const double a = hi - phi * (hi - lo), b = lo + phi * (hi - lo);
    if (f(a) < f(b)) hi = b; else lo = a;
  }
  return 0.5 * (lo + hi);
}

// Tolerance 1e-9 m on the closest point (the brief's); the Newton iteration stops at steps below
// 1e-13 m, and golden section resolves the brute-force minimiser to 1e-14 m in kappa — though
// near a flat minimum f changes by only ~ (1e-9)^2, far above double rounding of f (~1e-22 m^2).
// Query points: random over two pitches in the plane and |z| <= 8 mm (the convex region, where
// the minimiser is unique), plus points just above and below the crests at the crossings and on
// the inflection points at mid-side.
TEST(WovenMesh, NewtonClosestPointMatchesBruteForce) {
  const MeshGeometry g = paper_woven();
  const double P = g.pitch_m, p = g.wave_amplitude_m;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> along(-2 * P, 2 * P), across(-P, P), height(-8e-3, 8e-3);
  std::uniform_real_distribution<double> jitter(-2e-4, 2e-4);
  int checked = 0;
  for (int n = 0; n < 3000; ++n) {
    const int axis = n % 2, index = (n / 2) % 4 - 2;
    const double wire_across = (index + 0.5) * P;
    double k, z;
    if (n % 3 == 0) {  // random
      k = along(rng);
      z = height(rng);
    } else if (n % 3 == 1) {  // near a crest (a crossing), just above or below the centre line
      const int crossing = n % 5 - 2;
      k = (crossing + 0.5) * P + jitter(rng);
      z = (n % 2 ? 1 : -1) * (p + 1e4 * std::abs(jitter(rng)) * 1e-3);  // 0..2 mm beyond p
    } else {  // at mid-side, where the centre line crosses z = 0 with its steepest slope
      k = (n % 7 - 3) * P + jitter(rng);
      z = jitter(rng) * 10;
    }
    const double off = across(rng);
    const Vec3 c = axis == 0 ? Vec3(k, wire_across + off, z) : Vec3(wire_across + off, k, z);
    const WovenClosestPoint w = woven_closest_point(g, axis, index, c);
    const Vec3 ref = wire_point(g, axis, index, brute_force_kappa(g, axis, index, c));
    ASSERT_LT((w.point_m - ref).norm(), 1e-9) << "n=" << n << " c=" << c.transpose();
    ASSERT_NEAR(w.distance_m, (c - ref).norm(), 1e-12);
    ++checked;
  }
  EXPECT_EQ(checked, 3000);
}

// Far above or below the mid-plane (|z| beyond 1/(p q^2) - p = 9.7 mm) the squared distance
// need not be convex and the kernel scans the bracket; there near-ties between two local minima
// make the point ill-defined, so the distance is compared. Tolerance 1e-12 m: at a minimum the
// distance is flat to second order, so a 1e-7 m error in kappa would still be below it.
TEST(WovenMesh, FarPointsFindTheGlobalMinimumDistance) {
  const MeshGeometry g = paper_woven();
  const double P = g.pitch_m;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> along(-2 * P, 2 * P), height(9.5e-3, 30e-3);
  for (int n = 0; n < 600; ++n) {
    const int axis = n % 2, index = n % 3 - 1;
    const double z = (n % 4 < 2 ? 1 : -1) * height(rng);
    const double across = (index + 0.5) * P + 1e-3 * (n % 5);
    const double k = along(rng);
    const Vec3 c = axis == 0 ? Vec3(k, across, z) : Vec3(across, k, z);
    const WovenClosestPoint w = woven_closest_point(g, axis, index, c);
    const Vec3 ref = wire_point(g, axis, index, brute_force_kappa(g, axis, index, c));
    ASSERT_NEAR(w.distance_m, (c - ref).norm(), 1e-12) << "c=" << c.transpose();
    // And the returned point does lie on the centre line.
    const double kk = axis == 0 ? w.point_m.x() : w.point_m.y();
    ASSERT_NEAR(w.point_m.z(), woven_centre_z_m(g, axis, index, kk), 1e-15);
  }
}

// At the crossing of x-wire j and y-wire i the centre lines are exactly d_m apart vertically
// (they touch), and the wire on top alternates from crossing to crossing along either wire.
// Tolerance 1e-12 m: the heights are p sin(q (i + 1/2) P) with sin evaluated at odd multiples
// of pi/2, exact to a few ulps of 1e-3 m.
TEST(WovenMesh, WiresTouchAtEveryCrossingAndAlternate) {
  const MeshGeometry g = paper_woven();
  const double P = g.pitch_m, d = g.wire_m;
  for (int j = -12; j <= 12; ++j) {
    for (int i = -12; i <= 12; ++i) {
      const double x = (i + 0.5) * P, y = (j + 0.5) * P;
      const double zx = woven_centre_z_m(g, 0, j, x), zy = woven_centre_z_m(g, 1, i, y);
      EXPECT_NEAR(std::abs(zx - zy), d, 1e-12) << i << "," << j;
      const double next = woven_centre_z_m(g, 0, j, x + P) - woven_centre_z_m(g, 1, i + 1, y);
      EXPECT_LT((zx - zy) * next, 0) << "over/under must alternate along x-wire " << j;
    }
  }
  EXPECT_NEAR(g.top_z_m, d, 1e-15);  // p + d_m/2 with p = d_m/2
  EXPECT_NEAR(g.bottom_z_m, -d, 1e-15);
}

// The least distance between an x-wire's and a y-wire's centre lines over a whole cell is d_m
// (touching, never interpenetrating): sampled every 5 um along the x-wire over the two
// crossings' neighbourhood, the distance to the y-wire by the (tested) closest point, the best
// sample refined by golden section. Tolerance 1e-9 m (the brief's).
TEST(WovenMesh, CrossingWiresNeverInterpenetrate) {
  const MeshGeometry g = paper_woven();
  const double P = g.pitch_m, d = g.wire_m;
  for (int j = -1; j <= 1; ++j) {
    for (int i = -1; i <= 1; ++i) {
      const double xi = (i + 0.5) * P;
      const auto dist = [&](double x) {
        return woven_closest_point(g, 1, i, wire_point(g, 0, j, x)).distance_m;
      };
      double best = xi - P, best_d = dist(best);
      for (double x = xi - P; x <= xi + P; x += 5e-6) {
        const double dx = dist(x);
        if (dx < best_d) { best_d = dx; best = x; }
      }
      const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
      double lo = best - 5e-6, hi = best + 5e-6;
      while (hi - lo > 1e-13) {
        const double a = hi - phi * (hi - lo), b = lo + phi * (hi - lo);
        if (dist(a) < dist(b)) hi = b; else lo = a;
      }
      const double least = dist(0.5 * (lo + hi));
      EXPECT_GE(least, d - 1e-9) << "wires x" << j << " and y" << i << " interpenetrate";
      EXPECT_LE(least, d + 1e-9) << "wires x" << j << " and y" << i << " do not touch";
      EXPECT_NEAR(0.5 * (lo + hi), xi, 1e-6) << "the closest approach is at the crossing";
    }
  }
}

// A sphere touching one wire from above: one contact keyed by that wire, its overlap r + d_m/2
// minus the centre-line distance, the normal pointing from the wire to the centre, the contact
// point on the wire's surface; and the Johnson equivalent radius sqrt(r * r rc / (r + rc)).
// Tolerance 1e-12 m (all are the same closed-form numbers recombined).
TEST(WovenMesh, ContactWithOneWireFromAbove) {
  const MeshGeometry g = paper_woven();
  const double P = g.pitch_m, rc = 0.5 * g.wire_m, r = 1e-3;
  // Above the crossing of x-wire 0 and y-wire 0, over the crest of whichever is on top.
  const double x = 0.5 * P, y = 0.5 * P;
  const int top_axis = woven_centre_z_m(g, 0, 0, x) > woven_centre_z_m(g, 1, 0, y) ? 0 : 1;
  const Vec3 c(x, y, g.top_z_m + r - 1e-5);
  MeshContact out[kMaxMeshContacts];
  const int n = mesh_contacts(g, c, r, out);
  ASSERT_EQ(n, 1);
  EXPECT_NEAR(out[0].overlap_m, 1e-5, 1e-12);
  EXPECT_NEAR(out[0].normal.z(), 1.0, 1e-12);
  EXPECT_NEAR(out[0].point_m.z(), g.top_z_m, 1e-12);
  EXPECT_NEAR(out[0].hertz_radius_m, std::sqrt(r * (r * rc / (r + rc))), 1e-15);
  // The same wire gives the same feature id wherever along it the sphere touches it.
  MeshContact again[kMaxMeshContacts];
  const int m = mesh_contacts(g, c + Vec3(top_axis == 0 ? 2e-4 : 0, top_axis == 1 ? 2e-4 : 0, 0), r, again);
  ASSERT_EQ(m, 1);
  EXPECT_EQ(again[0].feature, out[0].feature);
}

}  // namespace
}  // namespace sievelab

namespace sievelab {
namespace {

// The bound woven_contacts rules wires out with: sin_estimate within kSinEstimateError of the
// library's sine over the whole range it is used on, at random points and where the range
// reduction changes its multiple of pi (x near (k + 1/2) pi, the series' worst point).
TEST(WovenMesh, SinEstimateStaysWithinItsStatedBound) {
  std::mt19937_64 rng(18);
  std::uniform_real_distribution<double> u(-1e4, 1e4), v(-1e-9, 1e-9);
  double worst = 0;
  for (int trial = 0; trial < 1000000; ++trial) {
    const double x = u(rng);
    worst = std::max(worst, std::abs(sin_estimate(x) - std::sin(x)));
  }
  for (int k = -3183; k <= 3182; ++k) {
    const double x = (k + 0.5) * std::numbers::pi + v(rng);
    worst = std::max(worst, std::abs(sin_estimate(x) - std::sin(x)));
  }
  EXPECT_LT(worst, kSinEstimateError);
  EXPECT_GT(worst, 1e-9);  // the series' truncation, as computed: the check measures something
}

// The early rejection of whole axes (woven_contacts) must never drop a contact: every
// wire whose centre line a sphere reaches, found by woven_closest_point wire by wire, is in
// woven_contacts' list with the same overlap to the bit, and nothing else is, over spheres
// scattered through the mesh's slab and just above it.
TEST(WovenMesh, ContactsAreEveryWireTheSphereReaches) {
  const MeshGeometry g = paper_woven();
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> across(-0.05, 0.05), up(-0.012, 0.012), radius(0.002, 0.0055);
  int with_contacts = 0, mismatches = 0;
  for (int trial = 0; trial < 200000; ++trial) {
    const Vec3 c(across(rng), across(rng), up(rng));
    const double r = radius(rng), reach = r + 0.5 * g.wire_m;
    MeshContact list[kMaxMeshContacts];
    const int listed = mesh_contacts(g, c, r, list);
    int expected = 0;
    for (int axis = 0; axis < 2; ++axis)
      for (int index = -8; index <= 7; ++index) {
        const WovenClosestPoint w = woven_closest_point(g, axis, index, c);
        if (w.distance_m >= reach) continue;
        ++expected;
        bool found = false;
        for (int k = 0; k < listed; ++k)
          found |= list[k].feature == mesh_feature_id(MeshFeatureType::woven_wire, axis, index, 0) &&
                   list[k].overlap_m == reach - w.distance_m;
        mismatches += !found;
      }
    mismatches += listed != expected;
    with_contacts += expected > 0;
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(with_contacts, 20000);  // the scatter reaches the wires often
}

}  // namespace
}  // namespace sievelab
