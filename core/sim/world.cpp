// From a scene to a model and an initial state.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/contact/restitution.hpp"
#include "core/contact/time_step.hpp"
#include "core/sim/bed.hpp"
#include "core/sim/diagnostics.hpp"
#include "core/sim/energy.hpp"
#include "core/sim/preflight.hpp"
#include "core/sim/world.hpp"

namespace sievelab {

namespace {

void add_particle(Particles& p, std::size_t i, std::uint32_t id, const Vec3& x, const Vec3& v,
                  const Vec3& w, double diameter_m, SizeClass cls, double density) {
  const double r = 0.5 * diameter_m;
  const double m = density * (4.0 / 3.0) * M_PI * r * r * r;
  p.x[i] = x.x(); p.y[i] = x.y(); p.z[i] = x.z();
  p.vx[i] = v.x(); p.vy[i] = v.y(); p.vz[i] = v.z();
  p.wx[i] = w.x(); p.wy[i] = w.y(); p.wz[i] = w.z();
  p.radius[i] = r;
  p.mass[i] = m;
  p.inv_mass[i] = 1.0 / m;
  p.inv_inertia[i] = 1.0 / (0.4 * m * r * r);
  p.id[i] = id;
  p.size_class[i] = cls;
}

// The critical step: Rayleigh of the smallest particle, Hertz duration of the shortest impact.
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
  // smallest pair, and the smallest particle on the sharpest wall feature (a wire or a bead)
  double feature_r = r_min;
  if (m.mesh.kind == MeshKind::woven) feature_r = 0.5 * m.mesh.wire_m;
  if (m.mesh.kind == MeshKind::bead) feature_r = 0.5 * m.mesh.bead_diameter_m;
  const double wall_r_eff = r_min * feature_r / (r_min + feature_r);
  const double t_pair = hertz_contact_duration_s(0.5 * mass, 0.5 * r_min, m.particle_law.e_star_pa, ts.impact_speed_mps);
  const double t_wall = hertz_contact_duration_s(mass, wall_r_eff, m.wall_law.e_star_pa, ts.impact_speed_mps);
  ts.hertz_contact_s = std::min(t_pair, t_wall);
  ts.dashpot_s = std::min(dashpot_time_step_s(m.particle_law.alpha, 0.5 * mass, 0.5 * r_min, m.particle_law.e_star_pa, ts.impact_speed_mps),
                          dashpot_time_step_s(m.wall_law.alpha, mass, wall_r_eff, m.wall_law.e_star_pa, ts.impact_speed_mps));
  ts.critical_s = std::min({kRayleighFraction * ts.rayleigh_s, ts.hertz_contact_s / kStepsPerContact, ts.dashpot_s});
  ts.dt_auto = sc.time.dt_auto;
  ts.dt_s = sc.time.dt_auto ? auto_time_step_s(ts.critical_s) : sc.time.dt_s;
  return ts;
}

// The contact laws (paper Eqs. 1-10): effective moduli and the damping of the restitution.
void set_contact_laws(Model& m, const Scene& scene) {
  const MaterialSection& mat = scene.material;
  const WallSection& wall = scene.wall;
  m.particle_law.e_star_pa = effective_youngs_modulus(mat.youngs_modulus_pa, mat.poisson_ratio,
                                                      mat.youngs_modulus_pa, mat.poisson_ratio, false);
  m.particle_law.g_star_pa = effective_shear_modulus(mat.youngs_modulus_pa, mat.poisson_ratio,
                                                     mat.youngs_modulus_pa, mat.poisson_ratio, false);
  m.particle_law.alpha = alpha_of_restitution(scene.contact.restitution_particle);
  m.particle_law.friction = scene.contact.friction_particle;
  m.wall_law.e_star_pa = effective_youngs_modulus(mat.youngs_modulus_pa, mat.poisson_ratio,
                                                  wall.youngs_modulus_pa, wall.poisson_ratio, wall.rigid);
  m.wall_law.g_star_pa = effective_shear_modulus(mat.youngs_modulus_pa, mat.poisson_ratio,
                                                 wall.youngs_modulus_pa, wall.poisson_ratio, wall.rigid);
  m.wall_law.alpha = alpha_of_restitution(scene.contact.restitution_wall);
  m.wall_law.friction = scene.contact.friction_wall;
}

// The column, the mesh, the plane walls and the shutter.
void set_walls(Model& m, const Scene& scene) {
  m.column = scene.column.enabled;
  m.column_radius_m = 0.5 * scene.column.diameter_m;
  m.mesh = make_mesh_geometry(scene.mesh, m.column_radius_m);
  m.passing_diameter_m = largest_passing_diameter_m(m.mesh);
  m.large_diameter_m = scene.particles.large_diameter_m;
  for (const PlaneWall& pw : scene.plane) {
    Plane pl;
    pl.point = Vec3(pw.point_m[0], pw.point_m[1], pw.point_m[2]);
    pl.normal = Vec3(pw.normal[0], pw.normal[1], pw.normal[2]);
    if (pl.normal.norm() == 0) throw SceneError("plane.normal", "a [[plane]] has a zero normal");
    pl.normal.normalize();
    m.planes.push_back(pl);
  }
  if (m.planes.size() > 16) throw SceneError("plane", "at most 16 [[plane]] walls are supported");
  // with no mesh the shutter stands where the mesh would be
  m.shutter_z_m = (std::isfinite(m.mesh.top_z_m) ? m.mesh.top_z_m : 0.0) + m.shutter_gap_m;
}

// The scene's explicit particles; returns the largest fall height above the mesh (or above the
// lowest particle when there is no mesh).
double place_explicit_bed(const Model& m, const Scene& scene, State& state) {
  Particles& p = state.particles;
  p.resize(scene.particle.size());
  for (std::size_t i = 0; i < scene.particle.size(); ++i) {
    const ExplicitParticle& e = scene.particle[i];
    // an explicit particle is "small" when it fits the aperture, for the residue
    const bool small = e.diameter_m < m.passing_diameter_m;
    add_particle(p, i, static_cast<std::uint32_t>(i), Vec3(e.position_m.data()), Vec3(e.velocity_mps.data()),
                 Vec3(e.angular_velocity_rps.data()), e.diameter_m, small ? SizeClass::small : SizeClass::large,
                 scene.material.density_kgpm3);
    if (small) ++state.small_initial;
  }
  double floor_z = std::isfinite(m.mesh.top_z_m) ? m.mesh.top_z_m : 1e300;
  if (!std::isfinite(m.mesh.top_z_m))
    for (const auto& e : scene.particle) floor_z = std::min(floor_z, e.position_m[2] - 0.5 * e.diameter_m);
  double fall_height = 0;
  for (const auto& e : scene.particle)
    fall_height = std::max(fall_height, e.position_m[2] - 0.5 * e.diameter_m - floor_z);
  return fall_height;
}

// The generated bed above the closed shutter (core/sim/bed.hpp); returns the largest fall
// height above the shutter.
double place_generated_bed(const Model& m, const Scene& scene, State& state) {
  Particles& p = state.particles;
  const double r_max = 0.5 * std::max(scene.particles.small_diameter_m, scene.particles.large_diameter_m);
  const double region = (m.column ? m.column_radius_m : 0.5 * ColumnSection{}.diameter_m) - 1.02 * r_max;
  if (region <= r_max)
    throw SceneError("column.diameter_m", "the column is too narrow for the particles");
  const double base = m.shutter_z_m + 1e-4;
  const auto bed = generate_bed(scene.particles, region, base);
  p.resize(bed.size());
  double fall_height = 0;
  for (std::size_t i = 0; i < bed.size(); ++i) {
    add_particle(p, i, static_cast<std::uint32_t>(i), Vec3(bed[i].x_m, bed[i].y_m, bed[i].z_m), Vec3::Zero(),
                 Vec3::Zero(), bed[i].diameter_m, bed[i].size_class, scene.material.density_kgpm3);
    fall_height = std::max(fall_height, bed[i].z_m - m.shutter_z_m);
    if (bed[i].size_class == SizeClass::small) ++state.small_initial;
  }
  if (scene.particles.settle) state.shutter_closed = true;
  return fall_height;
}

// The guards' domain: a particle above its top or below its bottom has left it.
void set_domain(Model& m, const Scene& scene, const Particles& p, double fall_height) {
  double z_top = scene.column.height_m, z_low = 0;
  for (std::size_t i = 0; i < p.size(); ++i) { z_top = std::max(z_top, p.z[i]); z_low = std::min(z_low, p.z[i]); }
  m.domain_top_m = z_top + 1.0 + fall_height;
  m.domain_bottom_m = z_low - 10.0;
}

// A dt above the critical step is refused (StabilityError) unless options allow it, then it
// is a warning.
void check_time_step(const Model& m, const Scene& scene, const SimulationOptions& options, State& state) {
  if (m.dt_s <= m.time_step.critical_s) return;
  std::ostringstream os;
  os << "time.dt_s = " << m.dt_s << " s is above the critical time step " << m.time_step.critical_s
     << " s (the smaller of " << kRayleighFraction << " x the Rayleigh step " << m.time_step.rayleigh_s
     << " s and the Hertz contact duration " << m.time_step.hertz_contact_s << " s / " << kStepsPerContact
     << " at the impact speed " << m.time_step.impact_speed_mps << " m/s";
  if (m.time_step.dashpot_s == m.time_step.critical_s)
    os << ", and the dashpot step " << m.time_step.dashpot_s << " s that resolves the damping of restitution "
       << std::min(scene.contact.restitution_particle, scene.contact.restitution_wall);
  os << "); a safe choice is time.dt_s = "
     << auto_time_step_s(m.time_step.critical_s) << " (or \"auto\")";
  if (!options.allow_unstable) throw StabilityError(os.str() + ", or pass --allow-unstable", 0, -1);
  state.warnings.push_back("running with an unstable time step: " + os.str());
}

}  // namespace

World::World(const Scene& scene, const SimulationOptions& options) {
  Model& m = model;
  m.scene = scene;
  m.g_mps2 = scene.gravity.g_mps2;
  set_contact_laws(m, scene);
  set_walls(m, scene);
  // particles: explicit ones, or the generated bed above the closed shutter
  const double fall_height =
      scene.particle.empty() ? place_generated_bed(m, scene, state) : place_explicit_bed(m, scene, state);
  set_domain(m, scene, state.particles, fall_height);

  m.time_step = time_step_report(m, state.particles, fall_height);
  m.dt_s = m.time_step.dt_s;
  check_time_step(m, scene, options, state);
  preflight(*this, options);  // refusals that name a cause and a setting that works
  start(options);
}

void World::start(const SimulationOptions& options) {
  pool = std::make_unique<ThreadPool>(options.threads);
  model.threads = pool->size();
  const Particles& p = state.particles;
  double r_min = 1e300;
  for (std::size_t i = 0; i < p.size(); ++i) r_min = std::min(r_min, p.radius[i]);
  state.neighbours.skin_m = p.size() ? 0.4 * r_min : 1e-3;
  state.alive.assign(p.size(), 1);
  rebuild_neighbours(*this);
  init_apertures(*this);
  Guard g;
  compute_forces(*this, g);
  if (!state.shutter_closed) {
    state.settled = true;
    state.vibration = Vibration::start(model.scene.vibration.frequency_hz, model.scene.vibration.amplitude_m);
    reset_energy_ledger(*this);
  }
}

}  // namespace sievelab
