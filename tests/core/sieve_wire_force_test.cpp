// The force a mesh feature puts on a sphere, through the simulation's force stage, against the
// analytic contact the meshes use (core/mesh/woven_mesh.cpp, bead_mesh.cpp,
// plate_mesh.cpp):
//   wire:  sphere on a round cylinder, Johnson (1985) Sec. 4.2: principal relative radii
//          R' = r (along the wire) and R'' = r rc / (r + rc) (across it), equivalent radius
//          Re = sqrt(R' R''), used as the radius of a circular Hertz contact;
//   bead:  sphere on sphere, R* = r rb / (r + rb);
//   plate: sphere on the flat top face, R* = r.
// Hertz: F = K delta^(3/2), K = 4/3 E* sqrt(R*), 1/E* = (1 - nu_p^2)/E_p + (1 - nu_w^2)/E_w
// (Johnson eq. 4.23). A sphere at rest (no dashpot, no tangential spring), gravity off, pressed
// at a chosen overlap delta: the force of one evaluation must equal K delta^(3/2) along the
// contact normal to 1e-9 relative (the only error is rounding, ~1e-15).
#include <gtest/gtest.h>

#include <cmath>

#include "core/mesh/woven_mesh.hpp"
#include "sieve_scenes.hpp"

namespace sievelab {
namespace {

constexpr double kOverlap_m = 2e-5;  // the order of the overlaps in a shaken bed at E = 6.68e7 Pa

double e_star(const Scene& s) {
  const MaterialSection& m = s.material;
  const WallSection& w = s.wall;
  return 1.0 / ((1 - m.poisson_ratio * m.poisson_ratio) / m.youngs_modulus_pa +
                (1 - w.poisson_ratio * w.poisson_ratio) / w.youngs_modulus_pa);
}

Scene mesh_only(MeshKind kind) {
  Scene s = test::still_mesh(kind);  // no column, no vibration
  s.gravity.g_mps2 = 0;
  // E_w differs from E_p so that a mix-up of the two moduli shows
  s.wall.youngs_modulus_pa = 2.0e8;
  s.wall.poisson_ratio = 0.25;
  return s;
}

// The force of the step's force stage on a single sphere of diameter d centred at c.
Vec3 force_on(const Scene& base, const Vec3& c, double d) {
  Scene s = base;
  s.particle.push_back(test::ball(c.x(), c.y(), c.z(), 0, 0, 0, d));
  Simulation sim(s, SimulationOptions{1, false});
  World& w = sim.world();
  Guard guard;
  compute_forces(w, guard);
  const Particles& p = w.state.particles;
  return Vec3(p.fx[0], p.fy[0], p.fz[0]);
}

void expect_hertz(const Vec3& f, const Vec3& normal, double r_star, const Scene& s, const std::string& what) {
  const double k = 4.0 / 3.0 * e_star(s) * std::sqrt(r_star);
  const Vec3 expected = k * std::pow(kOverlap_m, 1.5) * normal;
  EXPECT_LT((f - expected).norm() / expected.norm(), 1e-9)
      << what << ": force " << f.transpose() << " N, expected " << expected.transpose() << " N";
}

// Exactly one mesh contact at c: the test would be about something else otherwise.
void expect_single_contact(const Scene& s, const Vec3& c, double r) {
  const MeshGeometry g = test::geometry_of(s);
  MeshContact mc[kMaxMeshContacts];
  ASSERT_EQ(mesh_contacts(g, c, r, mc), 1);
}

// Woven, x-wire 0 (y = P/2, z = p sin(q x)). Three presses: on its crest (the crossing at x = P/2,
// normal +z), on its flank at mid-side (x = 0, where the centre line climbs at slope p q) along
// the normal of the centre line in the x-z plane, and sideways from the aperture (normal -y);
// the paper's 10.5 mm sphere on the crest only (elsewhere it reaches a second wire).
TEST(SieveWireForce, SphereOnWovenWireIsJohnsonHertz) {
  const Scene s = mesh_only(MeshKind::woven);
  const MeshGeometry g = test::geometry_of(s);
  const double rc = 0.5 * g.wire_m, p = g.wave_amplitude_m, q = g.wave_number_prad;
  for (double d : {7.0e-3, 10.5e-3}) {
    const double r = 0.5 * d;
    const double r_e = std::sqrt(r * (r * rc / (r + rc)));  // Johnson Sec. 4.2, independently
    ASSERT_NEAR(sphere_wire_hertz_radius_m(r, rc), r_e, 1e-15);
    const double reach = r + rc - kOverlap_m;  // centre to the wire's centre line
    struct Press {
      const char* name;
      Vec3 foot;    // point of the centre line
      Vec3 normal;  // unit, perpendicular to the centre line there
    };
    const double slope = p * q, len = std::sqrt(1 + slope * slope);
    const Press presses[] = {
        {"crest", Vec3(0.5 * g.pitch_m, 0.5 * g.pitch_m, p), Vec3(0, 0, 1)},
        {"flank", Vec3(0, 0.5 * g.pitch_m, 0), Vec3(-slope / len, 0, 1 / len)},
        {"side", Vec3(0, 0.5 * g.pitch_m, 0), Vec3(0, -1, 0)},
    };
    for (const Press& press : presses) {
      // a 10.5 mm sphere (> w) pressed on the flank or the side also touches the next wire
      if (d > g.aperture_m && std::string(press.name) != "crest") continue;
      const Vec3 c = press.foot + reach * press.normal;
      // the mesh reports this contact, at this overlap, with this radius
      MeshContact mc[kMaxMeshContacts];
      ASSERT_EQ(mesh_contacts(g, c, r, mc), 1) << press.name << " d=" << d;
      EXPECT_NEAR(mc[0].overlap_m, kOverlap_m, 1e-15) << press.name;
      EXPECT_LT((mc[0].normal - press.normal).norm(), 1e-12) << press.name;
      expect_hertz(force_on(s, c, d), press.normal, r_e, s, std::string("woven ") + press.name);
    }
  }
}

// Bead: straight above the node bead at (P/2, P/2, 0), and at 45 degrees off a side bead.
TEST(SieveWireForce, SphereOnBeadIsSphereSphereHertz) {
  const Scene s = mesh_only(MeshKind::bead);
  const MeshGeometry g = test::geometry_of(s);
  const double rb = 0.5 * g.bead_diameter_m, r = 3.5e-3;
  const double reach = r + rb - kOverlap_m;
  const Vec3 node(0.5 * g.pitch_m, 0.5 * g.pitch_m, 0);
  const Vec3 side(0.5 * g.pitch_m + g.bead_spacing_m, 0.5 * g.pitch_m, 0);  // bead 1 of x-chain 0
  const Vec3 up(0, 0, 1), tilted = Vec3(0, -1, 1).normalized();
  for (const auto& [bead, n] : {std::pair{node, up}, std::pair{side, tilted}}) {
    const Vec3 c = bead + reach * n;
    expect_single_contact(s, c, r);
    expect_hertz(force_on(s, c, 2 * r), n, r * rb / (r + rb), s, "bead");
  }
}

// Plate: on the flat top face over a bar.
TEST(SieveWireForce, SphereOnPlateFaceIsSpherePlaneHertz) {
  const Scene s = mesh_only(MeshKind::plate);
  const MeshGeometry g = test::geometry_of(s);
  const double r = 5.25e-3;
  const Vec3 c(0.5 * g.pitch_m, 0, g.top_z_m + r - kOverlap_m);
  expect_single_contact(s, c, r);
  expect_hertz(force_on(s, c, 2 * r), Vec3(0, 0, 1), r, s, "plate top");
}

}  // namespace
}  // namespace sievelab
