#include "core/contact/restitution.hpp"

#include <cmath>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>

namespace sievelab {

namespace {
// X'' = -X^(3/2) - alpha X^(1/4) X'; the force is clipped at zero.
struct Deriv {
  double alpha;
  void operator()(double x, double v, double& dx, double& dv) const {
    const double xp = x > 0 ? x : 0;
    double f = xp * std::sqrt(xp) + alpha * std::sqrt(std::sqrt(xp)) * v;
    if (f < 0) f = 0;
    dx = v;
    dv = -f;
  }
};
}  // namespace

double restitution_of_alpha(double alpha) {
  if (alpha <= 0) return 1.0;
  // RK4 in dimensionless time; the undamped contact lasts 3.218 units (Johnson eq. 11.24).
  // The X^(1/4) start is singular in its derivative only; a fine step near X = 0 handles it.
  Deriv d{alpha};
  double x = 0, v = 1;
  const double h = 2e-4;
  for (int it = 0; it < 2000000; ++it) {
    double k1x, k1v, k2x, k2v, k3x, k3v, k4x, k4v;
    d(x, v, k1x, k1v);
    d(x + 0.5 * h * k1x, v + 0.5 * h * k1v, k2x, k2v);
    d(x + 0.5 * h * k2x, v + 0.5 * h * k2v, k3x, k3v);
    d(x + h * k3x, v + h * k3v, k4x, k4v);
    const double xn = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double vn = v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    // contact over: overlap gone, or the force has reached zero while separating
    const double xp = xn > 0 ? xn : 0;
    const double f = xp * std::sqrt(xp) + alpha * std::sqrt(std::sqrt(xp)) * vn;
    if (xn <= 0 || (vn < 0 && f <= 0)) {
      return vn < 0 ? -vn : 0.0;
    }
    x = xn;
    v = vn;
  }
  return 0.0;  // never separated: fully damped
}

double alpha_of_restitution(double e) {
  if (!(e > 0 && e <= 1)) {
    throw std::domain_error("restitution must lie in (0, 1], got " + std::to_string(e));
  }
  if (e == 1) return 0;
  static std::mutex mutex;
  static std::map<double, double> cache;
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (auto it = cache.find(e); it != cache.end()) return it->second;
  }
  // e(alpha) decreases monotonically; bracket then bisect on log(alpha).
  double lo = 1e-6, hi = 1.0;
  while (restitution_of_alpha(hi) > e) hi *= 2;
  for (int it = 0; it < 60; ++it) {
    const double mid = std::sqrt(lo * hi);
    if (restitution_of_alpha(mid) > e) lo = mid; else hi = mid;
    if (hi / lo < 1 + 1e-12) break;
  }
  const double alpha = std::sqrt(lo * hi);
  std::lock_guard<std::mutex> lock(mutex);
  cache[e] = alpha;
  return alpha;
}

}  // namespace sievelab
