// `sievelab converge`: the numbers of app/commands/converge_study.hpp on inputs with known answers, and
// the command end to end on the impact preset.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/commands/converge_command.hpp"
#include "app/commands/converge_study.hpp"
#include "app/scene/presets.hpp"
#include "app/scene/scene_file.hpp"
#include "core/sim/simulation.hpp"

namespace sievelab {
namespace {

TEST(ConvergeStudy, LadderHalvesFromTheCriticalStep) {
  const std::vector<double> dts = default_dt_ladder(1.5415e-5);
  ASSERT_EQ(dts.size(), 4u);
  EXPECT_DOUBLE_EQ(dts[0], 1.54e-5);
  for (std::size_t k = 0; k < dts.size(); ++k) {
    EXPECT_LE(dts[k], 1.5415e-5 / std::pow(2.0, k));
    EXPECT_GT(dts[k], 0.99 * 1.5415e-5 / std::pow(2.0, k));  // 3 significant digits lose < 1%
  }
}

// A contact whose overlap rises and falls linearly (a triangle from t0 to t0 + T), sampled off
// the grid: U = overlap^(5/2) as for Hertz. The interpolated duration is exact for a linear
// overlap; the count of steps in contact would be off by up to a step (here 3%).
TEST(ConvergeStudy, ContactDurationIsInterpolatedNotCounted) {
  const double dt = 1e-5, t0 = 3.37e-5, T = 3.3e-4, v = 1.2, g = 9.81;
  ImpactTracker tracker;
  for (int k = 0; k < 100; ++k) {
    const double t = k * dt;
    const double s = t - t0, overlap = s > 0 && s < T ? std::min(s, T - s) * v : 0.0;
    const double back = t - (t0 + T);  // after the end: falling back under gravity from 0.8 m/s up
    tracker.observe(t, std::pow(overlap, 2.5), {0.1, 0, 0.8 - g * std::max(back, 0.0)});
  }
  ASSERT_TRUE(tracker.done());
  EXPECT_NEAR(tracker.contact_duration_s(), T, 1e-9 * T);
  EXPECT_NEAR(tracker.rebound_speed_mps(g), std::hypot(0.1, 0.8), 1e-9);
}

TEST(ConvergeStudy, NoContactIsNaN) {
  ImpactTracker tracker;
  for (int k = 0; k < 10; ++k) tracker.observe(k * 1e-5, 0.0, {0, 0, -1});
  EXPECT_TRUE(std::isnan(tracker.contact_duration_s()));
  EXPECT_TRUE(std::isnan(tracker.rebound_speed_mps(9.81)));
}

// Two seeds: mean and standard error sd / sqrt(2) by hand; errors and the floor of a difference
// of two seed means, sqrt(SE^2 + SE_ref^2), by hand.
TEST(ConvergeStudy, SeedMeansErrorsAndNoiseFloor) {
  const CurveStats run = seed_statistics({{1.0, 0.8, 0.6}, {1.0, 0.6, 0.4}});
  ASSERT_EQ(run.mean.size(), 3u);
  EXPECT_DOUBLE_EQ(run.mean[1], 0.7);
  EXPECT_NEAR(run.standard_error[1], std::sqrt(0.02) / std::sqrt(2.0), 1e-15);  // sd = 0.1414
  EXPECT_DOUBLE_EQ(run.standard_error[0], 0.0);
  const CurveStats ref = seed_statistics({{1.0, 0.7, 0.5}, {1.0, 0.7, 0.5}});  // no spread
  const CurveError e = curve_error(run, ref);
  EXPECT_NEAR(e.max, 0.0, 1e-15);  // the means agree everywhere
  const CurveStats shifted = seed_statistics({{1.0, 0.9, 0.7}, {1.0, 0.7, 0.5}});
  const CurveError d = curve_error(shifted, ref);
  EXPECT_NEAR(d.max, 0.1, 1e-12);
  EXPECT_NEAR(d.rms, std::sqrt(2 * 0.01 / 3), 1e-12);
  EXPECT_NEAR(d.floor_max, 0.1, 1e-12);  // SE = 0.1414 / 1.414 = 0.1 at samples 1 and 2
  EXPECT_NEAR(d.floor_rms, std::sqrt(2 * 0.01 / 3), 1e-12);
  EXPECT_TRUE(std::isnan(curve_error(seed_statistics({{1, 0.5}}), seed_statistics({{1, 0.5}})).floor_max))
      << "one seed has no spread to measure";
}

std::vector<std::vector<std::string>> read_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    rows.push_back(cells);
  }
  return rows;
}

// The impact preset on three steps: the finest is the reference (error 0), the coarsest is the
// worst in every column, and the energy residual falls with dt.
TEST(ConvergeCommand, ImpactPresetEndToEnd) {
  const std::filesystem::path dir = std::filesystem::path(SIEVELAB_BINARY_DIR) / "converge_test_impact";
  std::filesystem::remove_all(dir);
  ConvergeOptions o;
  o.scene = "impact_wire";
  o.dts_s = {2e-6, 8e-6, 4e-6};  // sorted by the command
  o.threads = 1;
  o.quiet = true;
  o.out_dir = dir.string();
  ASSERT_EQ(converge_command(o), 0);
  const auto rows = read_csv(dir / "converge.csv");
  ASSERT_EQ(rows.size(), 4u);
  const auto& h = rows[0];
  auto col = [&](const std::string& name) { return std::find(h.begin(), h.end(), name) - h.begin(); };
  auto value = [&](std::size_t r, const std::string& name) { return std::stod(rows[r][col(name)]); };
  EXPECT_DOUBLE_EQ(value(1, "dt_s"), 8e-6);
  EXPECT_DOUBLE_EQ(value(3, "dt_s"), 2e-6);
  for (const char* e : {"contact_duration_error", "rebound_error"}) {
    EXPECT_EQ(value(3, e), 0.0) << e;
    EXPECT_GT(value(1, e), value(2, e)) << e;
  }
  EXPECT_GT(value(1, "energy_error"), value(3, "energy_error"));
  EXPECT_NEAR(value(3, "contact_duration_s"), 6.7e-4, 0.3e-4);  // Hertz on the wire at ~1.2 m/s
  EXPECT_TRUE(std::filesystem::exists(dir / "runs.csv"));
#ifdef SIEVELAB_HAVE_RENDER
  EXPECT_GT(std::filesystem::file_size(dir / "converge.png"), 1000u);
#endif
  // a second run into the same folder is refused without --force
  EXPECT_EQ(converge_command(o), 2);
}

}  // namespace
}  // namespace sievelab

namespace sievelab {
namespace {

// `converge --skin` sets the neighbour skin through SimulationOptions, and reads back what it ran.
TEST(ConvergeCommand, SkinIsAnOptionOfTheSimulation) {
  const LoadedScene loaded = load_scene_file(resolve_scene_argument("impact_wire"), {});
  EXPECT_NEAR(Simulation(loaded.scene, SimulationOptions{1, false}).neighbour_skin_radii(), 0.4, 1e-12);
  SimulationOptions wide{1, false};
  wide.neighbour_skin_radii = 0.9;
  EXPECT_NEAR(Simulation(loaded.scene, wide).neighbour_skin_radii(), 0.9, 1e-12);
}

}  // namespace
}  // namespace sievelab
