// The rule that turns seed statistics into a verdict on one of the paper's claims.
//
// A claim is about a statistic L = c0 + sum_p c_p m_p, a constant plus a linear combination of
// seed means m_p (one per preset, each the mean over that preset's seeds of a per-run value).
// The presets' seeds are separate runs, so their means are independent and
// SE(L) = sqrt(sum_p c_p^2 s_p^2 / n_p), s_p the sample standard deviation over n_p seeds.
//   positive (the paper says L > 0, e.g. "36 Hz sieves faster than 20 Hz"):
//     reproduced      L - 2 SE > 0;
//     not reproduced  L + 2 SE < margin: at two standard errors the effect is below the least
//                     one the paper's curves would show (margin), or has the other sign;
//     inconclusive    otherwise.
//   within (the paper says |L| is small, e.g. "the two cases block alike"):
//     reproduced      |L| + 2 SE <= margin;  not reproduced  |L| - 2 SE > margin;
//     inconclusive    otherwise.
// A statistic with a preset of fewer than two finished seeds has no SE: inconclusive.
// A finding of several claims is reproduced when all are, not reproduced when any is not.
#pragma once
#include <string>
#include <vector>

#include "app/sweep/sweep_aggregate.hpp"

namespace sievelab {

enum class Verdict { reproduced, not_reproduced, inconclusive };
const char* to_string(Verdict verdict);  // "reproduced", "not reproduced", "inconclusive"

enum class ClaimKind { positive, within };

struct Claim {
  ClaimKind kind = ClaimKind::positive;
  double margin = 0;  // positive: the least effect that counts; within: the largest difference allowed
};

inline constexpr double kStandardErrors = 2.0;

struct Estimate {
  double value = 0;  // L
  double se = 0;     // NaN when a preset has fewer than two seeds
  int n_min = 0;     // the fewest seeds of any preset in L
};

// One preset's contribution c_p m_p.
struct WeightedMean {
  double coefficient = 1;
  MeanStd mean;  // over the preset's seeds
};
Estimate estimate(double constant, const std::vector<WeightedMean>& terms);

Verdict judge(const Estimate& estimate, const Claim& claim);
Verdict combine(const std::vector<Verdict>& parts);

}  // namespace sievelab
