#include "app/commands/converge_study.hpp"

#include <algorithm>

namespace sievelab {

std::vector<double> default_dt_ladder(double critical_s) {
  std::vector<double> out;
  for (double f : {1.0, 0.5, 0.25, 0.125}) {
    const double dt = f * critical_s;
    const double scale = std::pow(10.0, std::floor(std::log10(dt)) - 2);  // 3 significant digits
    out.push_back(std::floor(dt / scale) * scale);
  }
  return out;
}

void ImpactTracker::observe(double t_s, double elastic_j, const std::array<double, 3>& velocity_mps) {
  const double d = elastic_j > 0 ? std::pow(elastic_j, 0.4) : 0.0;  // ~ the overlap for one Hertz contact
  switch (phase_) {
    case Phase::before:
      if (d > 0) {
        phase_ = Phase::during;
        t1_ = t_s, d1_ = d;
        tl_ = t_s, dl_ = d;
      }
      break;
    case Phase::during:
      if (d > 0) {
        if (std::isnan(t2_)) t2_ = t_s, d2_ = d;
        tl_prev_ = tl_, dl_prev_ = dl_;
        tl_ = t_s, dl_ = d;
      } else {
        phase_ = Phase::after;
        t_out_ = t_s;
        v_out_ = velocity_mps;
      }
      break;
    case Phase::after: break;
  }
  t_prev_ = t_s;
}

// Linear extrapolation of the overlap to zero, bounded by the step on that side.
double ImpactTracker::t_end() const {
  const double dt = t_out_ - tl_;
  if (!(dl_prev_ > dl_)) return tl_ + 0.5 * dt;
  return std::min(tl_ + dl_ * (tl_ - tl_prev_) / (dl_prev_ - dl_), t_out_);
}

double ImpactTracker::contact_duration_s() const {
  if (phase_ != Phase::after) return NAN;
  double t0 = t1_;
  if (d2_ > d1_) t0 = std::max(t1_ - d1_ * (t2_ - t1_) / (d2_ - d1_), t1_ - (t2_ - t1_));
  else if (!std::isnan(t2_)) t0 = t1_ - 0.5 * (t2_ - t1_);
  return t_end() - t0;
}

double ImpactTracker::rebound_speed_mps(double g_mps2) const {
  if (phase_ != Phase::after) return NAN;
  const double back_s = t_out_ - t_end();  // gravity acted this long since the contact ended
  const double vz = v_out_[2] + g_mps2 * back_s;
  return std::sqrt(v_out_[0] * v_out_[0] + v_out_[1] * v_out_[1] + vz * vz);
}

CurveStats seed_statistics(const std::vector<std::vector<double>>& curves) {
  CurveStats s;
  if (curves.empty()) return s;
  std::size_t n = curves[0].size();
  for (const auto& c : curves) n = std::min(n, c.size());
  const double seeds = static_cast<double>(curves.size());
  s.mean.assign(n, 0.0);
  s.standard_error.assign(n, NAN);
  for (std::size_t k = 0; k < n; ++k) {
    double sum = 0;
    for (const auto& c : curves) sum += c[k];
    const double mean = sum / seeds;
    s.mean[k] = mean;
    if (curves.size() < 2) continue;
    double ss = 0;
    for (const auto& c : curves) ss += (c[k] - mean) * (c[k] - mean);
    s.standard_error[k] = std::sqrt(ss / (seeds - 1)) / std::sqrt(seeds);  // sample sd / sqrt(N)
  }
  return s;
}

CurveError curve_error(const CurveStats& run, const CurveStats& reference) {
  CurveError e;
  const std::size_t n = std::min(run.mean.size(), reference.mean.size());
  if (n == 0) return e;
  double max = 0, ss = 0, floor_max = 0, floor_ss = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double d = std::abs(run.mean[k] - reference.mean[k]);
    max = std::max(max, d);
    ss += d * d;
    const double f2 = run.standard_error[k] * run.standard_error[k] +
                      reference.standard_error[k] * reference.standard_error[k];
    floor_max = std::max(floor_max, std::sqrt(f2));  // NaN propagates for one seed: no floor
    floor_ss += f2;
    if (std::isnan(f2)) floor_max = NAN;
  }
  e.max = max;
  e.rms = std::sqrt(ss / n);
  e.floor_max = floor_max;
  e.floor_rms = std::sqrt(floor_ss / n);
  return e;
}

double relative_error(double value, double reference) { return std::abs(value - reference) / std::abs(reference); }

}  // namespace sievelab
