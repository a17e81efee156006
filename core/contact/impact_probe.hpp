// One isolated impact of one kind of contact, integrated with the step's own scheme and contact
// law, to measure what a dt does to it (core/contact/resolved_step.hpp uses it to pick dt).
//
// The scheme is the step's (core/sim/step.cpp): velocity Verlet, kick half a step, drift, the
// contact force from hertz_mindlin (contact_law.hpp) at the half-step velocity, kick half a
// step. Two bodies in contact reduce exactly to their relative motion: along the normal the
// gap changes at F_n (1/m_i + 1/m_j) = F_n / m*, and the contact points slide apart at
// F_t (1/m_i + 1/m_j + r_i^2/I_i + r_j^2/I_j) = 7/2 F_t / m* for solid spheres (I = 2/5 m r^2),
// the push hertz_mindlin books for the tangential force. A wall is a body of infinite mass
// (m* = the particle's). The normal is held fixed (it turns by the slide over a contact,
// |v_t| t_c / r, about 1e-4 rad here) and gravity is left out (g t_c / v below 1e-3).
//
// Measured, as the converge study measures a single impact (onset and end interpolated
// linearly between steps, not counted in steps): the contact duration, from the gap closing to
// it opening again; the normal restitution -w_out / w_in; the tangential rebound of the contact
// points u_out / u_in; and the contact's own energy ledger, (kinetic after + dissipated -
// kinetic before) / kinetic before, with the kinetic energy of the sliding 1/2 (2/7 m*) u^2.
//
// A damped contact's push ends before the bodies part: its force is clipped at zero while they
// still overlap, and stays zero (K delta^(3/2) < eta delta^(1/4) w for every smaller overlap at
// the same separating speed w), as does the tangential force (the Coulomb limit is mu F_n = 0).
// The scheme then moves the gap on a straight line, so the rest is taken in one stroke: the end
// at t + gap / w, and the spring's stored energy booked as dissipated, as the steps would book it.
#pragma once

#include "core/contact/contact_law.hpp"

namespace sievelab {

// One kind of contact at its impact: the law of its material pair, R* and m*, and the
// approach speeds of the contact points along the normal and across it.
struct ImpactKind {
  ContactLaw law;
  double r_eff_m = 0;
  double m_eff_kg = 0;
  double normal_speed_mps = 0;
  double tangential_speed_mps = 0;
};

struct ImpactMeasure {
  bool separated = false;      // the contact ended within the step budget, every number finite
  double duration_s = 0;
  double restitution = 0;      // -w_out / w_in
  double tangential = 0;       // u_out / u_in (0 without a tangential approach)
  double energy_residual = 0;  // relative to the kinetic energy before
  long steps = 0;              // steps taken in contact
};

// phase in [0, 1): where between two steps the gap closes (the first step starts with a gap
// of phase w_in dt). The contact is given up as unseparated after max_steps steps in contact.
ImpactMeasure integrate_impact(const ImpactKind& kind, double dt_s, double phase, long max_steps);

}  // namespace sievelab
