// Strong driving (peak mesh acceleration Gamma = A (2 pi F)^2 / g up to 30) and a time step
// three times the critical one.
#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <sstream>

#include "stability_case.hpp"

namespace sievelab::stability {
namespace {

struct Drive {
  double frequency_hz, amplitude_m;
};
class StrongDrive : public ::testing::TestWithParam<Drive> {};

// Gamma = 30 three ways: at 100 Hz (A = 0.745 mm), at A = 5 mm (F = 38.6 Hz), and at the
// default A = 1.5 mm (F = 70.5 Hz). The bed is thrown up to 2.4 m/s; it must stay in the column.
TEST_P(StrongDrive, GammaThirtyRunsStably) {
  const Drive d = GetParam();
  Scene s = small_bed();
  s.vibration.frequency_hz = d.frequency_hz;
  s.vibration.amplitude_m = d.amplitude_m;
  const double gamma = d.amplitude_m * std::pow(2 * M_PI * d.frequency_hz, 2) / 9.81;
  ASSERT_NEAR(gamma, 30, 0.2);
  Outcome o = run_case(s, 0.3);
  if (o.refused) {  // a dt too coarse for the faster impacts: take the advice, once
    ASSERT_TRUE(follow_advice(s, o.refusal)) << o.refusal;
    o = run_case(s, 0.3);
  }
  expect_stable(o, 10000);
}
// the test names say the drive: F100Hz_A745um, ...
void PrintTo(const Drive& d, std::ostream* os) { *os << d.frequency_hz << " Hz, " << d.amplitude_m << " m"; }
INSTANTIATE_TEST_SUITE_P(Gamma30, StrongDrive,
                         ::testing::Values(Drive{100.0, 0.745e-3}, Drive{38.6, 5e-3}, Drive{70.5, 1.5e-3}),
                         [](const ::testing::TestParamInfo<Drive>& info) {
                           std::ostringstream name;
                           name << "F" << static_cast<int>(info.param.frequency_hz) << "Hz_A"
                                << std::lround(info.param.amplitude_m * 1e6) << "um";
                           return name.str();
                         });

// dt = 3 x critical: refused, naming the critical step and a dt that is safe; allowed
// explicitly, it runs but never silently (the warning is the run's first output).
TEST(TimeStep, ThreeTimesCriticalNeverRunsSilently) {
  Scene s = small_bed();
  const double critical = Simulation(s, {1, false}).time_step().critical_s;
  s.time.dt_s = 3 * critical;
  const Outcome refused = run_case(s, 0.05);
  ASSERT_TRUE(refused.refused);
  EXPECT_NE(refused.refusal.find("critical time step"), std::string::npos) << refused.refusal;
  EXPECT_NE(refused.refusal.find("safe choice is time.dt_s"), std::string::npos) << refused.refusal;
  const Outcome allowed = run_case(s, 0.1, /*allow_unstable=*/true);
  ASSERT_FALSE(allowed.refused) << allowed.refusal;
  ASSERT_FALSE(allowed.warnings.empty());
  EXPECT_NE(allowed.warnings[0].find("unstable time step"), std::string::npos) << allowed.warnings[0];
  Scene safe = s;
  ASSERT_TRUE(follow_advice(safe, refused.refusal));
  EXPECT_LE(safe.time.dt_s, critical);
  expect_stable(run_case(safe, 0.1), 10000);
}

}  // namespace
}  // namespace sievelab::stability
