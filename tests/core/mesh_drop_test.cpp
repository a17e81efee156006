// The sieve as a sieve, dynamically (DESIGN.md, "Checks that hold the physics"): a sphere
// smaller than the passing size dropped over an aperture falls through every mesh kind; one
// larger is caught and never leaks, soft or stiff, even dropped off-centre so that it slides
// into the aperture over wires, rims and beads. Only the mesh contacts are exercised: a point
// mass under gravity with a Hertz spring, F = 4/3 E* sqrt(R*) delta^(3/2) along each contact
// normal, and a dashpot on the normal speed (frictionless, no rotation), integrated by
// semi-implicit Euler with dt far below the Hertz contact time.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/mesh/mesh.hpp"

namespace sievelab {
namespace {

struct DropResult {
  double lowest_top_m;  // lowest height the sphere's top reached
  Vec3 final_m;         // where it ended
};

DropResult drop(const MeshGeometry& g, double diameter_m, const Vec3& start_m, double e_star_pa,
                double dt_s, double duration_s) {
  const double r = 0.5 * diameter_m;
  const double mass = 2550.0 * std::numbers::pi / 6.0 * diameter_m * diameter_m * diameter_m;
  Vec3 x = start_m, v(0, 0, -0.3);
  MeshContact c[kMaxMeshContacts];
  double lowest = x.z() + r;
  const int steps = static_cast<int>(duration_s / dt_s);
  for (int s = 0; s < steps; ++s) {
    Vec3 f(0, 0, -9.81 * mass);
    const int n = mesh_contacts(g, x, r, c);
    for (int k = 0; k < n; ++k) {
      const double stiffness = 4.0 / 3.0 * e_star_pa * std::sqrt(c[k].hertz_radius_m * c[k].overlap_m);
      // Dashpot of roughly critical damping for this contact's tangent stiffness 1.5 k_h.
      const double damping = 2.0 * std::sqrt(1.5 * stiffness * mass);
      const double vn = v.dot(c[k].normal);
      f += (stiffness * c[k].overlap_m - damping * vn) * c[k].normal;
    }
    v += dt_s / mass * f;
    x += dt_s * v;
    lowest = std::min(lowest, x.z() + r);
    if (x.z() + r < g.bottom_z_m - 0.01) break;  // well through
  }
  return {lowest, x};
}

MeshGeometry geometry(MeshKind kind) {
  MeshSection m;
  m.kind = kind;
  if (kind == MeshKind::bead) m.aperture_m = 9.6e-3;
  return make_mesh_geometry(m, 0.1);
}

// Off-centre start over aperture (1, -1): lands on the rim / a wire / a bead, then slides in.
Vec3 start_over(const MeshGeometry& g, double r) {
  return Vec3((1 + 0.3) * g.pitch_m, (-1 + 0.2) * g.pitch_m, g.top_z_m + r + 2e-3);
}

// E* of the paper's glass on the mesh (E = 6.68e7 Pa, nu = 0.3) and a 1000x stiffer one.
// dt = 1e-6 s and 2e-8 s: below a fiftieth of the Hertz contact time (~1e-4 s and ~7e-6 s
// for these masses at impact speeds below 0.5 m/s).
constexpr double kSoft = 6.68e7 / (2 * (1 - 0.09)), kStiff = 1000 * kSoft;

TEST(MeshDrop, OversizeSphereIsCaughtAndNeverLeaks) {
  for (MeshKind kind : {MeshKind::woven, MeshKind::plate, MeshKind::bead}) {
    const MeshGeometry g = geometry(kind);
    const double D = 1.1 * largest_passing_diameter_m(g);
    for (const auto& [e_star, dt] : {std::pair{kSoft, 1e-6}, std::pair{kStiff, 2e-8}}) {
      const DropResult res = drop(g, D, start_over(g, 0.5 * D), e_star, dt, e_star == kSoft ? 0.3 : 0.03);
      // Caught: its top never went below the mesh's underside, and it sits over its aperture.
      EXPECT_GT(res.lowest_top_m, g.bottom_z_m) << to_string(kind) << " E*=" << e_star;
      EXPECT_GT(res.final_m.z(), g.bottom_z_m) << to_string(kind);
      const ApertureIndex a = aperture_of(g, res.final_m.x(), res.final_m.y());
      EXPECT_EQ(a.i, 1) << to_string(kind);
      EXPECT_EQ(a.j, -1) << to_string(kind);
    }
  }
}

TEST(MeshDrop, SmallSphereFallsThrough) {
  for (MeshKind kind : {MeshKind::woven, MeshKind::plate, MeshKind::bead}) {
    const MeshGeometry g = geometry(kind);
    const double D = 0.9 * largest_passing_diameter_m(g);
    // Over the aperture centre it passes without touching; off-centre it may bounce off the rim
    // first, so it gets longer, and must still end up below the mesh.
    const DropResult centred = drop(g, D, Vec3(g.pitch_m, -g.pitch_m, g.top_z_m + 0.5 * D + 2e-3), kSoft, 1e-6, 0.3);
    EXPECT_LT(centred.lowest_top_m, g.bottom_z_m) << to_string(kind);
    const DropResult off = drop(g, D, start_over(g, 0.5 * D), kSoft, 1e-6, 0.5);
    EXPECT_LT(off.lowest_top_m, g.bottom_z_m) << to_string(kind);
  }
}

}  // namespace
}  // namespace sievelab
