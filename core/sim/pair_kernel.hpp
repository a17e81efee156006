// The particle-particle contact of core/contact/contact_law.hpp (hertz_mindlin), specialised
// for the step's pair loop: plain scalars instead of Eigen 3-vectors, and what depends only on
// the pair (R*, m*, the Hertz stiffness, the normal dashpot's constant, the tangential push)
// computed once per neighbour-list build instead of once per contact per step.
//
// It is the SAME arithmetic, operation for operation and in the same order (no fused
// multiply-add: the build has -ffp-contract=off), so it gives the same bits as hertz_mindlin:
// tests/core/pair_kernel_test.cpp compares every output, bit for bit, over a million random
// contacts (stick, slip, clipped normal force, no history, frictionless). A change to the law
// in contact_law.hpp must be made here too; that test fails until it is.
#pragma once
#include <cmath>

#include "core/contact/contact_law.hpp"

namespace sievelab {

// What one pair's contact needs that does not change while the pair's particles do not.
struct PairConstants {
  double r_eff_m = 0;   // R* = r_i r_j / (r_i + r_j)
  double m_eff_kg = 0;  // m* = m_i m_j / (m_i + m_j)
  double eta_n0 = 0;    // alpha sqrt(m* (4/3) E* sqrt(R*))
  double m23_kg = 0;    // (2/3) m*
  double push_t = 0;    // (1/2)(7/2) dt / m*: the tangential force's push on the end-of-step velocity
};

inline PairConstants pair_constants(const ContactLaw& law, double ri, double rj, double mi, double mj, double dt_s) {
  PairConstants c;
  c.r_eff_m = ri * rj / (ri + rj);
  c.m_eff_kg = mi * mj / (mi + mj);
  const double k_hertz = (4.0 / 3.0) * law.e_star_pa * std::sqrt(c.r_eff_m);
  c.eta_n0 = law.alpha * std::sqrt(c.m_eff_kg * k_hertz);
  c.m23_kg = (2.0 / 3.0) * c.m_eff_kg;
  c.push_t = 0.5 * 3.5 * dt_s / c.m_eff_kg;
  return c;
}

struct PairForce {
  double force[3];       // on the owner (the body n points to)
  double tangential[3];  // tangential part of force
  double dissipated_j;
  double elastic_j;
};

// hertz_mindlin(law, overlap_m, pc.r_eff_m, pc.m_eff_kg, n, v_rel, xi, dt_s), see the file's head.
inline void pair_kernel(const ContactLaw& law, const PairConstants& pc, double overlap_m, const double* n,
                        const double* v_rel, double* xi, double dt_s, PairForce& out) {
  const double m_eff_kg = pc.m_eff_kg;
  const double sqrt_rd = std::sqrt(pc.r_eff_m * overlap_m);
  const double f_elastic = (4.0 / 3.0) * law.e_star_pa * sqrt_rd * overlap_m;
  const double vn = v_rel[0] * n[0] + v_rel[1] * n[1] + v_rel[2] * n[2];
  const double eta_n = pc.eta_n0 * std::sqrt(std::sqrt(overlap_m));
  double fn = f_elastic - eta_n * vn;
  if (fn < 0) fn = 0;
  const double vn_end = vn + 0.5 * dt_s * fn / m_eff_kg;
  double dissipated = (fn - f_elastic) * (-vn_end) * dt_s;
  double elastic = 0.4 * f_elastic * overlap_m;

  const double vt0 = v_rel[0] - vn * n[0], vt1 = v_rel[1] - vn * n[1], vt2 = v_rel[2] - vn * n[2];
  double x0 = xi[0], x1 = xi[1], x2 = xi[2];
  const double xi_len2 = x0 * x0 + x1 * x1 + x2 * x2;
  if (xi_len2 > 0) {
    const double d = x0 * n[0] + x1 * n[1] + x2 * n[2];
    x0 = x0 - d * n[0];
    x1 = x1 - d * n[1];
    x2 = x2 - d * n[2];
    const double l2 = x0 * x0 + x1 * x1 + x2 * x2;
    if (l2 > 0) {
      const double s = std::sqrt(xi_len2 / l2);
      x0 = x0 * s;
      x1 = x1 * s;
      x2 = x2 * s;
    }
  }
  const double o0 = x0, o1 = x1, o2 = x2;  // xi_old
  x0 = x0 + vt0 * dt_s;
  x1 = x1 + vt1 * dt_s;
  x2 = x2 + vt2 * dt_s;
  const double kt = 8.0 * law.g_star_pa * sqrt_rd;
  const double mkt = -kt;
  double f0 = mkt * x0, f1 = mkt * x1, f2 = mkt * x2;
  const double f_max = law.friction * fn;
  const double fs2 = f0 * f0 + f1 * f1 + f2 * f2;
  if (fs2 > f_max * f_max) {
    const double scale = fs2 > 0 ? f_max / std::sqrt(fs2) : 0.0;
    f0 = f0 * scale;
    f1 = f1 * scale;
    f2 = f2 * scale;
    if (kt > 0) {
      x0 = -f0 / kt;
      x1 = -f1 / kt;
      x2 = -f2 / kt;
    } else {
      x0 = x1 = x2 = 0;
    }
  } else {
    const double eta_t = law.alpha * std::sqrt(pc.m23_kg * kt);
    f0 = f0 - eta_t * vt0;
    f1 = f1 - eta_t * vt1;
    f2 = f2 - eta_t * vt2;
    const double ff = f0 * f0 + f1 * f1 + f2 * f2;
    if (ff > f_max * f_max) {
      const double s = f_max / std::sqrt(ff);
      f0 = f0 * s;
      f1 = f1 * s;
      f2 = f2 * s;
    }
  }
  const double overlap_old = overlap_m + vn * dt_s;
  const bool had_history = o0 != 0 || o1 != 0 || o2 != 0;
  const double kt_old = had_history && overlap_old > 0 ? 8.0 * law.g_star_pa * std::sqrt(pc.r_eff_m * overlap_old) : 0.0;
  const double ds0 = vt0 * dt_s, ds1 = vt1 * dt_s, ds2 = vt2 * dt_s;
  const double sp0 = mkt * x0, sp1 = mkt * x1, sp2 = mkt * x2;  // f_spring
  const double a0 = kt_old * o0 + kt * x0, a1 = kt_old * o1 + kt * x1, a2 = kt_old * o2 + kt * x2;
  const double spring_work = -0.5 * (a0 * ds0 + a1 * ds1 + a2 * ds2);
  const double xi2 = x0 * x0 + x1 * x1 + x2 * x2;
  const double spring_gain = 0.5 * kt * xi2 - 0.5 * kt_old * (o0 * o0 + o1 * o1 + o2 * o2);
  const double e0 = vt0 + pc.push_t * f0, e1 = vt1 + pc.push_t * f1, e2 = vt2 + pc.push_t * f2;  // vt_end
  const double rest = (f0 - sp0) * e0 + (f1 - sp1) * e1 + (f2 - sp2) * e2;
  dissipated += -spring_work - spring_gain - rest * dt_s;
  elastic += 0.5 * kt * xi2;
  xi[0] = x0;
  xi[1] = x1;
  xi[2] = x2;
  out.tangential[0] = f0;
  out.tangential[1] = f1;
  out.tangential[2] = f2;
  out.force[0] = fn * n[0] + f0;
  out.force[1] = fn * n[1] + f1;
  out.force[2] = fn * n[2] + f2;
  out.dissipated_j = dissipated;
  out.elastic_j = elastic;
}

}  // namespace sievelab
