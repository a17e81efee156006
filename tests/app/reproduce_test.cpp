// sievelab reproduce without processes: the verdict rule on constructed numbers, the plug
// measure on a constructed run, and the catalogue against the presets.
#include <gtest/gtest.h>

#include <cmath>

#include "app/reproduce/findings.hpp"
#include "app/reproduce/findings_eval.hpp"
#include "app/reproduce/run_measures.hpp"
#include "app/reproduce/verdict.hpp"
#include "app/scene/presets.hpp"

namespace sievelab {
namespace {

MeanStd ms(double mean, double std, int n) { return MeanStd{mean, std, n}; }

TEST(ReproduceVerdict, StandardErrorOfALinearCombination) {
  // L = 0.5 + 2 m1 - m2, SE = sqrt(4 * 0.1^2 / 4 + 0.3^2 / 9) = sqrt(0.01 + 0.01)
  const Estimate e = estimate(0.5, {{2.0, ms(0.3, 0.1, 4)}, {-1.0, ms(0.4, 0.3, 9)}});
  EXPECT_NEAR(e.value, 0.5 + 0.6 - 0.4, 1e-15);
  EXPECT_NEAR(e.se, std::sqrt(0.02), 1e-15);
  EXPECT_EQ(e.n_min, 4);
}

TEST(ReproduceVerdict, ADifferenceBeyondTwoStandardErrorsIsReproduced) {
  const Claim more{ClaimKind::positive, 0.02};
  EXPECT_EQ(judge({0.10, 0.04, 5}, more), Verdict::reproduced);      // 0.10 - 0.08 > 0
  EXPECT_EQ(judge({0.10, 0.06, 5}, more), Verdict::inconclusive);    // 0.10 - 0.12 < 0 < 0.10 + 0.12
  EXPECT_EQ(judge({-0.10, 0.04, 5}, more), Verdict::not_reproduced); // the other sign
  EXPECT_EQ(judge({0.0, 0.005, 5}, more), Verdict::not_reproduced);  // 0 + 0.01 below the margin 0.02
  EXPECT_EQ(judge({0.0, 0.02, 5}, more), Verdict::inconclusive);     // 0 + 0.04 above it
  EXPECT_EQ(judge({0.10, NAN, 1}, more), Verdict::inconclusive);     // one seed: no spread
}

TEST(ReproduceVerdict, ALikenessWithinTheMarginAtTwoStandardErrors) {
  const Claim like{ClaimKind::within, 0.10};
  EXPECT_EQ(judge({0.03, 0.02, 5}, like), Verdict::reproduced);       // 0.03 + 0.04 <= 0.10
  EXPECT_EQ(judge({-0.03, 0.02, 5}, like), Verdict::reproduced);
  EXPECT_EQ(judge({0.30, 0.05, 5}, like), Verdict::not_reproduced);   // 0.30 - 0.10 > 0.10
  EXPECT_EQ(judge({0.09, 0.02, 5}, like), Verdict::inconclusive);
}

TEST(ReproduceVerdict, AFindingIsReproducedWhenAllItsClaimsAre) {
  using V = Verdict;
  EXPECT_EQ(combine({V::reproduced, V::reproduced}), V::reproduced);
  EXPECT_EQ(combine({V::reproduced, V::inconclusive}), V::inconclusive);
  EXPECT_EQ(combine({V::inconclusive, V::not_reproduced, V::reproduced}), V::not_reproduced);
  EXPECT_EQ(combine({}), V::inconclusive);
}

RunData residue_run(double r_half, double r_end) {
  RunData run;
  run.columns["t_s"] = {0.0, 0.5, 1.0, 1.5, 2.0};
  run.columns["residue"] = {1.0, r_half, 0.5 * (r_half + r_end), 0.5 * (r_half + r_end), r_end};
  return run;
}

TEST(ReproduceMeasures, ValuesRatesAndWindows) {
  const RunData run = residue_run(0.6, 0.4);
  EXPECT_DOUBLE_EQ(evaluate({MeasureKind::value_at, "residue", 2.0, 0}, run), 0.4);
  EXPECT_DOUBLE_EQ(evaluate({MeasureKind::rate, "residue", 0.0, 0.5}, run), 0.8);  // (1 - 0.6) / 0.5
  // rate 0-0.5 s minus rate 1-2 s: 0.8 - (0.5 - 0.4) / 1
  EXPECT_NEAR(evaluate({MeasureKind::rate, "residue", 0.0, 0.5, 1.0, 2.0}, run), 0.7, 1e-12);
  EXPECT_DOUBLE_EQ(evaluate({MeasureKind::window_mean, "residue", 1.0, 2.0}, run), (0.5 + 0.5 + 0.4) / 3);
  EXPECT_TRUE(std::isnan(evaluate({MeasureKind::value_at, "residue", 3.0, 0}, run)));  // not reached
}

TEST(ReproduceMeasures, AHeldPlugIsTheSameParticleAtTwoSnapshots) {
  RunData run;
  for (int k = 0; k <= 200; ++k) run.columns["t_s"].push_back(0.01 * k);
  run.countable_apertures = 4;
  // aperture (0,0): particle 7 at 0.4 and 0.6 s (held); (1,0): particle 8, then 9 (not held);
  // (2,0): particle 5 at 0.6 s only
  run.blocked = {{0.4, {{0, 0, 7}, {1, 0, 8}}}, {0.6, {{0, 0, 7}, {1, 0, 9}, {2, 0, 5}}}};
  EXPECT_DOUBLE_EQ(held_fraction(run, 0.4, 0.6), 0.25);
  // 0.4-0.8 s: pairs (0.4, 0.6) -> 1/4 and (0.6, 0.8) -> 0 (nothing blocked at 0.8 s)
  EXPECT_DOUBLE_EQ(held_fraction(run, 0.4, 0.8), 0.125);
}

TEST(ReproduceFindings, CoverThePapersFiguresAndNameExistingPresets) {
  for (const char* id : {"fig6", "fig7a", "fig7b", "fig8", "fig9", "fig10", "fig11-13", "table2", "fig14", "fig15"})
    EXPECT_NE(find_finding(id), nullptr) << id;
  EXPECT_EQ(find_finding("fig99"), nullptr);
  std::vector<const Finding*> all;
  for (const Finding& f : paper_findings()) {
    all.push_back(&f);
    EXPECT_FALSE(f.claims.empty()) << f.id;
  }
  for (const std::string& p : presets_of(all)) EXPECT_TRUE(find_preset(p).has_value()) << p;
}

TEST(ReproduceFindings, JudgedOnConstructedRuns) {
  // Fig. 7a: plate R(2 s) 0.40 +- 0.01 against bead 0.60 +- 0.01 over three seeds: reproduced
  RunsByPreset runs;
  for (double d : {-0.01, 0.0, 0.01}) {
    runs["fig7_plate_20hz"].push_back(residue_run(0.7, 0.40 + d));
    runs["fig7_bead_20hz"].push_back(residue_run(0.7, 0.60 + d));
  }
  const FindingResult r = judge_finding(*find_finding("fig7a"), runs);
  ASSERT_EQ(r.claims.size(), 1u);
  EXPECT_NEAR(r.claims[0].estimate.value, 0.20, 1e-12);
  EXPECT_EQ(r.verdict, Verdict::reproduced);
  // the same numbers the other way round: Fig. 7b says bead below plate at 36 Hz
  RunsByPreset swapped{{"fig7_plate_36hz", runs["fig7_bead_20hz"]}, {"fig7_bead_36hz", runs["fig7_plate_20hz"]}};
  EXPECT_EQ(judge_finding(*find_finding("fig7b"), swapped).verdict, Verdict::reproduced);
  RunsByPreset reversed{{"fig7_plate_36hz", runs["fig7_plate_20hz"]}, {"fig7_bead_36hz", runs["fig7_bead_20hz"]}};
  EXPECT_EQ(judge_finding(*find_finding("fig7b"), reversed).verdict, Verdict::not_reproduced);
  EXPECT_EQ(judge_finding(*find_finding("fig7b"), {}).verdict, Verdict::inconclusive);  // no runs
}

}  // namespace
}  // namespace sievelab
