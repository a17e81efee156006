// The catalogue. Margins (verdict.hpp): for a claimed difference, the least that the paper's
// curves would show: 0.02 in a residue or a fraction (2 % of the small spheres, about the
// width of a plotted line), 0.02 per s in a sieving rate, 2 mm/s in a relative velocity; for a
// claimed likeness ("alike", "close to"), differences up to 0.10.
#include "app/reproduce/findings.hpp"

#include <algorithm>

namespace sievelab {

namespace {

constexpr double kResidueMargin = 0.02;
constexpr double kRateMargin_per_s = 0.02;
constexpr double kVelocityMargin_mps = 0.002;
constexpr double kLikeMargin = 0.10;

RunMeasure residue_at(double t_s) { return {MeasureKind::value_at, "residue", t_s, 0}; }
RunMeasure mean_of(const std::string& column, double t1_s, double t2_s) {
  return {MeasureKind::window_mean, column, t1_s, t2_s};
}
RunMeasure early_minus_late_rate() { return {MeasureKind::rate, "residue", 0.0, 0.5, 1.0, 2.0}; }
RunMeasure late_rate() { return {MeasureKind::rate, "residue", 1.0, 2.0}; }
RunMeasure held_plugs() { return {MeasureKind::held, "", 0.4, 2.0}; }
const RunMeasure kSmallBottom = mean_of("small_bottom_fraction", 0.0, 2.0);
const RunMeasure kBlocked = mean_of("blocked_fraction", 0.4, 2.0);
const RunMeasure kReachedBottom{MeasureKind::value_at, "small_reached_bottom_fraction", 2.0, 0};
const RunMeasure kTouchedMesh{MeasureKind::value_at, "small_touched_mesh_fraction", 2.0, 0};

Claim more_than(double margin) { return {ClaimKind::positive, margin}; }
Claim alike(double margin) { return {ClaimKind::within, margin}; }

// "measure(low) is below measure(high)": L = m(high) - m(low) > 0
ClaimSpec below(const std::string& statement, const std::string& low, const std::string& high, const RunMeasure& m,
                double margin, const std::string& unit = "") {
  return {statement, m.describe() + ": " + high + " − " + low, 0, {{high, 1, m}, {low, -1, m}}, more_than(margin),
          unit};
}

// "the mean over `lows` of m is below the mean over `highs`"
ClaimSpec below_on_average(const std::string& statement, const std::vector<std::string>& lows,
                           const std::vector<std::string>& highs, const RunMeasure& m, double margin,
                           const std::string& unit = "") {
  ClaimSpec c{statement, m.describe() + ", mean of the second group − mean of the first", 0, {}, more_than(margin),
              unit};
  for (const std::string& p : highs) c.terms.push_back({p, 1.0 / highs.size(), m});
  for (const std::string& p : lows) c.terms.push_back({p, -1.0 / lows.size(), m});
  return c;
}

// the lowest of a set of presets (an optimum): one claim per rival
std::vector<ClaimSpec> lowest(const std::string& what, const std::string& best, const std::vector<std::string>& rivals,
                              const RunMeasure& m, double margin) {
  std::vector<ClaimSpec> out;
  for (const std::string& r : rivals)
    out.push_back(below(what + ": " + best + " below " + r, best, r, m, margin));
  return out;
}

const std::vector<std::string> kWoven25{"fig8_woven_a0.75mm", "fig8_woven_a1.00mm", "fig8_woven_a1.25mm",
                                        "fig8_woven_a1.75mm"};
const std::vector<std::string> kPlate25{"fig8_plate_a0.75mm", "fig8_plate_a1.00mm", "fig8_plate_a1.25mm",
                                        "fig8_plate_a1.75mm"};

std::vector<Finding> make_findings() {
  std::vector<Finding> f;
  f.push_back({"fig6", "Fig. 6",
               "36 Hz sieves better than 20 and 28 Hz (woven, A = 1.5 mm); each curve has a fast early and a slow "
               "late stage",
               {below("R(2 s) at 36 Hz below 20 Hz", "fig6_woven_36hz", "fig6_woven_20hz", residue_at(2), kResidueMargin),
                below("R(2 s) at 36 Hz below 28 Hz", "fig6_woven_36hz", "fig6_woven_28hz", residue_at(2), kResidueMargin),
                {"two stages: the sieving rate in 0–0.5 s above that in 1–2 s (mean of the three frequencies)",
                 early_minus_late_rate().describe() + ", mean of 20/28/36 Hz",
                 0,
                 {{"fig6_woven_20hz", 1.0 / 3, early_minus_late_rate()},
                  {"fig6_woven_28hz", 1.0 / 3, early_minus_late_rate()},
                  {"fig6_woven_36hz", 1.0 / 3, early_minus_late_rate()}},
                 more_than(kRateMargin_per_s),
                 "1/s"}}});
  f.push_back({"fig7a", "Fig. 7a", "at 20 Hz the plate mesh sieves faster than the bead mesh",
               {below("R(2 s): plate below bead at 20 Hz", "fig7_plate_20hz", "fig7_bead_20hz", residue_at(2),
                      kResidueMargin)}});
  f.push_back({"fig7b", "Fig. 7b",
               "at 36 Hz the order reverses: the bead mesh sieves faster than the plate (the beads push the large "
               "spheres sideways off the apertures)",
               {below("R(2 s): bead below plate at 36 Hz", "fig7_bead_36hz", "fig7_plate_36hz", residue_at(2),
                      kResidueMargin)}});
  Finding fig8{"fig8", "Fig. 8",
               "woven sieves faster than plate early, plate faster late (25 Hz, four amplitudes); an optimum "
               "amplitude: R(2 s) lowest at 1.25 mm (woven) and 1 mm (plate)",
               {below_on_average("early: R(0.5 s) woven below plate (mean of the four amplitudes)", kWoven25, kPlate25,
                                 residue_at(0.5), kResidueMargin),
                below_on_average("late: the sieving rate in 1–2 s of the plate above the woven (mean of the four "
                                 "amplitudes)",
                                 kWoven25, kPlate25, late_rate(), kRateMargin_per_s, "1/s")}};
  for (ClaimSpec& c : lowest("woven optimum R(2 s)", "fig8_woven_a1.25mm",
                             {"fig8_woven_a0.75mm", "fig8_woven_a1.00mm", "fig8_woven_a1.75mm"}, residue_at(2),
                             kResidueMargin))
    fig8.claims.push_back(c);
  for (ClaimSpec& c : lowest("plate optimum R(2 s)", "fig8_plate_a1.00mm",
                             {"fig8_plate_a0.75mm", "fig8_plate_a1.25mm", "fig8_plate_a1.75mm"}, residue_at(2),
                             kResidueMargin))
    fig8.claims.push_back(c);
  f.push_back(fig8);
  const RunMeasure v_early{MeasureKind::window_mean, "rel_velocity_mps", 0.0, 0.4, 0.4, 2.0};
  Finding fig9{"fig9", "Fig. 9",
               "the relative velocity (large minus small) is largest in 0–0.4 s; in 0.2–0.6 s it is smallest at "
               "A = 0.75 mm (woven, 25 Hz)",
               {{"largest early: mean v_rel in 0–0.4 s above that in 0.4–2 s (mean of the four amplitudes)",
                 v_early.describe() + ", mean of the four amplitudes",
                 0,
                 {},
                 more_than(kVelocityMargin_mps),
                 "m/s"}}};
  for (const std::string& p : kWoven25) fig9.claims[0].terms.push_back({p, 0.25, v_early});
  for (const char* p : {"fig8_woven_a1.00mm", "fig8_woven_a1.25mm", "fig8_woven_a1.75mm"})
    fig9.claims.push_back(below(std::string("mean v_rel 0.2–0.6 s: 0.75 mm below ") + p, "fig8_woven_a0.75mm", p,
                                mean_of("rel_velocity_mps", 0.2, 0.6), kVelocityMargin_mps, "m/s"));
  f.push_back(fig9);
  Finding fig10{"fig10", "Fig. 10",
                "0.9w/1.1w sieves much slower than the other three pairs; 0.7w/1.1w sieves close to 0.7w/1.3w and "
                "0.9w/1.3w (woven, 28 Hz, A = 1.5 mm)",
                {}};
  for (const char* p : {"fig10_0.7w_1.1w", "fig10_0.7w_1.3w", "fig10_0.9w_1.3w"})
    fig10.claims.push_back(below("R(2 s): " + std::string(p) + " below fig10_0.9w_1.1w", p, "fig10_0.9w_1.1w",
                                 residue_at(2), kResidueMargin));
  fig10.claims.push_back({"R(2 s) of 0.7w/1.1w within 0.10 of the mean of the two 1.3w pairs",
                          "R(2 s): fig10_0.7w_1.1w − mean of fig10_0.7w_1.3w and fig10_0.9w_1.3w",
                          0,
                          {{"fig10_0.7w_1.1w", 1, residue_at(2)},
                           {"fig10_0.7w_1.3w", -0.5, residue_at(2)},
                           {"fig10_0.9w_1.3w", -0.5, residue_at(2)}},
                          alike(kLikeMargin)});
  f.push_back(fig10);
  f.push_back({"fig11-13", "Figs. 11–13",
               "1.1w spheres perpetually occupy most apertures after a time (Fig. 11, 0.9w/1.1w); 1.3w spheres block "
               "only temporarily (Fig. 12, 0.9w/1.3w); 0.7w/1.1w and 0.9w/1.1w block alike (Fig. 13)",
               {{"most apertures held by one 1.1w sphere over 0.2 s (0.9w/1.1w): held fraction above 0.5",
                 held_plugs().describe() + " of fig10_0.9w_1.1w − 0.5",
                 -0.5,
                 {{"fig10_0.9w_1.1w", 1, held_plugs()}},
                 more_than(kResidueMargin)},
                below("1.3w plugs temporary: held fraction of 0.9w/1.3w well below 0.9w/1.1w", "fig10_0.9w_1.3w",
                      "fig10_0.9w_1.1w", held_plugs(), kLikeMargin),
                {"0.7w/1.1w and 0.9w/1.1w block alike: mean B in 0.4–2 s within 0.10",
                 kBlocked.describe() + ": fig10_0.7w_1.1w − fig10_0.9w_1.1w",
                 0,
                 {{"fig10_0.7w_1.1w", 1, kBlocked}, {"fig10_0.9w_1.1w", -1, kBlocked}},
                 alike(kLikeMargin)}}});
  f.push_back({"table2", "Table 2",
               "small spheres moving to the bottom of the bed: 50 % (0.7w/1.3w) > 27 % (0.7w/1.1w) > 3 % (0.9w/1.1w)",
               {below("order: 0.7w/1.1w below 0.7w/1.3w (small at bottom, run mean)", "fig10_0.7w_1.1w",
                      "fig10_0.7w_1.3w", kSmallBottom, kResidueMargin),
                below("order: 0.9w/1.1w below 0.7w/1.1w (small at bottom, run mean)", "fig10_0.9w_1.1w",
                      "fig10_0.7w_1.1w", kSmallBottom, kResidueMargin),
                // the two cumulative measures of timeseries.csv (README): the share of the small
                // spheres that had reached the bottom layer, or touched the mesh, by 2 s
                below("order: 0.7w/1.1w below 0.7w/1.3w (small reached the bottom layer by 2 s)", "fig10_0.7w_1.1w",
                      "fig10_0.7w_1.3w", kReachedBottom, kResidueMargin),
                below("order: 0.9w/1.1w below 0.7w/1.1w (small reached the bottom layer by 2 s)", "fig10_0.9w_1.1w",
                      "fig10_0.7w_1.1w", kReachedBottom, kResidueMargin),
                below("order: 0.7w/1.1w below 0.7w/1.3w (small touched the mesh by 2 s)", "fig10_0.7w_1.1w",
                      "fig10_0.7w_1.3w", kTouchedMesh, kResidueMargin),
                below("order: 0.9w/1.1w below 0.7w/1.1w (small touched the mesh by 2 s)", "fig10_0.9w_1.1w",
                      "fig10_0.7w_1.1w", kTouchedMesh, kResidueMargin),
                {"rough value: 0.7w/1.3w within 0.10 of 50 %", kSmallBottom.describe() + " of fig10_0.7w_1.3w − 0.50",
                 -0.50, {{"fig10_0.7w_1.3w", 1, kSmallBottom}}, alike(kLikeMargin)},
                {"rough value: 0.7w/1.1w within 0.10 of 27 %", kSmallBottom.describe() + " of fig10_0.7w_1.1w − 0.27",
                 -0.27, {{"fig10_0.7w_1.1w", 1, kSmallBottom}}, alike(kLikeMargin)},
                {"rough value: 0.9w/1.1w within 0.10 of 3 %", kSmallBottom.describe() + " of fig10_0.9w_1.1w − 0.03",
                 -0.03, {{"fig10_0.9w_1.1w", 1, kSmallBottom}}, alike(kLikeMargin)}}});
  f.push_back({"fig14", "Fig. 14",
               "small spheres all on top: 0.9w/1.1w sieves far less than 0.7w/1.1w",
               {below("R(2 s): 0.7w/1.1w below 0.9w/1.1w, small on top", "fig14_small_top_0.7w_1.1w",
                      "fig14_small_top_0.9w_1.1w", residue_at(2), 0.05)}});
  f.push_back({"fig15", "Fig. 15",
               "small spheres all at the bottom: 0.9w/1.1w sieves at once, of the same order as 0.7w/1.1w",
               {{"at once: more than half of the 0.9w spheres sieved by 0.5 s", "0.5 − R(0.5 s) of 0.9w/1.1w",
                 0.5, {{"fig15_small_bottom_0.9w_1.1w", -1, residue_at(0.5)}}, more_than(kResidueMargin)},
                {"same order: the sieved fraction at 2 s of 0.9w/1.1w above a third of 0.7w/1.1w's",
                 "(1 − R(2 s)) of 0.9w/1.1w − (1 − R(2 s)) of 0.7w/1.1w / 3",
                 1 - 1.0 / 3,
                 {{"fig15_small_bottom_0.9w_1.1w", -1, residue_at(2)}, {"fig15_small_bottom_0.7w_1.1w", 1.0 / 3, residue_at(2)}},
                 more_than(kResidueMargin)}}});
  return f;
}

}  // namespace

const std::vector<Finding>& paper_findings() {
  static const std::vector<Finding> findings = make_findings();
  return findings;
}

const Finding* find_finding(const std::string& id) {
  for (const Finding& f : paper_findings())
    if (f.id == id) return &f;
  return nullptr;
}

std::string finding_ids() {
  std::string out;
  for (const Finding& f : paper_findings()) out += (out.empty() ? "" : ", ") + f.id;
  return out;
}

std::vector<std::string> presets_of(const std::vector<const Finding*>& findings) {
  std::vector<std::string> out;
  for (const Finding* f : findings)
    for (const ClaimSpec& c : f->claims)
      for (const Term& t : c.terms)
        if (std::find(out.begin(), out.end(), t.preset) == out.end()) out.push_back(t.preset);
  return out;
}

}  // namespace sievelab
