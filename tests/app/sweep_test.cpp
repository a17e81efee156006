// sievelab sweep and report, the parts without processes: the --vary grid, point names, the
// child commands, and the seed statistics of the aggregate against hand-computed values.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "app/outputs/frame_hook.hpp"
#include "app/report/report_html.hpp"
#include "app/sweep/sweep_aggregate.hpp"
#include "app/sweep/sweep_grid.hpp"
#include "tests/app/temp_dir.hpp"

namespace sievelab {
namespace {

TEST(SweepGrid, ParsesAnAxis) {
  const SweepAxis a = parse_vary("vibration.frequency_hz=20, 28,36");
  EXPECT_EQ(a.key, "vibration.frequency_hz");
  EXPECT_EQ(a.values, (std::vector<std::string>{"20", "28", "36"}));
  EXPECT_THROW(parse_vary("vibration.frequency_hz"), UsageError);
  EXPECT_THROW(parse_vary("=20,28"), UsageError);
  EXPECT_THROW(parse_vary("vibration.frequency_hz=20,,36"), UsageError);
}

TEST(SweepGrid, CartesianProductFirstAxisSlowest) {
  const auto points = expand_grid("default", {parse_vary("vibration.frequency_hz=20,28,36"),
                                              parse_vary("mesh.kind=woven,plate")});
  ASSERT_EQ(points.size(), 6u);
  EXPECT_EQ(points[0].name, "frequency_hz=20,kind=woven");
  EXPECT_EQ(points[1].name, "frequency_hz=20,kind=plate");
  EXPECT_EQ(points[5].name, "frequency_hz=36,kind=plate");
  EXPECT_EQ(points[3].sets, (std::vector<std::string>{"vibration.frequency_hz=28", "mesh.kind=plate"}));
  for (const auto& p : points) EXPECT_EQ(p.scene, "default");
}

TEST(SweepGrid, NamesUseTheWholeKeyWhenLastPartsClash) {
  const auto points = expand_grid("s.toml", {parse_vary("material.youngs_modulus_pa=1e7"),
                                             parse_vary("wall.youngs_modulus_pa=2e7")});
  ASSERT_EQ(points.size(), 1u);
  EXPECT_EQ(points[0].name, "material.youngs_modulus_pa=1e7,wall.youngs_modulus_pa=2e7");
}

TEST(SweepGrid, NoAxesIsOnePointNamedAfterTheScene) {
  const auto points = expand_grid("/a/b/tiny_sieve.toml", {});
  ASSERT_EQ(points.size(), 1u);
  EXPECT_EQ(points[0].name, "tiny_sieve");
  EXPECT_TRUE(points[0].sets.empty());
  EXPECT_EQ(scene_points({"fig6_woven_20hz", "x/fig6_woven_28hz.toml"})[1].name, "fig6_woven_28hz");
}

// Preset names with dots are names, not files with an extension: fig8's four amplitudes stay
// four folders.
TEST(SweepGrid, PresetNamesWithDotsAreKeptWhole) {
  const auto points = scene_points({"fig8_woven_a1.00mm", "fig8_woven_a1.25mm", "dir/fig10_0.7w_1.1w.toml"});
  ASSERT_EQ(points.size(), 3u);
  EXPECT_EQ(points[0].name, "fig8_woven_a1.00mm");
  EXPECT_EQ(points[1].name, "fig8_woven_a1.25mm");
  EXPECT_EQ(points[2].name, "fig10_0.7w_1.1w");
}

TEST(SweepGrid, FolderNamesHoldNoSlash) {
  const auto points = expand_grid("default", {parse_vary("name=a/b c")});
  EXPECT_EQ(points[0].name, "name=a_b_c");
  EXPECT_EQ(points[0].sets[0], "name=a/b c");  // the value itself is passed on unchanged
}

TEST(SweepGrid, JobsPerPointAndSeed) {
  const auto points = expand_grid("default", {parse_vary("mesh.kind=woven,plate")});
  JobSettings s;
  s.executable = "/bin/sievelab";
  s.sweep_dir = "/tmp/sw";
  s.user_sets = {"time.duration_s=0.5"};
  s.seeds = {4, 5};
  s.particles_of_first_seed = true;
  const auto jobs = make_jobs(points, s);
  ASSERT_EQ(jobs.size(), 4u);
  EXPECT_EQ(jobs[1].point, 0u);
  EXPECT_EQ(jobs[1].seed, 5u);
  EXPECT_EQ(jobs[2].out_dir, "/tmp/sw/kind=plate/seed-4");
  EXPECT_EQ(jobs[0].sets, (std::vector<std::string>{"mesh.kind=woven", "time.duration_s=0.5", "particles.seed=4",
                                                     "output.particles=true"}));
  EXPECT_EQ(jobs[1].sets.back(), "particles.seed=5");  // particles.csv only for the first seed
  EXPECT_EQ(shell_command(jobs[3].argv),
            "/bin/sievelab run default --set mesh.kind=plate --set time.duration_s=0.5 --set particles.seed=5 "
            "--threads 1 --quiet --force --out /tmp/sw/kind=plate/seed-5");
}

TEST(SweepGrid, ShellQuoting) {
  EXPECT_EQ(shell_quote("mesh.kind=plate"), "mesh.kind=plate");
  EXPECT_EQ(shell_quote("a b"), "'a b'");
  EXPECT_EQ(shell_quote("it's"), "'it'\\''s'");
  EXPECT_EQ(shell_quote("name=\"x\""), "'name=\"x\"'");
  EXPECT_EQ(shell_quote(""), "''");
}

TEST(SweepAggregate, MeanAndSampleStandardDeviation) {
  const MeanStd m = mean_std({0.5, 0.7, 0.9});
  EXPECT_EQ(m.n, 3);
  EXPECT_NEAR(m.mean, 0.7, 1e-15);
  EXPECT_NEAR(m.std, 0.2, 1e-15);  // sqrt((0.04 + 0 + 0.04) / 2)
  const MeanStd one = mean_std({0.25});
  EXPECT_EQ(one.n, 1);
  EXPECT_DOUBLE_EQ(one.mean, 0.25);
  EXPECT_TRUE(std::isnan(one.std));
  EXPECT_EQ(mean_std({}).n, 0);
}

void write_file(const std::filesystem::path& p, const std::string& text) { std::ofstream(p) << text; }

TEST(SweepAggregate, FromFakeChildTimeseries) {
  const auto dir = test_temp_dir("sweep_aggregate");
  const std::string header =
      "t_s,residue,blocked_fraction,rel_velocity_mps,small_bottom_fraction,particles_left,blocked_apertures\n";
  // three seeds; the third stopped after 0.01 s, and sampled a hair off the grid
  write_file(dir / "a.csv", header + "0,1,0,0,0,10,0\n0.01,0.8,0.1,0,0,9,1\n0.02,0.6,0.2,0,0,8,2\n");
  write_file(dir / "b.csv", header + "0,1,0,0,0,10,0\n0.01,0.6,0.3,0,0,9,3\n0.02,0.4,0.2,0,0,8,2\n");
  write_file(dir / "c.csv", header + "0,1,0,0,0,10,0\n0.010000000000000002,0.7,0.2,0,0,9,2\n");
  std::vector<Timeseries> runs;
  for (const char* f : {"a.csv", "b.csv", "c.csv"}) runs.push_back(read_timeseries(dir / f));
  const auto rows = aggregate_seeds(runs);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].residue.n, 3);
  EXPECT_DOUBLE_EQ(rows[0].residue.mean, 1.0);
  EXPECT_DOUBLE_EQ(rows[0].residue.std, 0.0);
  EXPECT_EQ(rows[1].residue.n, 3);
  EXPECT_NEAR(rows[1].residue.mean, 0.7, 1e-12);               // (0.8 + 0.6 + 0.7) / 3
  EXPECT_NEAR(rows[1].residue.std, 0.1, 1e-12);                // sqrt((0.01 + 0.01 + 0) / 2)
  EXPECT_NEAR(rows[1].blocked_fraction.mean, 0.2, 1e-12);      // (0.1 + 0.3 + 0.2) / 3
  EXPECT_NEAR(rows[1].blocked_fraction.std, 0.1, 1e-12);
  EXPECT_EQ(rows[2].residue.n, 2);                             // c stopped early
  EXPECT_NEAR(rows[2].residue.mean, 0.5, 1e-12);
  EXPECT_NEAR(rows[2].residue.std, std::sqrt(0.02), 1e-12);    // sqrt((0.01 + 0.01) / 1)

  write_aggregate_csv(dir / "aggregate.csv", {PointCurve{"frequency_hz=20,kind=woven", rows}});
  const auto back = read_aggregate_csv(dir / "aggregate.csv");
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].point, "frequency_hz=20,kind=woven");
  ASSERT_EQ(back[0].rows.size(), 3u);
  EXPECT_NEAR(back[0].rows[1].residue.mean, 0.7, 1e-12);
  EXPECT_NEAR(back[0].rows[2].residue.std, std::sqrt(0.02), 1e-12);
  EXPECT_EQ(back[0].rows[2].blocked_fraction.n, 2);
  std::filesystem::remove_all(dir);
}

TEST(SweepAggregate, MissingColumnNamesTheFile) {
  const auto dir = test_temp_dir("sweep_aggregate_bad");
  write_file(dir / "t.csv", "t_s,blocked_fraction\n0,0\n");
  try {
    read_timeseries(dir / "t.csv");
    FAIL() << "no residue column was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("t.csv: no column residue"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(ReportHtml, EscapesAndFormats) {
  EXPECT_EQ(html_escape("a<b & \"c\">"), "a&lt;b &amp; &quot;c&quot;&gt;");
  EXPECT_EQ(mean_std_text(mean_std({0.5, 0.7, 0.9})), "0.700 ± 0.200");
  EXPECT_EQ(mean_std_text(mean_std({0.25})), "0.250");
  EXPECT_EQ(mean_std_text(mean_std({})), "–");
}

TEST(ReportHtml, ReferencesItsPictures) {
  ReportData d;
  d.title = "t";
  d.residue_png = "residue.png";
  d.curves = {PointCurve{"p<1>", {AggregateRow{2.0, mean_std({0.4, 0.6}), mean_std({0.1, 0.1})}}}};
  ReportPoint p;
  p.name = "p<1>";
  p.oblique_png = "p_oblique.png";
  p.top_png = "p_top.png";
  d.points = {p};
  const std::string html = report_html(d);
  EXPECT_NE(html.find("src=\"residue.png\""), std::string::npos);
  EXPECT_NE(html.find("src=\"p_oblique.png\""), std::string::npos);
  EXPECT_NE(html.find("0.500 ± 0.141"), std::string::npos);  // R(2 s)
  EXPECT_EQ(html.find("p<1>"), std::string::npos);           // escaped everywhere
}

}  // namespace
}  // namespace sievelab
