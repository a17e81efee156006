#include "app/reproduce/run_measures.hpp"

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "app/outputs/number_format.hpp"

namespace sievelab {

namespace fs = std::filesystem;

namespace {

constexpr double kTimeSlack_s = 1e-6;

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, ',')) out.push_back(field);
  return out;
}

double to_number(const std::string& text, const fs::path& path, std::size_t line) {
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used == text.size()) return v;
  } catch (const std::exception&) {
  }
  throw std::runtime_error(path.string() + ":" + std::to_string(line) + ": not a number: '" + text + "'");
}

void read_timeseries_columns(const fs::path& path, RunData& run) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot read");
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path.string() + ": empty");
  const std::vector<std::string> names = split(line);
  if (std::find(names.begin(), names.end(), "t_s") == names.end())
    throw std::runtime_error(path.string() + ": no t_s column");
  for (std::size_t n = 2; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    const std::vector<std::string> fields = split(line);
    if (fields.size() != names.size())
      throw std::runtime_error(path.string() + ":" + std::to_string(n) + ": " + std::to_string(fields.size()) +
                               " fields, the header has " + std::to_string(names.size()));
    for (std::size_t k = 0; k < names.size(); ++k) run.columns[names[k]].push_back(to_number(fields[k], path, n));
  }
}

void read_blocking(const fs::path& path, RunData& run) {
  std::ifstream in(path);
  if (!in) return;
  std::string line;
  std::getline(in, line);  // t_s,i,j,x_m,y_m,blocked,particle_id,since_s
  for (std::size_t n = 2; std::getline(in, line); ++n) {
    const std::vector<std::string> f = split(line);
    if (f.size() < 7) continue;
    const double t = to_number(f[0], path, n);
    if (run.blocked.empty() || std::abs(run.blocked.back().t_s - t) > kTimeSlack_s) run.blocked.push_back({t, {}});
    run.blocked.back().plugs.push_back({std::stoll(f[1]), std::stoll(f[2]), std::stoll(f[6])});
  }
}

int count_rows(const fs::path& path) {
  std::ifstream in(path);
  if (!in) return 0;
  std::string line;
  int rows = -1;  // the header
  while (std::getline(in, line))
    if (!line.empty()) ++rows;
  return std::max(rows, 0);
}

const std::vector<double>& column(const RunData& run, const std::string& name) {
  static const std::vector<double> none;
  const auto it = run.columns.find(name);
  return it == run.columns.end() ? none : it->second;
}

// The sample nearest t_s; -1 when the run ended before it.
long nearest_sample(const std::vector<double>& t, double t_s) {
  if (t.empty() || t.back() < t_s - kTimeSlack_s) return -1;
  const auto it = std::lower_bound(t.begin(), t.end(), t_s - kTimeSlack_s);
  long k = it - t.begin();
  if (k > 0 && std::abs(t[k - 1] - t_s) < std::abs(t[k] - t_s)) --k;
  return k;
}

double value_at(const RunData& run, const std::string& name, double t_s) {
  const std::vector<double>& t = column(run, "t_s");
  const std::vector<double>& v = column(run, name);
  const long k = nearest_sample(t, t_s);
  return k < 0 || static_cast<std::size_t>(k) >= v.size() ? NAN : v[k];
}

double window_mean(const RunData& run, const std::string& name, double t1_s, double t2_s) {
  const std::vector<double>& t = column(run, "t_s");
  const std::vector<double>& v = column(run, name);
  if (t.empty() || v.size() != t.size() || t.back() < t2_s - kTimeSlack_s) return NAN;
  double sum = 0;
  int n = 0;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] >= t1_s - kTimeSlack_s && t[k] <= t2_s + kTimeSlack_s) sum += v[k], ++n;
  return n ? sum / n : NAN;
}

// The plugs of the sample nearest t_s (none when no aperture was blocked then).
std::set<std::array<long long, 3>> plugs_at(const RunData& run, double t_s) {
  const double every = 0.5 * 0.01;  // within half of any sampling interval we write
  for (const BlockedSample& b : run.blocked)
    if (std::abs(b.t_s - t_s) <= every) return {b.plugs.begin(), b.plugs.end()};
  return {};
}

double measure_over(const RunMeasure& m, const RunData& run, double t1_s, double t2_s) {
  switch (m.kind) {
    case MeasureKind::value_at: return value_at(run, m.column, t1_s);
    case MeasureKind::rate: return (value_at(run, m.column, t1_s) - value_at(run, m.column, t2_s)) / (t2_s - t1_s);
    case MeasureKind::window_mean: return window_mean(run, m.column, t1_s, t2_s);
    case MeasureKind::held: return held_fraction(run, t1_s, t2_s);
  }
  return NAN;
}

std::string seconds(double t) { return format_number(t); }

std::string describe_over(const RunMeasure& m, double t1, double t2) {
  const std::string name = m.column == "residue" ? "R" : m.column;
  switch (m.kind) {
    case MeasureKind::value_at: return name + "(" + seconds(t1) + " s)";
    case MeasureKind::rate: return "sieving rate " + seconds(t1) + "–" + seconds(t2) + " s";
    case MeasureKind::window_mean: return "mean " + name + " " + seconds(t1) + "–" + seconds(t2) + " s";
    case MeasureKind::held: return "held 0.2 s fraction " + seconds(t1) + "–" + seconds(t2) + " s";
  }
  return "?";
}

}  // namespace

RunData read_run(const fs::path& dir) {
  RunData run;
  read_timeseries_columns(dir / "timeseries.csv", run);
  read_blocking(dir / "blocking.csv", run);
  run.countable_apertures = count_rows(dir / "apertures.csv");
  return run;
}

double held_fraction(const RunData& run, double t1_s, double t2_s) {
  const std::vector<double>& t = column(run, "t_s");
  if (run.countable_apertures <= 0 || t.empty() || t.back() < t2_s - kTimeSlack_s) return NAN;
  double sum = 0;
  int pairs = 0;
  for (double a = t1_s; a + kHeldInterval_s <= t2_s + kTimeSlack_s; a += kHeldInterval_s) {
    const auto before = plugs_at(run, a), after = plugs_at(run, a + kHeldInterval_s);
    int held = 0;
    for (const auto& plug : after) held += before.count(plug) > 0;
    sum += static_cast<double>(held) / run.countable_apertures;
    ++pairs;
  }
  return pairs ? sum / pairs : NAN;
}

double evaluate(const RunMeasure& m, const RunData& run) {
  const double v = measure_over(m, run, m.t1_s, m.t2_s);
  if (!std::isfinite(m.minus_t1_s)) return v;
  return v - measure_over(m, run, m.minus_t1_s, m.minus_t2_s);
}

std::string RunMeasure::describe() const {
  const std::string first = describe_over(*this, t1_s, t2_s);
  if (!std::isfinite(minus_t1_s)) return first;
  return first + " − " + describe_over(*this, minus_t1_s, minus_t2_s);
}

}  // namespace sievelab
