#include "core/contact/resolved_step.hpp"

#include <algorithm>
#include <cmath>

#include "core/contact/time_step.hpp"
#include "core/util/number_text.hpp"

namespace sievelab {

namespace {

constexpr double kPhases[] = {0.0, 0.125, 0.25, 0.375, 0.5, 0.625, 0.75, 0.875};

double elastic_duration_s(const ImpactKind& k) {
  return hertz_contact_duration_s(k.m_eff_kg, k.r_eff_m, k.law.e_star_pa, k.normal_speed_mps);
}

// A damped contact coasts apart after its push (the force clipped at zero): give it room.
long step_budget(const ImpactKind& k, double dt_s) { return 10 + static_cast<long>(100 * elastic_duration_s(k) / dt_s); }

bool same_law(const ContactLaw& a, const ContactLaw& b) {
  return a.e_star_pa == b.e_star_pa && a.g_star_pa == b.g_star_pa && a.alpha == b.alpha && a.friction == b.friction;
}

// The converged impact of each kind: integrated once per law, scaled to the kind's t_Hertz
// (the dimensionless impact is the same, see the header).
struct Reference {
  double restitution = 0, tangential = 0, duration_per_hertz = 0;
};
std::vector<Reference> references(const std::vector<SceneImpact>& impacts, long& steps) {
  std::vector<Reference> out(impacts.size());
  for (std::size_t i = 0; i < impacts.size(); ++i) {
    std::size_t j = 0;
    while (j < i && !same_law(impacts[j].kind.law, impacts[i].kind.law)) ++j;
    if (j < i) { out[i] = out[j]; continue; }
    const ImpactKind& k = impacts[i].kind;
    const double t_hertz = elastic_duration_s(k), dt = t_hertz / kReferenceStepsPerContact;
    const ImpactMeasure m = integrate_impact(k, dt, 0.5, step_budget(k, dt));
    steps += m.steps;
    out[i] = {m.restitution, m.tangential, m.duration_s / t_hertz};
  }
  return out;
}

// The worst errors over the kinds and phases at dt and, for the margin, at kMarginFactor dt.
// Unseparated or non-finite impacts count as infinite errors.
ImpactErrors measure(const std::vector<SceneImpact>& impacts, const std::vector<Reference>& refs, double dt_s,
                     long& steps) {
  ImpactErrors e;
  double worst_ratio = -1;
  for (std::size_t i = 0; i < impacts.size(); ++i) {
    const ImpactKind& k = impacts[i].kind;
    const Reference& r = refs[i];
    const double t_ref = r.duration_per_hertz * elastic_duration_s(k);
    ImpactErrors ki;
    for (double phase : kPhases) {
      const ImpactMeasure m = integrate_impact(k, dt_s, phase, step_budget(k, dt_s));
      const ImpactMeasure g = integrate_impact(k, kMarginFactor * dt_s, phase, step_budget(k, kMarginFactor * dt_s));
      steps += m.steps + g.steps;
      const double inf = INFINITY;
      ki.restitution = std::max(ki.restitution, m.separated ? std::abs(m.restitution - r.restitution) : inf);
      ki.duration = std::max(ki.duration, m.separated ? std::abs(m.duration_s / t_ref - 1) : inf);
      ki.tangential = std::max(ki.tangential, m.separated ? std::abs(m.tangential - r.tangential) : inf);
      ki.margin_energy = std::max(ki.margin_energy, g.separated ? std::abs(g.energy_residual) : inf);
      ki.margin_restitution = std::max(ki.margin_restitution, g.separated ? std::abs(g.restitution - r.restitution) : inf);
    }
    e.restitution = std::max(e.restitution, ki.restitution);
    e.duration = std::max(e.duration, ki.duration);
    e.tangential = std::max(e.tangential, ki.tangential);
    e.margin_energy = std::max(e.margin_energy, ki.margin_energy);
    e.margin_restitution = std::max(e.margin_restitution, ki.margin_restitution);
    const double ratio = std::max({ki.restitution / kRestitutionTolerance, ki.duration / kDurationTolerance,
                                   ki.tangential / kTangentialTolerance, ki.margin_energy / kMarginEnergy,
                                   ki.margin_restitution / (kMarginFactor * kRestitutionTolerance)});
    if (ratio > worst_ratio) {
      worst_ratio = ratio;
      e.worst_kind = impacts[i].name;
      e.worst_index = static_cast<int>(i);
    }
  }
  return e;
}

// The first tolerance the errors break, said with its value; "" when they meet all.
std::string failure(const ImpactErrors& e, double dt_s) {
  const std::string at = " for " + e.worst_kind + " at " + number_text(dt_s) + " s";
  if (!(e.restitution <= kRestitutionTolerance))
    return "restitution error " + number_text(e.restitution) + " > " + number_text(kRestitutionTolerance) + at;
  if (!(e.duration <= kDurationTolerance))
    return "contact duration error " + number_text(100 * e.duration) + "% > " + number_text(100 * kDurationTolerance) + "%" + at;
  if (!(e.tangential <= kTangentialTolerance))
    return "tangential rebound error " + number_text(e.tangential) + " > " + number_text(kTangentialTolerance) + at;
  if (!(e.margin_energy <= kMarginEnergy && e.margin_restitution <= kMarginFactor * kRestitutionTolerance))
    return "stability margin: at " + number_text(kMarginFactor * dt_s) + " s the impact's energy error is " +
           number_text(100 * e.margin_energy) + "% (limit " + number_text(100 * kMarginEnergy) + "%) and its restitution error " +
           number_text(e.margin_restitution) + " (limit " + number_text(kMarginFactor * kRestitutionTolerance) + ")" + at;
  return {};
}

}  // namespace

ResolvedStep resolved_time_step(const std::vector<SceneImpact>& impacts, double stability_cap_s) {
  ResolvedStep out;
  out.cap_s = stability_cap_s;
  double shortest_s = INFINITY;
  for (const SceneImpact& i : impacts) shortest_s = std::min(shortest_s, elastic_duration_s(i.kind));
  const std::vector<Reference> refs = references(impacts, out.probe_steps);
  const double floor_s = shortest_s / kMaxStepsPerContact;
  out.binding = "stability: " + number_text(kRayleighFraction) + " T_Rayleigh = " + number_text(stability_cap_s) + " s";
  for (double dt = round_time_step_at_or_below(stability_cap_s); dt >= floor_s;
       dt = round_time_step_at_or_below(dt * (1 - 1e-9))) {
    ++out.candidates;
    out.dt_s = dt;
    out.at_pick = measure(impacts, refs, dt, out.probe_steps);
    const std::string why = failure(out.at_pick, dt);
    if (why.empty()) {
      out.resolved = true;
      return out;
    }
    out.binding = why;
    out.failing_kind = out.at_pick.worst_index;
  }
  return out;
}

}  // namespace sievelab
