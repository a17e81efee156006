// The statistics of a sweep over seeds: each child's timeseries.csv (DESIGN.md columns t_s,
// residue, blocked_fraction) read back, and per point and sample time the mean, the sample
// standard deviation (n - 1) and n of the residue and of the blocked-aperture fraction, written
// as DIR/aggregate.csv. Samples are matched by time (to 1e-8 s), so a run that stopped early
// only lowers n at the times it did not reach.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace sievelab {

// timeseries.csv, the columns the aggregate needs. Throws std::runtime_error (names the file).
struct Timeseries {
  std::vector<double> t_s, residue, blocked_fraction;
};
Timeseries read_timeseries(const std::filesystem::path& path);

struct MeanStd {
  double mean = 0;
  double std = 0;  // sample standard deviation; NaN for n = 1
  int n = 0;
};
MeanStd mean_std(const std::vector<double>& values);  // n = 0: mean and std NaN

// One point's curve over its seeds, in time order.
struct AggregateRow {
  double t_s = 0;
  MeanStd residue, blocked_fraction;
};
std::vector<AggregateRow> aggregate_seeds(const std::vector<Timeseries>& runs);

inline constexpr const char* kAggregateHeader =
    "point,t_s,n,residue_mean,residue_std,blocked_fraction_mean,blocked_fraction_std";

struct PointCurve {
  std::string point;
  std::vector<AggregateRow> rows;
};
// Writes every point's rows; an undefined std (n = 1) is an empty field. Throws on I/O failure.
void write_aggregate_csv(const std::filesystem::path& path, const std::vector<PointCurve>& curves);
// Reads it back (for `report`), grouped by point in file order.
std::vector<PointCurve> read_aggregate_csv(const std::filesystem::path& path);

}  // namespace sievelab
