#include "app/reproduce/verdict.hpp"

#include <algorithm>
#include <cmath>

namespace sievelab {

const char* to_string(Verdict verdict) {
  switch (verdict) {
    case Verdict::reproduced: return "reproduced";
    case Verdict::not_reproduced: return "not reproduced";
    case Verdict::inconclusive: return "inconclusive";
  }
  return "?";
}

Estimate estimate(double constant, const std::vector<WeightedMean>& terms) {
  Estimate out;
  out.value = constant;
  double variance = 0;
  out.n_min = terms.empty() ? 0 : terms.front().mean.n;
  for (const WeightedMean& t : terms) {
    out.value += t.coefficient * t.mean.mean;
    out.n_min = std::min(out.n_min, t.mean.n);
    variance += t.coefficient * t.coefficient * t.mean.std * t.mean.std / std::max(t.mean.n, 1);
  }
  out.se = out.n_min >= 2 ? std::sqrt(variance) : NAN;
  if (out.n_min < 1) out.value = NAN;
  return out;
}

Verdict judge(const Estimate& e, const Claim& claim) {
  if (!std::isfinite(e.value) || !std::isfinite(e.se)) return Verdict::inconclusive;
  const double reach = kStandardErrors * e.se;
  if (claim.kind == ClaimKind::positive) {
    if (e.value - reach > 0) return Verdict::reproduced;
    if (e.value + reach < claim.margin) return Verdict::not_reproduced;
    return Verdict::inconclusive;
  }
  if (std::abs(e.value) + reach <= claim.margin) return Verdict::reproduced;
  if (std::abs(e.value) - reach > claim.margin) return Verdict::not_reproduced;
  return Verdict::inconclusive;
}

Verdict combine(const std::vector<Verdict>& parts) {
  if (parts.empty()) return Verdict::inconclusive;
  if (std::count(parts.begin(), parts.end(), Verdict::not_reproduced)) return Verdict::not_reproduced;
  if (std::all_of(parts.begin(), parts.end(), [](Verdict v) { return v == Verdict::reproduced; }))
    return Verdict::reproduced;
  return Verdict::inconclusive;
}

}  // namespace sievelab
