// The numbers of `sievelab converge` (app/commands/converge_command.hpp): what one run measures and how
// runs on a ladder of time steps are compared with the finest.
//
// Impact scenes (explicit [[particle]]s, deterministic): the first contact of the scene, i.e.
// the first interval in which it holds elastic energy, gives the contact duration (onset and end
// interpolated, overlap ~ U^(2/5) being linear in time there, so the duration is not quantised to
// dt) and the rebound velocity of [[particle]] 0 at the end of that contact (gravity taken off the
// part step after it). Errors are relative to the finest run; the energy error is the run's own
// residual (zero is exact).
// Screening scenes (a generated bed): the residue R(t) and blocked fraction B(t), averaged over
// the seeds; errors are the maximum and RMS over time of |mean - finest mean| (absolute, in units
// of R and B); the noise floor is one standard error of that difference, sqrt(SE^2 + SE_finest^2)
// with SE = seed-to-seed standard deviation / sqrt(seeds): a difference below it means nothing.
#pragma once
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace sievelab {

// critical x {1, 1/2, 1/4, 1/8}, each rounded down to 3 significant digits
std::vector<double> default_dt_ladder(double critical_s);

// Follows a run step by step and finds its first contact.
class ImpactTracker {
 public:
  // After every step (and once at t = 0): time, the scene's elastic energy, [[particle]] 0's velocity.
  void observe(double t_s, double elastic_j, const std::array<double, 3>& velocity_mps);
  bool done() const { return phase_ == Phase::after; }
  // NaN where the run never made (or never ended) a contact.
  double contact_duration_s() const;
  double rebound_speed_mps(double g_mps2) const;

 private:
  enum class Phase { before, during, after };
  Phase phase_ = Phase::before;
  double t_prev_ = NAN;
  // the first two and the last two steps in contact: (t, overlap proxy U^(2/5))
  double t1_ = NAN, d1_ = NAN, t2_ = NAN, d2_ = NAN;
  double tl_prev_ = NAN, dl_prev_ = NAN, tl_ = NAN, dl_ = NAN;
  double t_out_ = NAN;
  std::array<double, 3> v_out_{NAN, NAN, NAN};
  double t_end() const;
};

// Seed statistics of sampled curves (all sampled on the same grid k * every_s).
struct CurveStats {
  std::vector<double> mean, standard_error;  // per sample; standard_error NaN for one seed
};
CurveStats seed_statistics(const std::vector<std::vector<double>>& curves);

struct CurveError {
  double max = NAN, rms = NAN;              // of |mean - reference mean| over time
  double floor_max = NAN, floor_rms = NAN;  // of sqrt(SE^2 + SE_ref^2) over time
};
CurveError curve_error(const CurveStats& run, const CurveStats& reference);

double relative_error(double value, double reference);  // |value - reference| / |reference|

}  // namespace sievelab
