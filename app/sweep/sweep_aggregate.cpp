#include "app/sweep/sweep_aggregate.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "app/outputs/atomic_write.hpp"
#include "app/outputs/number_format.hpp"

namespace sievelab {

namespace {

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

std::size_t column(const std::vector<std::string>& header, const std::string& name, const std::string& file) {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  throw std::runtime_error(file + ": no column " + name);
}

double number(const std::string& text, const std::string& file, int line) {
  if (text.empty()) return NAN;
  try {
    std::size_t used = 0;
    const double x = std::stod(text, &used);
    if (used == text.size()) return x;
  } catch (const std::exception&) {
  }
  throw std::runtime_error(file + ":" + std::to_string(line) + ": not a number: " + text);
}

// Sample times on one grid: k * every_s up to rounding of the summed steps.
long long time_key(double t_s) { return std::llround(t_s * 1e8); }

std::string field(double x) { return std::isfinite(x) ? format_number(x) : ""; }

}  // namespace

Timeseries read_timeseries(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot read");
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path.string() + ": empty");
  const auto header = split_csv_line(line);
  const std::string name = path.string();
  const std::size_t ct = column(header, "t_s", name), cr = column(header, "residue", name),
                    cb = column(header, "blocked_fraction", name);
  Timeseries ts;
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    const auto f = split_csv_line(line);
    if (f.size() < header.size()) continue;  // a line cut short by a crash: not a sample
    ts.t_s.push_back(number(f[ct], name, line_no));
    ts.residue.push_back(number(f[cr], name, line_no));
    ts.blocked_fraction.push_back(number(f[cb], name, line_no));
  }
  return ts;
}

MeanStd mean_std(const std::vector<double>& values) {
  MeanStd m;
  m.n = static_cast<int>(values.size());
  if (m.n == 0) return MeanStd{NAN, NAN, 0};
  double sum = 0;
  for (double v : values) sum += v;
  m.mean = sum / m.n;
  if (m.n < 2) {
    m.std = NAN;
    return m;
  }
  double squares = 0;
  for (double v : values) squares += (v - m.mean) * (v - m.mean);
  m.std = std::sqrt(squares / (m.n - 1));
  return m;
}

std::vector<AggregateRow> aggregate_seeds(const std::vector<Timeseries>& runs) {
  struct Values {
    double t_s = 0;
    std::vector<double> residue, blocked;
  };
  std::map<long long, Values> by_time;
  for (const Timeseries& ts : runs)
    for (std::size_t i = 0; i < ts.t_s.size(); ++i) {
      Values& v = by_time[time_key(ts.t_s[i])];
      if (v.residue.empty()) v.t_s = ts.t_s[i];
      v.residue.push_back(ts.residue[i]);
      v.blocked.push_back(ts.blocked_fraction[i]);
    }
  std::vector<AggregateRow> rows;
  for (const auto& [key, v] : by_time) rows.push_back(AggregateRow{v.t_s, mean_std(v.residue), mean_std(v.blocked)});
  return rows;
}

void write_aggregate_csv(const std::filesystem::path& path, const std::vector<PointCurve>& curves) {
  std::ostringstream out;
  out << kAggregateHeader << '\n';
  for (const PointCurve& c : curves)
    for (const AggregateRow& r : c.rows)
      out << '"' << c.point << "\"," << format_number(r.t_s) << ',' << r.residue.n << ',' << field(r.residue.mean)
          << ',' << field(r.residue.std) << ',' << field(r.blocked_fraction.mean) << ','
          << field(r.blocked_fraction.std) << '\n';
  write_file_atomically(path, out.str());
}

std::vector<PointCurve> read_aggregate_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot read");
  std::string line;
  std::getline(in, line);
  std::vector<PointCurve> curves;
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    // the point's name is quoted (it holds commas): "frequency_hz=20,kind=woven",0.01,...
    const auto close = line.find('"', 1);
    if (line.empty() || line[0] != '"' || close == std::string::npos) continue;
    const std::string point = line.substr(1, close - 1);
    const auto f = split_csv_line(line.substr(close + 2));
    if (f.size() < 6) continue;
    if (curves.empty() || curves.back().point != point) curves.push_back(PointCurve{point, {}});
    const std::string name = path.string();
    AggregateRow r;
    r.t_s = number(f[0], name, line_no);
    r.residue.n = r.blocked_fraction.n = static_cast<int>(number(f[1], name, line_no));
    r.residue.mean = number(f[2], name, line_no);
    r.residue.std = number(f[3], name, line_no);
    r.blocked_fraction.mean = number(f[4], name, line_no);
    r.blocked_fraction.std = number(f[5], name, line_no);
    curves.back().rows.push_back(r);
  }
  return curves;
}

}  // namespace sievelab
