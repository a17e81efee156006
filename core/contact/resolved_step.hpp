// time.dt_s = "auto": the largest round dt at which the scene's own impacts come out right,
// measured, not estimated.
//
// For each kind of contact the scene has (core/sim/preflight.cpp lists them: every pair of its
// particle sizes, and each size on the mesh's feature and on a flat wall, each with its own
// law, R* and m*, at the scene's largest expected impact speed along the normal and as much
// across it), an isolated impact is integrated with the step's scheme and contact law
// (impact_probe.hpp) at round candidates (1, 1.2, 1.5, 2, 2.5, 3, 4, 5, 6, 8 x 10^k) from the
// stability cap down. The pick is the first candidate at which, for every kind and for the
// gap closing at each of eight phases between steps (k/8 of a step: the worst counts; the
// error of the tangential rebound swings by a fifth with the phase),
//   |e - e_ref| <= kRestitutionTolerance     (normal restitution, in units of the impact speed)
//   |t_c / t_ref - 1| <= kDurationTolerance  (contact duration, onset to end)
//   |u - u_ref| / u_in <= kTangentialTolerance (the contact points' tangential rebound: the
//                                               Mindlin spring and the Coulomb limit)
// and, as the margin, the same impacts at kMarginFactor times the candidate still separate,
// keep their energy ledger within kMarginEnergy of the impact's energy and their restitution
// error within kMarginFactor times its tolerance (an error growing no faster than first order:
// no cliff within reach). The cap is kRayleighFraction T_R (time_step.hpp), the bound of the
// explicit scheme's stability that a single impact cannot show (a bed's contacts act at once).
//
// The reference of each kind is the same impact at dt = t_Hertz / kReferenceStepsPerContact
// (t_Hertz the elastic duration, Johnson eq. 11.24), whose errors (against t_Hertz / 32000, for
// e from 0.01 to 1) are at most 2.2e-4 in e, 1.1e-3 in duration and 2.3e-3 in the tangential
// rebound: a ninth of the tolerances or less.
// Every kind of one law is the same dimensionless impact (X = delta / L, T = t v / L,
// L = (m* v^2 / K)^(2/5); restitution.hpp): e and u / u_in are those of the law, t_c scales
// with t_Hertz. So the reference is integrated once per law and scaled to each kind.
//
// The tolerances: the work-precision study of docs/choosing_dt.md finds the screening curves
// of the default scene within the seed noise of dt = 1e-6 s up to dt = 2e-5 s, where its
// impacts err by up to 0.005 in e, 0.6% in duration and 0.023 in the tangential rebound; a
// restitution error of 0.01 changes the energy an impact keeps, e^2, by at most 0.02 (the run's
// energy warning threshold), and 2% in duration is 2% in the time contacts hold the bed.
// Strongly damped contacts (e = 0.01) need about t_Hertz / 100, as the dashpot step found.
// Cost: 6 220 impact steps (2.5e6 instructions) for the default scene.
#pragma once

#include <string>
#include <vector>

#include "core/contact/impact_probe.hpp"

namespace sievelab {

inline constexpr double kRestitutionTolerance = 0.01;
inline constexpr double kDurationTolerance = 0.02;
inline constexpr double kTangentialTolerance = 0.02;
inline constexpr double kMarginFactor = 2.0;
inline constexpr double kMarginEnergy = 0.02;
inline constexpr double kReferenceStepsPerContact = 1000.0;
// Candidates end at t_Hertz / kMaxStepsPerContact of the shortest contact: an impact that
// needs more is refused (a run would take more than 1000 steps per impact).
inline constexpr double kMaxStepsPerContact = 1000.0;

// One kind of contact of the scene, named for messages ("7 mm on 10.5 mm", "7 mm on a wire").
struct SceneImpact {
  std::string name;
  ImpactKind kind;
  bool on_wall = false;  // a particle on the mesh or a wall (the wall law), else two particles
};

// The worst over the kinds and phases at one dt (each error as defined above).
struct ImpactErrors {
  double restitution = 0, duration = 0, tangential = 0;
  double margin_energy = 0, margin_restitution = 0;  // at kMarginFactor dt
  std::string worst_kind;  // the kind nearest its tolerance (or past it)
  int worst_index = -1;    // its index in the impacts
};

struct ResolvedStep {
  bool resolved = false;    // a candidate met every tolerance
  double dt_s = 0;          // the pick (the smallest candidate tried when not resolved)
  double cap_s = 0;         // the stability cap
  ImpactErrors at_pick;     // the measured errors at dt_s
  std::string binding;      // why not the next larger candidate: the stability cap, or the
                            // criterion that failed there, with its value and the kind
  int failing_kind = -1;    // index of the kind that failed the last candidate rejected (-1: none)
  int candidates = 0;       // candidates tried
  long probe_steps = 0;     // impact steps integrated in all (the rule's cost)
};

ResolvedStep resolved_time_step(const std::vector<SceneImpact>& impacts, double stability_cap_s);

}  // namespace sievelab
