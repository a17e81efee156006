// The per-run values the findings test, read from one run's folder (DESIGN.md outputs):
// timeseries.csv (its columns by name), blocking.csv (the blocked apertures of each sample, the
// particle in each) and apertures.csv (the countable apertures).
#pragma once
#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace sievelab {

struct BlockedSample {
  double t_s = 0;
  std::vector<std::array<long long, 3>> plugs;  // (i, j, particle_id), as blocking.csv lists them
};

struct RunData {
  std::map<std::string, std::vector<double>> columns;  // timeseries.csv, "t_s" among them
  std::vector<BlockedSample> blocked;                  // blocking.csv, one per sample with a plug
  int countable_apertures = 0;                         // apertures.csv rows
};

// Throws std::runtime_error naming the file when timeseries.csv is missing or malformed;
// blocking.csv and apertures.csv are optional (no mesh: no blocking measures).
RunData read_run(const std::filesystem::path& dir);

enum class MeasureKind {
  value_at,     // column at t1
  rate,         // (column(t1) - column(t2)) / (t2 - t1): for the residue, the sieving rate per s
  window_mean,  // mean of column over the samples in [t1, t2]
  held,         // plugs held 0.2 s: see held_fraction
};

// The paper's Figs. 11-12 show the blocked apertures every kHeldInterval_s; a plug that is
// there at two such snapshots with the same particle held its aperture in between (at our
// sampling it may have lifted within a vibration period: the 0.2 s snapshots, as the paper's,
// look through that).
inline constexpr double kHeldInterval_s = 0.2;

struct RunMeasure {
  MeasureKind kind = MeasureKind::value_at;
  std::string column = "residue";
  double t1_s = 0, t2_s = 0;
  double minus_t1_s = NAN, minus_t2_s = NAN;  // when finite: minus the same measure over these times
  std::string describe() const;               // "R(2 s)", "rate(0–0.5 s) − rate(1–2 s)", ...
};

// NaN when the run did not reach the times the measure needs.
double evaluate(const RunMeasure& measure, const RunData& run);

// Mean over the snapshot pairs (t, t + 0.2 s), t = t1, t1 + 0.2, ... up to t2, of the fraction
// of countable apertures blocked at both snapshots by the same particle.
double held_fraction(const RunData& run, double t1_s, double t2_s);

}  // namespace sievelab
