#include "core/sim/preflight.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

#include "core/contact/time_step.hpp"
#include "core/sim/auto_step.hpp"
#include "core/sim/energy.hpp"
#include "core/sim/world.hpp"
#include "core/util/number_text.hpp"

namespace sievelab {

namespace {

std::string percent(double f) { return number_text(100 * f) + "%"; }

// A "nice" value (1, 2 or 5 x 10^k) at or above x.
double nice_above(double x) {
  const double decade = std::pow(10.0, std::floor(std::log10(x)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * decade >= x * (1 - 1e-12)) return m * decade;
  return 10 * decade;
}

double hertz_k(double e_star_pa, double r_eff_m) { return (4.0 / 3.0) * e_star_pa * std::sqrt(r_eff_m); }

// One overlap found in the initial state.
struct Overlap {
  double ratio = 0;        // overlap / the radius the guard divides by
  double release_mps = 0;  // relative speed once its elastic energy is released
  std::size_t i = 0;       // particle index (= [[particle]] index: nothing is reordered yet)
  long j = -1;             // the other particle, or -1 for a wall
  std::string what;        // the wall's name, or the fix for a pair
};

double release_speed(double e_star_pa, double r_eff_m, double m_eff_kg, double overlap_m) {
  const double elastic_j = 0.4 * hertz_k(e_star_pa, r_eff_m) * std::pow(overlap_m, 2.5);
  return std::sqrt(2 * elastic_j / m_eff_kg);
}

// The overlaps beyond the guard's limit, in the order found, and the largest release speed
// of the others: one record per overlap would be the largest allocation of a big settled bed.
struct Overlaps {
  double limit = 0;
  std::vector<Overlap> beyond;
  double release_mps = 0;  // of those within the limit
  bool keep(double ratio, double release_mps_of_it) {
    if (ratio > limit) return true;
    release_mps = std::max(release_mps, release_mps_of_it);
    return false;
  }
};

// Pairs by a sweep along x; explicit beds are small, and this stays O(n log n + contacts).
void pair_overlaps(const World& w, Overlaps& out) {
  const Particles& p = w.state.particles;
  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p.x[a] < p.x[b]; });
  const double r_max = *std::max_element(p.radius.begin(), p.radius.end());
  for (std::size_t a = 0; a < order.size(); ++a) {
    const std::size_t i = order[a];
    for (std::size_t b = a + 1; b < order.size() && p.x[order[b]] - p.x[i] < p.radius[i] + r_max; ++b) {
      const std::size_t j = order[b];
      const double rsum = p.radius[i] + p.radius[j];
      const Vec3 d(p.x[i] - p.x[j], p.y[i] - p.y[j], p.z[i] - p.z[j]);
      const double dist = d.norm();
      if (dist >= rsum) continue;
      Overlap o;
      o.i = std::min(i, j);
      o.j = static_cast<long>(std::max(i, j));
      o.ratio = (rsum - dist) / std::min(p.radius[i], p.radius[j]);
      const double r_eff = p.radius[i] * p.radius[j] / rsum;
      const double m_eff = p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j]);
      o.release_mps = release_speed(w.model.particle_law.e_star_pa, r_eff, m_eff, rsum - dist);
      if (!out.keep(o.ratio, o.release_mps)) continue;
      o.what = "place their centres at least " + mm_text(rsum) + " apart (they are " + mm_text(dist) + " apart)";
      out.beyond.push_back(o);
    }
  }
}

void wall_overlaps(const World& w, Overlaps& out) {
  const Model& m = w.model;
  const Particles& p = w.state.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double r = p.radius[i];
    const Vec3 c(p.x[i], p.y[i], p.z[i]);
    auto add = [&](double overlap, double r_eff, const std::string& wall) {
      if (!(overlap > 0)) return;
      Overlap o;
      o.i = i;
      o.ratio = overlap / r;
      o.release_mps = release_speed(m.wall_law.e_star_pa, r_eff, p.mass[i], overlap);
      if (!out.keep(o.ratio, o.release_mps)) return;
      o.what = wall + "; move it " + mm_text(overlap) + " away from it";
      out.beyond.push_back(o);
    };
    if (m.column) {
      const double rho = std::hypot(c.x(), c.y());
      if (rho > m.column_radius_m) {
        Overlap o;
        o.i = i;
        o.ratio = 1e300;
        o.what = "its centre lies outside the column (" + mm_text(rho) + " from the axis, the column's radius is " +
                 mm_text(m.column_radius_m) + ")";
        if (out.keep(o.ratio, o.release_mps)) out.beyond.push_back(o);
      } else {
        add(rho + r - m.column_radius_m, r, "the column's wall");
      }
    }
    for (const Plane& pl : m.planes) add(r - (c - pl.point).dot(pl.normal), r, "a [[plane]]");
    if (m.mesh.kind != MeshKind::none && c.z() - r < m.mesh.top_z_m) {  // the mesh at rest at t = 0
      MeshContact mc[kMaxMeshContacts];
      const int n = mesh_contacts(m.mesh, c, r, mc);
      for (int k = 0; k < n; ++k) add(mc[k].overlap_m, mc[k].hertz_radius_m, std::string("the mesh (") + to_string(m.mesh.kind) + ")");
    }
  }
}

// The radius of the mesh's sharpest feature (a wire, a bead); 0 for a flat wall.
double sharpest_feature_radius_m(const MeshGeometry& mesh) {
  if (mesh.kind == MeshKind::woven) return 0.5 * mesh.wire_m;
  if (mesh.kind == MeshKind::bead) return 0.5 * mesh.bead_diameter_m;
  return 0;
}

// The smallest particle's contacts for the critical step (a flat wall is taken as a sphere of
// its radius, as the step's estimate always has).
SmallestContacts smallest_contacts(const Model& m, double radius_m, double mass_kg) {
  const double feature = sharpest_feature_radius_m(m.mesh);
  const double feature_r = feature > 0 ? feature : radius_m;
  SmallestContacts c;
  c.radius_m = radius_m;
  c.mass_kg = mass_kg;
  c.wall_r_eff_m = radius_m * feature_r / (radius_m + feature_r);
  c.particle_e_star_pa = m.particle_law.e_star_pa;
  c.particle_alpha = m.particle_law.alpha;
  c.wall_e_star_pa = m.wall_law.e_star_pa;
  c.wall_alpha = m.wall_law.alpha;
  return c;
}

// The worst elastic impact of the scene at speed v: each of the smallest and the largest
// particle on one of its own size, on the other size, and on the mesh's sharpest feature.
struct WorstImpact {
  double ratio = 0;       // peak overlap / guarded radius
  double overlap_m = 0;
  double diameter_m = 0;  // of the particle that overlaps most
  bool on_wall = false;
  std::string partner;    // what it meets
};

WorstImpact worst_impact(const World& w, double v_mps) {
  const Model& m = w.model;
  const Particles& p = w.state.particles;
  const auto [lo, hi] = std::minmax_element(p.radius.begin(), p.radius.end());
  const std::size_t i_small = lo - p.radius.begin(), i_large = hi - p.radius.begin();
  const double feature_r = sharpest_feature_radius_m(m.mesh);  // 0: flat
  std::string feature = "a flat wall";
  if (m.mesh.kind == MeshKind::woven) feature = "a wire of the mesh";
  if (m.mesh.kind == MeshKind::bead) feature = "a bead of the mesh";
  WorstImpact worst;
  auto consider = [&](double ratio, double overlap, double d, bool wall, const std::string& partner) {
    if (ratio > worst.ratio) worst = {ratio, overlap, d, wall, partner};
  };
  for (std::size_t a : {i_small, i_large}) {
    const double ra = p.radius[a], ma = p.mass[a];
    for (std::size_t b : {i_small, i_large}) {
      const double rb = p.radius[b], mb = p.mass[b];
      const double overlap = hertz_peak_overlap_m(ma * mb / (ma + mb), ra * rb / (ra + rb), m.particle_law.e_star_pa, v_mps);
      consider(overlap / std::min(ra, rb), overlap, 2 * std::min(ra, rb), false,
               a == b ? "a particle of its size" : "a particle of the other size");
    }
    const double r_eff = feature_r > 0 ? ra * feature_r / (ra + feature_r) : ra;
    const double overlap = hertz_peak_overlap_m(ma, r_eff, m.wall_law.e_star_pa, v_mps);
    consider(overlap / ra, overlap, 2 * ra, true, feature);
  }
  return worst;
}

// Generated beds that run but whose diagnostics mean less than they seem: said, not refused.
// (Explicit particles are classed by whether they fit an aperture, so these cannot arise.)
void note_size_classes(World& w) {
  const Model& m = w.model;
  const Particles& p = w.state.particles;
  if (!m.scene.particle.empty()) return;
  if (w.state.small_initial == 0)
    w.state.warnings.emplace_back("no small particles: the residue has no denominator and is written as 0");
  if (m.mesh.kind == MeshKind::floor || m.mesh.kind == MeshKind::none) return;
  const double passing = m.passing_diameter_m;
  double large_min = 1e300, small_max = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.size_class[i] == SizeClass::large) large_min = std::min(large_min, 2 * p.radius[i]);
    else small_max = std::max(small_max, 2 * p.radius[i]);
  }
  if (large_min <= passing * (1 + 1e-9))
    w.state.warnings.push_back("large particles of " + mm_text(large_min) + " are not larger than the widest sphere an "
                               "aperture passes (" + mm_text(passing) + "): they can pass it (at zero overlap when equal) "
                               "and are then counted as leaked large particles");
  if (small_max >= passing && w.state.small_initial > 0)
    w.state.warnings.push_back("small particles of " + mm_text(small_max) + " cannot pass an aperture (the widest sphere "
                               "it passes is " + mm_text(passing) + "): the residue stays 1");
}

// Stage 0. A bed that settles falls onto the closed shutter: with too little gravity it cannot
// reach it within the settling limit (Simulation::settle), and with none it never would.
void check_settling_possible(const World& w) {
  const Model& m = w.model;
  if (!w.state.shutter_closed) return;
  double z_top = 0;  // the settle loop's own fall estimate: from the top of the bed, z = g t^2 / 2
  for (double z : w.state.particles.z) z_top = std::max(z_top, z);
  const double g = m.g_mps2;
  const double fall_s = g > 0 ? std::sqrt(2 * z_top / g) : INFINITY;
  if (fall_s < kSettleMaxS) return;
  const double g_min = 2 * z_top / (kSettleMaxS * kSettleMaxS);
  std::ostringstream os;
  os << "gravity.g_mps2 = " << number_text(g) << " m/s2 with particles.settle = true: the generated bed settles by "
     << "falling onto the closed shutter, and its top (" << mm_text(z_top) << " up) ";
  if (g > 0) os << "would take " << number_text(fall_s) << " s to fall, beyond the " << number_text(kSettleMaxS) << " s settling may take";
  else os << "never falls without gravity";
  os << "; set particles.settle = false to start the bed as placed (unsettled), or gravity.g_mps2 of at least "
     << number_text(nice_above(4 * g_min)) << " (9.81 on Earth)";
  throw SceneError("gravity.g_mps2", os.str());
}

// Stage 2. Explicit particles placed overlapping beyond the guard are refused (a generated bed is
// placed without touching); returns the largest speed that the overlaps within it release.
double check_placement(const World& w) {
  const double limit = w.model.overlap_limit;
  Overlaps overlaps;
  overlaps.limit = limit;
  if (w.model.scene.particle.empty()) return 0;
  pair_overlaps(w, overlaps);
  wall_overlaps(w, overlaps);
  double release_mps = overlaps.release_mps;
  for (const Overlap& o : overlaps.beyond) {
    if (o.ratio > limit) {
      std::ostringstream os;
      os << "[[particle]] " << o.i;
      if (o.j >= 0) {
        os << " and [[particle]] " << o.j << " overlap by " << percent(o.ratio)
           << " of the smaller radius at t = 0, beyond the overlap guard (" << percent(limit)
           << ", a run stops there): " << o.what;
      } else if (o.ratio > 1e299) {
        os << ": " << o.what << "; place it inside";
      } else {
        os << " overlaps " << o.what.substr(0, o.what.find(';')) << " by " << percent(o.ratio)
           << " of its radius at t = 0, beyond the overlap guard (" << percent(limit) << ", a run stops there)"
           << o.what.substr(o.what.find(';'));
      }
      throw SceneError("particle[" + std::to_string(o.i) + "].position_m", os.str());
    }
    release_mps = std::max(release_mps, o.release_mps);
  }
  return release_mps;
}

// Stage 3. What the overlaps within the guard release must still be resolved by the step.
void check_release_resolved(World& w, const SimulationOptions& options, double release_mps) {
  const Model& m = w.model;
  const Particles& p = w.state.particles;
  if (!(release_mps > 0)) return;
  const TimeStepReport& ts = m.time_step;
  const double v_mps = ts.impact_speed_mps + release_mps;
  const std::size_t i_small = std::min_element(p.radius.begin(), p.radius.end()) - p.radius.begin();
  const CriticalTimeStep step =
      critical_time_step(ts.rayleigh_s, smallest_contacts(m, p.radius[i_small], p.mass[i_small]), v_mps);
  if (ts.dt_auto) {  // "auto" measured its dt at the impact speed: measure again at the faster one
    TimeStepReport faster = ts;
    pick_auto_time_step(m, p, faster, release_mps);
    if (m.dt_s <= faster.dt_s) return;
  } else if (m.dt_s <= step.critical_s) {
    return;
  }
  std::ostringstream os;
  os << "the overlaps of the particles as placed release up to " << number_text(release_mps)
     << " m/s; at " << number_text(v_mps) << " m/s the shortest Hertz contact lasts " << number_text(step.hertz_contact_s)
     << " s, too short for time.dt_s = " << number_text(m.dt_s) << " s (" << kStepsPerContact
     << " steps per contact, and the dashpot resolved); a safe choice is time.dt_s = "
     << number_text(auto_time_step_s(step.critical_s)) << ", or place the particles without overlap";
  if (!options.allow_unstable) throw StabilityError(os.str() + ", or pass --allow-unstable", 0, -1);
  w.state.warnings.push_back("running with an unstable time step: " + os.str());
}

// Stage 1. Too soft for the impacts: the guard would stop the run at the first hard impact.
void check_stiffness(World& w, const SimulationOptions& options, double v_mps, double release_mps) {
  const Model& m = w.model;
  const double limit = m.overlap_limit;
  const WorstImpact worst = worst_impact(w, v_mps);
  if (worst.ratio <= limit) return;
  const double target = kPreflightMargin * limit;
  const double modulus_factor = std::pow(worst.ratio / target, 2.5);  // overlap ~ E*^(-2/5)
  const double v_ok = v_mps * std::pow(target / worst.ratio, 1.25);   // overlap ~ v^(4/5)
  // the wall's E* depends on both moduli: scaling both scales it, the wall's alone may not suffice
  const std::string key = "material.youngs_modulus_pa";
  const double modulus = m.scene.material.youngs_modulus_pa;
  std::ostringstream os;
  os << key << " = " << number_text(modulus) << " Pa";
  if (worst.on_wall && !m.scene.wall.rigid) os << " (wall.youngs_modulus_pa = " << number_text(m.scene.wall.youngs_modulus_pa) << " Pa)";
  os << " is too soft for this scene's impacts: a " << mm_text(worst.diameter_m)
     << " particle meeting " << worst.partner << " at " << number_text(v_mps)
     << " m/s (the largest impact speed expected: the fall from the top of the bed plus twice the mesh's "
        "peak speed 2 pi F A";
  if (release_mps > 0) os << ", plus " << number_text(release_mps) << " m/s from the initial overlaps";
  os << ") would overlap by " << mm_text(worst.overlap_m) << ", " << percent(worst.ratio)
     << " of its radius, beyond the overlap guard (" << percent(limit) << ", a run stops there). " << key << " = "
     << number_text(nice_above(modulus * modulus_factor));
  if (!m.scene.wall.rigid)
    os << " and wall.youngs_modulus_pa = " << number_text(nice_above(m.scene.wall.youngs_modulus_pa * modulus_factor));
  os << ", or impacts below " << number_text(v_ok) << " m/s (a smaller vibration.amplitude_m or frequency_hz), "
     << "would keep it within " << percent(target);
  if (!options.allow_unstable) throw SceneError(key, os.str() + "; or pass --allow-unstable to run it anyway");
  w.state.warnings.push_back("contacts deeper than the overlap guard expected: " + os.str());
}

}  // namespace

TimeStepReport time_step_report(const Model& m, const Particles& p, double fall_height_m) {
  TimeStepReport ts;
  const Scene& sc = m.scene;
  double r_min = 1e300, v_max = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    r_min = std::min(r_min, p.radius[i]);
    v_max = std::max(v_max, std::sqrt(p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i]));
  }
  if (p.size() == 0) r_min = 0.5 * std::min(sc.particles.small_diameter_m, sc.particles.large_diameter_m);
  const double vib = 2 * M_PI * sc.vibration.frequency_hz * sc.vibration.amplitude_m;
  // worst case: a particle falling from the top of the bed meets the mesh moving up at full speed
  ts.impact_speed_mps = v_max + std::sqrt(2 * std::abs(m.g_mps2) * std::max(0.0, fall_height_m)) + 2 * vib;
  ts.impact_speed_mps = std::max(ts.impact_speed_mps, 0.01);
  ts.rayleigh_s = rayleigh_time_step_s(r_min, sc.material.density_kgpm3, sc.material.youngs_modulus_pa,
                                       sc.material.poisson_ratio);
  const double mass = sc.material.density_kgpm3 * (4.0 / 3.0) * M_PI * r_min * r_min * r_min;
  const CriticalTimeStep step = critical_time_step(ts.rayleigh_s, smallest_contacts(m, r_min, mass), ts.impact_speed_mps);
  ts.hertz_contact_s = step.hertz_contact_s;
  ts.dashpot_s = step.dashpot_s;
  ts.critical_s = step.critical_s;
  ts.dt_auto = sc.time.dt_auto;
  ts.dt_s = sc.time.dt_s;
  if (sc.time.dt_auto) pick_auto_time_step(m, p, ts);
  return ts;
}

std::string state_fault(const World& w) {
  const Model& m = w.model;
  const Particles& p = w.state.particles;
  const auto at = [&](std::size_t i) {
    return "particle id " + std::to_string(p.id[i]) + " at (" + number_text(p.x[i]) + ", " + number_text(p.y[i]) + ", " + number_text(p.z[i]) + ") m";
  };
  const double v_limit = m.time_step.impact_speed_mps;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double v2 = p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i];
    if (!std::isfinite(p.x[i] + p.y[i] + p.z[i]) || !std::isfinite(v2) ||
        !std::isfinite(p.wx[i] + p.wy[i] + p.wz[i]))
      return at(i) + ": a position or velocity is not finite";
    if (!(p.z[i] < m.domain_top_m && p.z[i] > m.domain_bottom_m)) return at(i) + ": outside the domain";
    if (!(v2 <= v_limit * v_limit))
      return at(i) + ": moves at " + number_text(std::sqrt(v2)) + " m/s, faster than any impact the scene expects (" +
             number_text(v_limit) + " m/s)";
  }
  Overlaps overlaps;
  overlaps.limit = m.overlap_limit;
  if (p.size() > 0) {
    pair_overlaps(w, overlaps);
    wall_overlaps(w, overlaps);
  }
  if (!overlaps.beyond.empty()) {
    const Overlap& o = overlaps.beyond.front();
    std::string text = at(o.i);
    if (o.j >= 0) return text + " overlaps particle id " + std::to_string(p.id[o.j]) + " by " + percent(o.ratio) +
                         " of the smaller radius, beyond the overlap guard (" + percent(m.overlap_limit) + ")";
    return text + ": " + (o.ratio > 1e299 ? o.what : o.what.substr(0, o.what.find(';')) + " overlapped by " + percent(o.ratio));
  }
  const EnergyLedger l = energy_ledger(w);
  if (!std::isfinite(l.kinetic_j + l.potential_j + l.elastic_j + l.initial_j + l.work_in_j + l.dissipated_j))
    return "the energy ledger is not finite";
  return {};
}

void preflight(World& w, const SimulationOptions& options) {
  if (w.state.particles.size() == 0) return;
  check_settling_possible(w);
  const double release_mps = check_placement(w);
  check_release_resolved(w, options, release_mps);
  check_stiffness(w, options, w.model.time_step.impact_speed_mps + release_mps, release_mps);
  note_size_classes(w);
}

}  // namespace sievelab
