// Hertz–Mindlin contact with Tsuji-type damping, one contact at a time (paper Eqs. 1-6).
//
// Normal (Hertz; Johnson, Contact Mechanics 1985, eq. 4.23):   F_e = K delta^(3/2), K = 4/3 E* sqrt(R*)
// Normal dashpot (Tsuji, Tanaka & Ishida, Powder Technol. 71 (1992) 239):
//   F_d = eta delta^(1/4) d(delta)/dt,  eta = alpha(e) sqrt(m* K).
// With this form the restitution coefficient is independent of the impact speed and depends on
// alpha alone; alpha(e) is found by solving the dimensionless contact ODE exactly (restitution.cpp),
// so the requested e is recovered for every e in (0, 1] — unlike the closed-form linear-spring
// formula that LIGGGHTS uses, which gives a different e for a Hertz spring.
// The normal force is clipped at zero (no attraction): the contact ends when it would pull.
// Tangential (Mindlin, no-slip): k_t = 8 G* sqrt(R* delta), spring on the accumulated tangential
// displacement xi (rotated into the current tangent plane each step), dashpot of the same Tsuji form
// eta_t = alpha sqrt(2/3 m* k_t); Coulomb limit |F_t| <= mu F_n: when the spring alone exceeds it the
// contact slides, the spring is cut back to mu F_n and the dashpot is off (paper, after Eq. 6).
//
// Energy (core/sim/energy.hpp): elastic_j is the exact stored energy, 2/5 K delta^(5/2) +
// 1/2 kt xi^2; dissipated_j is what this step's contact took out of the motion: the dashpots
// by their power at the end-of-step velocity, the tangential spring by the trapezoid rule
// (see below). Both make the ledger's residual second order in dt.
#pragma once
#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace sievelab {

using Vec3 = Eigen::Vector3d;

// Constants of one material pair (particle-particle or particle-wall).
struct ContactLaw {
  double e_star_pa = 0;   // effective Young's modulus 1/E* = (1-nu1^2)/E1 + (1-nu2^2)/E2
  double g_star_pa = 0;   // effective shear modulus 1/G* = 2(2-nu1)(1+nu1)/E1 + 2(2-nu2)(1+nu2)/E2
  double alpha = 0;       // Tsuji damping coefficient for the requested restitution
  double friction = 0;    // Coulomb coefficient
};

// What one contact gives back for one step.
struct ContactForce {
  Vec3 force{0, 0, 0};       // on "self" (the body the normal points to)
  Vec3 tangential{0, 0, 0};  // tangential part of force (for the torques)
  double dissipated_j = 0;   // energy lost this step by the dashpots and sliding
  double elastic_j = 0;      // energy now stored in the normal and tangential springs
};

// overlap_m > 0, n unit from the other body to self, v_rel the velocity of self's contact point
// relative to the other's, xi the tangential history (updated in place).
inline ContactForce hertz_mindlin(const ContactLaw& law, double overlap_m, double r_eff_m,
                                  double m_eff_kg, const Vec3& n, const Vec3& v_rel, Vec3& xi,
                                  double dt_s) {
  ContactForce out;
  const double sqrt_rd = std::sqrt(r_eff_m * overlap_m);
  const double k_hertz = (4.0 / 3.0) * law.e_star_pa * std::sqrt(r_eff_m);
  const double f_elastic = (4.0 / 3.0) * law.e_star_pa * sqrt_rd * overlap_m;  // K delta^(3/2)
  const double vn = v_rel.dot(n);                                               // -d(delta)/dt
  const double eta_n = law.alpha * std::sqrt(m_eff_kg * k_hertz) * std::sqrt(std::sqrt(overlap_m));
  double fn = f_elastic - eta_n * vn;
  if (fn < 0) fn = 0;
  // dissipation rate (F_n - F_e) * d(delta)/dt, >= 0 also when clipped (see header), taken at the
  // end of the step: the force was computed with the half-step velocity, and velocity Verlet
  // makes a force's work over the two half kicks around it exactly F . v(end of step) dt. The
  // velocity there is estimated with this contact's own push, vn + dt/2 F_n/m* (exact for an
  // isolated impact; other contacts and gravity leave an error of order dt^2 per contact).
  // Taking vn itself was first order: 0.6 dt/t_c of the impact energy per impact.
  const double vn_end = vn + 0.5 * dt_s * fn / m_eff_kg;
  out.dissipated_j = (fn - f_elastic) * (-vn_end) * dt_s;
  out.elastic_j = 0.4 * f_elastic * overlap_m;  // 2/5 K delta^(5/2)

  // tangential: rotate the history into the current tangent plane, keeping its length
  const Vec3 vt = v_rel - vn * n;
  const double xi_len2 = xi.squaredNorm();
  if (xi_len2 > 0) {
    xi -= xi.dot(n) * n;
    const double l2 = xi.squaredNorm();
    if (l2 > 0) xi *= std::sqrt(xi_len2 / l2);
  }
  const Vec3 xi_old = xi;
  xi += vt * dt_s;
  const double kt = 8.0 * law.g_star_pa * sqrt_rd;
  Vec3 ft = -kt * xi;
  const double f_max = law.friction * fn;
  const double fs2 = ft.squaredNorm();
  if (fs2 > f_max * f_max) {
    // sliding: spring held at the Coulomb limit, no dashpot
    const double scale = fs2 > 0 ? f_max / std::sqrt(fs2) : 0.0;
    ft *= scale;
    xi = kt > 0 ? Vec3(-ft / kt) : Vec3(Vec3::Zero());
  } else {
    const double eta_t = law.alpha * std::sqrt((2.0 / 3.0) * m_eff_kg * kt);
    ft -= eta_t * vt;
    const double f2 = ft.squaredNorm();
    if (f2 > f_max * f_max) ft *= f_max / std::sqrt(f2);
  }
  // Tangential bookkeeping by the trapezoid rule over the step: the spring force was
  // -kt_old xi_old at its start and is -kt xi at its end, the relative tangential displacement
  // was vt dt (the drift used these velocities). What the contact took out is
  //   -(work of the spring) - (gain of its energy 1/2 kt xi^2) - (work of the rest of F_t):
  // exactly zero in stick at constant kt, the energy of the cut-back spring in slip, and
  // -1/2 (kt - kt_old) xi^2 when kt changes with the overlap (Mindlin, kt ~ sqrt(delta)): the
  // energy a stiffening spring gains with no force to pay for it, a property of the model that
  // is booked here so that the ledger closes. (Booking -F_t . vt dt against 1/2 kt (xi^2 - xi_old^2)
  // instead counted 1/2 kt |dxi|^2 per step of stick as lost, an O(dt) error, and left out the
  // stiffening: 7.7% of the work put in for the default scene over 0.2 s, against 0.03% now.)
  // kt_old is that of the overlap one step ago, delta + vn dt.
  const double overlap_old = overlap_m + vn * dt_s;
  const bool had_history = xi_old.x() != 0 || xi_old.y() != 0 || xi_old.z() != 0;  // else kt_old is moot
  const double kt_old =
      had_history && overlap_old > 0 ? 8.0 * law.g_star_pa * std::sqrt(r_eff_m * overlap_old) : 0.0;
  const Vec3 ds = vt * dt_s;
  const Vec3 f_spring = -kt * xi;
  const double spring_work = -0.5 * (kt_old * xi_old + kt * xi).dot(ds);
  const double spring_gain = 0.5 * kt * xi.squaredNorm() - 0.5 * kt_old * xi_old.squaredNorm();
  // The rest of F_t (dashpot, and the cut of spring + dashpot to the Coulomb limit) at the end of
  // the step's velocity, as for the normal dashpot; a tangential force at the contact points moves
  // them apart at (1/m* + r^2/I) F_t = 7/2 F_t/m* for solid spheres (I = 2/5 m r^2).
  const Vec3 vt_end = vt + (0.5 * 3.5 * dt_s / m_eff_kg) * ft;
  out.dissipated_j += -spring_work - spring_gain - (ft - f_spring).dot(vt_end) * dt_s;
  out.elastic_j += 0.5 * kt * xi.squaredNorm();
  out.tangential = ft;
  out.force = fn * n + ft;
  return out;
}

// Effective moduli of a material pair; a rigid partner contributes nothing.
double effective_youngs_modulus(double e1, double nu1, double e2, double nu2, bool rigid2);
double effective_shear_modulus(double e1, double nu1, double e2, double nu2, bool rigid2);

}  // namespace sievelab
