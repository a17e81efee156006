// `sievelab export liggghts`: the meshes meet their stated chord error, and the exported deck
// of a small scene runs in Debian's LIGGGHTS 3.8 unedited and writes the residue curve.
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "app/export/liggghts_deck.hpp"
#include "app/export/stl_mesh.hpp"
#include "app/scene/scene_file.hpp"
#include "core/mesh/mesh.hpp"
#include "core/sim/simulation.hpp"
#include "temp_dir.hpp"

namespace sievelab {
namespace {

TEST(ExportStl, PolygonSidesMeetTheChordError) {
  // r (1 - cos(pi/n)) <= e, and n - 1 sides would not (smallest such n)
  for (double r : {1.0625e-3, 0.1}) {
    for (double e : {1e-5, 5e-5, 1e-4}) {
      const int n = polygon_sides_for_chord_error(r, e);
      EXPECT_LE(r * (1 - std::cos(M_PI / n)), e);
      if (n > 6) {
        EXPECT_GT(r * (1 - std::cos(M_PI / (n - 1))), e);
      }
    }
  }
}

TEST(ExportStl, WovenTubeVerticesLieOnTheWireSurface) {
  MeshSection section;  // woven, w = 8.5 mm, d = 2.125 mm
  const MeshGeometry g = make_mesh_geometry(section, 0.02);
  const TriangleMesh m = sieve_triangle_mesh(g, 0.02, 5e-5);
  ASSERT_FALSE(m.triangles.empty());
  // every vertex of a wire along x sits d/2 from the centre line, measured normal to it
  // (1e-6 m: the finite-difference slope of the section frame)
  int checked = 0;
  for (const StlTriangle& t : m.triangles) {
    const Vec3& v = t.a;
    for (int index = -4; index <= 3; ++index) {
      const double across = (index + 0.5) * g.pitch_m;
      if (std::abs(v.y() - across) > 0.5 * g.wire_m + 1e-9) continue;
      // the distance to the centre line is at least d/2 - 1 um everywhere (sampled closely)
      double best = 1e9;
      for (int s = -200; s <= 200; ++s) {
        const double k = v.x() + s * 1e-5;
        const double z = woven_centre_z_m(g, 0, index, k);
        best = std::min(best, std::hypot(k - v.x(), std::hypot(across - v.y(), z - v.z())));
      }
      if (best < 0.5 * g.wire_m + 1e-6 && best > 0.5 * g.wire_m - 1e-6) ++checked;
    }
  }
  EXPECT_GT(checked, static_cast<int>(m.triangles.size()) / 4);
}

TEST(ExportStl, ColumnFacetsStayWithinTheChordErrorOfTheCircle) {
  const double r = 0.1, e = 5e-5;
  const TriangleMesh m = column_triangle_mesh(r, 0, 0.15, e);
  for (const StlTriangle& t : m.triangles) {
    EXPECT_NEAR(std::hypot(t.a.x(), t.a.y()), r, 1e-12);  // vertices on the circle
    const Vec3 mid = 0.5 * (t.a + t.c);                    // a facet's diagonal midpoint is inside by <= e
    EXPECT_LE(r - std::hypot(mid.x(), mid.y()), e + 1e-12);
  }
}

bool liggghts_on_path() { return std::system("command -v liggghts > /dev/null 2>&1") == 0; }

TEST(ExportLiggghts, DeckRunsInLiggghtsAndWritesTheResidue) {
  if (!liggghts_on_path()) GTEST_SKIP() << "liggghts is not on PATH (Debian: apt-get install liggghts)";
  // Two small spheres on the plate sieve: one thrown down through the aperture on the axis,
  // one released 0.05 m above the plate (needs ~0.1 s to land); one large sphere resting on
  // a bar crossing. After 0.05 s the residue is exactly 1/2.
  const std::string toml = R"(
name = "export_test"
[time]
dt_s = 5e-6
duration_s = 0.05
[output]
every_s = 0.01
[mesh]
kind = "plate"
[vibration]
frequency_hz = 28
amplitude_m = 1.5e-3
[[particle]]
position_m = [0.0, 0.0, 0.01]
velocity_mps = [0.0, 0.0, -1.0]
diameter_m = 5e-3
[[particle]]
position_m = [0.03, 0.03, 0.05]
diameter_m = 5e-3
[[particle]]
position_m = [0.0159375, 0.0159375, 0.0063]
diameter_m = 10.5e-3
)";
  const Scene scene = load_scene_text(toml, "export_test.toml").scene;
  const auto dir = test_temp_dir("export_liggghts");
  export_liggghts(scene, dir, LiggghtsExportOptions{});
  const std::string command = "cd '" + dir.string() + "' && liggghts -in in.sievelab > run.log 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << "liggghts failed, see " << (dir / "run.log");
  std::ifstream csv(dir / "timeseries.csv");
  ASSERT_TRUE(csv) << "no timeseries.csv written";
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "t_s,residue,blocked_fraction,rel_velocity_mps,small_bottom_fraction");
  std::vector<std::pair<double, double>> rows;
  while (std::getline(csv, line)) {
    std::istringstream is(line);
    double t = 0, r = 0;
    char comma = 0;
    is >> t >> comma >> r;
    rows.emplace_back(t, r);
  }
  ASSERT_EQ(rows.size(), 5u);  // every 0.01 s up to 0.05 s
  EXPECT_NEAR(rows.back().first, 0.05, 1e-9);
  EXPECT_DOUBLE_EQ(rows.back().second, 0.5);  // the thrown sphere is through, the other not landed
  for (std::size_t i = 1; i < rows.size(); ++i) EXPECT_LE(rows[i].second, rows[i - 1].second);  // never grows
}

// time.dt_s = "auto": the deck's timestep is the dt the run would measure and take
// (core/contact/resolved_step.hpp), not a fraction of the critical step.
TEST(ExportLiggghts, AutoTimeStepIsTheRunsPick) {
  const std::string toml = R"(
name = "export_auto"
[time]
dt_s = "auto"
duration_s = 0.01
[mesh]
kind = "plate"
[[particle]]
position_m = [0.0, 0.0, 0.01]
velocity_mps = [0.0, 0.0, -1.0]
diameter_m = 7e-3
)";
  const Scene scene = load_scene_text(toml, "export_auto.toml").scene;
  const TimeStepReport ts = Simulation(scene, SimulationOptions{1, false}).time_step();
  ASSERT_TRUE(ts.dt_auto);
  ASSERT_GT(ts.auto_step.probe_steps, 0);
  const auto dir = test_temp_dir("export_liggghts_auto");
  export_liggghts(scene, dir, LiggghtsExportOptions{});
  std::ifstream deck(dir / "in.sievelab");
  std::string line;
  double dt_s = 0;
  while (std::getline(deck, line))
    if (line.rfind("timestep", 0) == 0) dt_s = std::stod(line.substr(8));
  EXPECT_NEAR(dt_s, ts.dt_s, 1e-9 * ts.dt_s);
}

}  // namespace
}  // namespace sievelab
