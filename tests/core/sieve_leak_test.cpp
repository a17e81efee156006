// No particle larger than the aperture ever leaks through a mesh (DESIGN.md, "Checks that hold
// the physics"): a few layers of oversize spheres shaken hard (Gamma = A (2 pi F)^2 / g = 10,
// well past the paper's 2.4-7.8) for 0.5 s, at the paper's soft stiffness (E = 6.68e7 Pa) with
// the presets' dt and at real glass stiffness (E = 6.3e10 Pa) at its own safe dt ("auto").
// Asserted at every step: none counted as leaked, none lost, every centre above the mesh's
// underside.
//
// Sizes: 1.1x the passing diameter (the paper's "plugging" size, Figs. 10-13: the ones that
// wedge deepest into an aperture and are pushed hardest by the bed above) and 1.3x.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sieve_scenes.hpp"

namespace sievelab {
namespace {

constexpr double kGamma = 10.0;
constexpr double kFrequency_hz = 36.0;  // the paper's highest; A = Gamma g / (2 pi F)^2 = 1.92 mm

struct LeakCase {
  MeshKind kind;
  bool glass;  // real glass stiffness at dt auto, else the paper's at 1e-5 s
};

// 40 spheres in a column of 60 mm: three to four layers, heavy enough to press the lowest ones
// into the apertures. Placed on a grid without touching, alternating 1.1x and 1.3x.
Scene shaken_bed(const LeakCase& c) {
  Scene s = test::still_mesh(c.kind);
  s.column.enabled = true;
  s.column.diameter_m = 0.06;
  s.vibration.frequency_hz = kFrequency_hz;
  s.vibration.amplitude_m = kGamma * 9.81 / std::pow(2 * std::numbers::pi * kFrequency_hz, 2);
  if (c.glass) {
    s.material.youngs_modulus_pa = 6.3e10;
    s.wall.youngs_modulus_pa = 6.3e10;
    s.time.dt_auto = true;
  }
  const MeshGeometry g = test::geometry_of(s);
  const double passing = largest_passing_diameter_m(g);
  const double big = 1.3 * passing, spacing = 1.05 * big;
  int n = 0;
  for (int layer = 0; n < 40; ++layer) {
    for (int iy = -1; iy <= 1 && n < 40; ++iy) {
      for (int ix = -1; ix <= 1 && n < 40; ++ix) {
        if (ix * ix + iy * iy > 1 && layer % 2 == 0) continue;  // inner cross on even layers
        const double d = (n % 2 == 0 ? 1.1 : 1.3) * passing;
        s.particle.push_back(test::ball(ix * spacing, iy * spacing, g.top_z_m + 0.5 * big + 1e-4 + layer * spacing,
                                        0, 0, 0, d));
        ++n;
      }
    }
  }
  return s;
}

void expect_no_leak(const LeakCase& c) {
  const Scene s = shaken_bed(c);
  Simulation sim(s, SimulationOptions{1, false});
  const World& w = sim.world();
  const int n = sim.particle_count();
  ASSERT_EQ(n, 40);
  ASSERT_EQ(w.state.small_initial, 0) << "every sphere is larger than the aperture";
  double lowest_clearance = 1e9;  // min over time of (centre - mesh underside)
  double deepest_m = 1e9;         // min over time of (lowest point of a sphere - mesh top)
  while (sim.time_s() < 0.5) {
    sim.step();
    const double bottom = sim.mesh_z_m() + w.model.mesh.bottom_z_m, top = sim.mesh_z_m() + w.model.mesh.top_z_m;
    const Particles& p = w.state.particles;
    for (std::size_t i = 0; i < p.size(); ++i) {
      lowest_clearance = std::min(lowest_clearance, p.z[i] - bottom);
      deepest_m = std::min(deepest_m, p.z[i] - p.radius[i] - top);
    }
    if (w.state.large_leaked != 0) break;
  }
  const std::string what = std::string(to_string(c.kind)) + (c.glass ? " glass E" : " paper E");
  EXPECT_EQ(w.state.large_leaked, 0) << what;
  EXPECT_EQ(sim.particle_count(), n) << what;
  EXPECT_GT(lowest_clearance, 0.0) << what;
  // The spheres really were driven into the apertures (the test would be void if they only
  // bounced on the top): some sphere's lowest point went below the mesh's top surface.
  EXPECT_LT(deepest_m, 0.0) << what;
  std::printf("  %s: dt %.3g s, lowest centre %.3f mm above the underside, lowest point %.3f mm below the top\n",
              what.c_str(), w.model.dt_s, 1e3 * lowest_clearance, -1e3 * deepest_m);
}

TEST(SieveLeak, WovenPaperStiffness) { expect_no_leak({MeshKind::woven, false}); }
TEST(SieveLeak, PlatePaperStiffness) { expect_no_leak({MeshKind::plate, false}); }
TEST(SieveLeak, BeadPaperStiffness) { expect_no_leak({MeshKind::bead, false}); }
TEST(SieveLeak, WovenGlassStiffness) { expect_no_leak({MeshKind::woven, true}); }
TEST(SieveLeak, PlateGlassStiffness) { expect_no_leak({MeshKind::plate, true}); }
TEST(SieveLeak, BeadGlassStiffness) { expect_no_leak({MeshKind::bead, true}); }

}  // namespace
}  // namespace sievelab
