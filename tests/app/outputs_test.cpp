// The run's output writers: CSV lines (exact, round-trip numbers), incremental flushing,
// the blocking map, summary.json's fields, the progress line.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/outputs/csv_outputs.hpp"
#include "app/outputs/number_format.hpp"
#include "app/outputs/progress.hpp"
#include "app/outputs/summary_json.hpp"
#include "tests/app/temp_dir.hpp"

namespace sievelab {
namespace {

namespace fs = std::filesystem;

std::string read_all(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

fs::path temp_file(const std::string& name) {
  return test_temp_dir("outputs_test") / name;
}

TEST(Timeseries, HeaderHasTheContractColumnsFirst) {
  // DESIGN.md: at least t_s,residue,blocked_fraction,rel_velocity_mps,small_bottom_fraction
  EXPECT_EQ(std::string(kTimeseriesHeader).rfind("t_s,residue,blocked_fraction,rel_velocity_mps,small_bottom_fraction", 0), 0u);
}

TEST(Timeseries, LineIsShortestRoundTrip) {
  Sample s;
  s.t_s = 0.01;
  s.residue = 1.0 / 3.0;
  s.blocked_fraction = 0.25;
  s.rel_velocity_mps = -0.0125;
  s.small_bottom_fraction = 0.5;
  s.particles_left = 800;
  s.blocked_apertures = 12;
  s.small_reached_bottom_fraction = 0.75;
  s.small_touched_mesh_fraction = 0.625;
  const std::string line = timeseries_line(s);
  EXPECT_EQ(line, "0.01,0.3333333333333333,0.25,-0.0125,0.5,800,12,0.75,0.625");
  EXPECT_EQ(std::stod(line.substr(5, 18)), 1.0 / 3.0);
}

TEST(CsvFile, EachSampleIsOnDiskWhenFlushedWhileTheFileIsStillOpen) {
  const fs::path path = temp_file("flushed.csv");
  CsvFile file(path, "a,b");
  EXPECT_EQ(read_all(path), "a,b\n");  // the header, before any sample
  file.add_line("1,2");
  file.flush();
  EXPECT_EQ(read_all(path), "a,b\n1,2\n");
}

TEST(Blocking, OnlyBlockedAperturesAreWritten) {
  std::vector<ApertureState> apertures(3);
  apertures[0].index = {0, 0};
  apertures[1].index = {1, -2};
  apertures[1].centre_x_m = 0.010625f;
  apertures[1].centre_y_m = -0.02125f;
  apertures[1].blocked = true;
  apertures[1].particle_id = 17;
  apertures[1].blocked_since_s = 0.25;
  apertures[1].dwell_s = 0.25;
  apertures[1].longest_dwell_s = 0.375;
  apertures[1].distinct_plugs = 3;
  apertures[2].index = {2, 0};
  const fs::path path = temp_file("blocking.csv");
  {
    CsvFile file(path, kBlockingHeader);
    append_blocking(file, 0.5, apertures);
  }
  // the contract's eight columns first, then the plug history
  EXPECT_EQ(std::string(kBlockingHeader).rfind("t_s,i,j,x_m,y_m,blocked,particle_id,since_s,", 0), 0u);
  EXPECT_EQ(read_all(path), std::string(kBlockingHeader) + "\n0.5,1,-2,0.010625,-0.02125,1,17,0.25,0.25,0.375,3\n");
  write_apertures(temp_file("apertures.csv"), apertures);
  EXPECT_EQ(read_all(temp_file("apertures.csv")), "i,j,x_m,y_m\n0,0,0,0\n1,-2,0.010625,-0.02125\n2,0,0,0\n");
}

TEST(Particles, ColumnsOfTheContractThenRadius) {
  EXPECT_EQ(std::string(kParticlesHeader), "t_s,id,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps,wx_rps,wy_rps,wz_rps,radius_m");
  const fs::path path = temp_file("particles.csv");
  {
    CsvFile file(path, kParticlesHeader);
    append_particles(file, 0.02, {{5, 0.1, 0.2, 0.3, 1, 2, 3, 4, 5, 6, 0.0035}});
  }
  EXPECT_EQ(read_all(path), std::string(kParticlesHeader) + "\n0.02,5,0.1,0.2,0.3,1,2,3,4,5,6,0.0035\n");
}

TEST(Summary, HasEveryFieldAndDerivedRates) {
  RunSummary s;
  s.scene_name = "default";
  s.threads = 2;
  s.steps = 200000;
  s.step_wall_time_s = 100;
  s.sim_time_s = 2.0;
  TimeStepReport ts;
  ts.rayleigh_s = 1.18e-4;
  ts.hertz_contact_s = 2.5e-4;
  ts.dashpot_s = INFINITY;
  ts.impact_speed_mps = 0.1;
  ts.critical_s = 2.3e-5;
  ts.dt_s = 1e-5;
  s.time_step = ts;
  s.energy = EnergyLedger{1, 2, 3, 4, 5, 6};
  s.final_sample = Sample{};
  s.final_sample->residue = 0.4;
  s.warnings = {"w"};
  const auto j = nlohmann::json::parse(summary_json_text(s));
  EXPECT_EQ(j["scene"], "default");
  EXPECT_DOUBLE_EQ(j["steps_per_second"].get<double>(), 2000.0);
  EXPECT_DOUBLE_EQ(j["real_time_factor"].get<double>(), 0.02);
  EXPECT_EQ(j["final_residue"], 0.4);
  EXPECT_EQ(j["dt_s"], 1e-5);
  for (const char* k : {"rayleigh_s", "hertz_contact_s", "dashpot_s", "impact_speed_mps", "critical_s", "dt_s", "dt_auto"})
    EXPECT_TRUE(j["critical_time_step"].contains(k)) << k;
  EXPECT_TRUE(j["critical_time_step"]["dashpot_s"].is_null());  // no damping: infinite, and JSON has no inf
  EXPECT_EQ(j["critical_time_step"]["critical_s"], 2.3e-5);
  // residual = (1 + 2 + 3 - 6) - 4 + 5
  EXPECT_DOUBLE_EQ(j["energy"]["residual_j"].get<double>(), 1.0);
  EXPECT_EQ(j["partial"], false);
  EXPECT_TRUE(j["stopped"].is_null());
  EXPECT_EQ(j["threads"], 2);
  EXPECT_EQ(j["warnings"][0], "w");
  for (const char* k : {"wall_time_s", "steps", "sim_time_s", "settle_wall_time_s"}) EXPECT_TRUE(j.contains(k)) << k;
}

TEST(Summary, StoppedRunAndNonFiniteEnergyStayValidJson) {
  RunSummary s;
  s.partial = true;
  s.stopped = "NaN in the velocity";
  s.stopped_step = 1234;
  s.stopped_particle = 7;
  s.energy = EnergyLedger{NAN, 0, 0, 0, 0, 0};
  const fs::path path = temp_file("summary.json");
  write_summary(path, s);
  const auto j = nlohmann::json::parse(read_all(path));
  EXPECT_EQ(j["partial"], true);
  EXPECT_EQ(j["stopped"], "NaN in the velocity");
  EXPECT_EQ(j["stopped_step"], 1234);
  EXPECT_EQ(j["stopped_particle"], 7);
  EXPECT_TRUE(j["energy"]["kinetic_j"].is_null());
  EXPECT_TRUE(j.at("critical_time_step").is_null());  // none was given
  EXPECT_TRUE(j.at("dt_s").is_null());
  EXPECT_FALSE(fs::exists(path.string() + ".tmp"));
}

// --stage-times: the mean per step of each stage in microseconds, named as the core names them;
// null when not asked for.
TEST(Summary, StageTimesAreMeansPerStepInMicroseconds) {
  RunSummary s;
  const fs::path path = temp_file("summary.json");
  write_summary(path, s);
  EXPECT_TRUE(nlohmann::json::parse(read_all(path)).at("stage_times").is_null());
  StageTimes t;
  t.steps = 4;
  t[Stage::integration] = 2e-6;       // 0.5 us a step
  t[Stage::contacts_and_kick] = 8e-6;  // 2 us a step
  s.stage_times = t;
  write_summary(path, s);
  const auto j = nlohmann::json::parse(read_all(path)).at("stage_times");
  EXPECT_EQ(j["steps"], 4);
  ASSERT_EQ(j["us_per_step"].size(), static_cast<std::size_t>(kStageCount));
  for (int k = 0; k < kStageCount; ++k) EXPECT_TRUE(j["us_per_step"].contains(stage_name(static_cast<Stage>(k))));
  EXPECT_NEAR(j["us_per_step"]["integration"].get<double>(), 0.5, 1e-12);
  EXPECT_NEAR(j["us_per_step"]["contacts_and_kick"].get<double>(), 2.0, 1e-12);
  EXPECT_EQ(j["us_per_step"]["neighbour_list"].get<double>(), 0.0);
  EXPECT_NEAR(j["sum_us_per_step"].get<double>(), 2.5, 1e-12);
}

TEST(Progress, TextShowsTimePercentRatesAndEta) {
  // 1 of 2 simulated seconds in 10 wall seconds: rtf 0.1, 10 more seconds to go
  const std::string text = progress_text({1.0, 2.0, 100000, 10.0});
  EXPECT_NE(text.find("t 1.000/2.000 s"), std::string::npos) << text;
  EXPECT_NE(text.find("50.0%"), std::string::npos) << text;
  EXPECT_NE(text.find("10000 steps/s"), std::string::npos) << text;
  EXPECT_NE(text.find("rtf 0.1"), std::string::npos) << text;
  EXPECT_NE(text.find("ETA 0:10"), std::string::npos) << text;
}

}  // namespace
}  // namespace sievelab

namespace sievelab {
namespace {

TEST(NumberFormat, TimesRoundToTheirResolution) {
  // t = n dt summed in floating point carries noise digits; on the step grid it prints short.
  double t = 0;
  for (int k = 0; k < 3000; ++k) t += 1e-5;
  ASSERT_NE(format_number(t), "0.03");  // the sum itself is not 0.03
  EXPECT_EQ(format_number(round_to_resolution(t, 1e-5)), "0.03");
  EXPECT_EQ(format_number(round_to_resolution(0.029999999999998948, 1e-5)), "0.03");
  EXPECT_EQ(format_number(round_to_resolution(0.123456789, 6e-6)), "0.123457");  // 6 decimals resolve 6e-6
  // distinct steps stay distinct
  EXPECT_NE(round_to_resolution(1 * 1e-5, 1e-5), round_to_resolution(2 * 1e-5, 1e-5));
}

}  // namespace
}  // namespace sievelab
