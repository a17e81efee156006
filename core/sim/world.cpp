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
    // scaled first: a length whose square under- or overflows (1e-300, 1e300) is still a direction
    const double scale = pl.normal.cwiseAbs().maxCoeff();
    if (!(scale > 0) || !std::isfinite(scale))
      throw SceneError("plane[" + std::to_string(m.planes.size()) + "].normal", "a [[plane]] normal must be a non-zero finite vector");
    if (!std::isnormal(pl.normal.squaredNorm())) pl.normal /= scale;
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
double place_generated_bed(const Model& m, const Scene& scene, State& state,
                           const BedProgressCallback& on_bed_progress) {
  Particles& p = state.particles;
  const double r_max = 0.5 * std::max(scene.particles.small_diameter_m, scene.particles.large_diameter_m);
  const double region = (m.column ? m.column_radius_m : 0.5 * ColumnSection{}.diameter_m) - 1.02 * r_max;
  if (region <= r_max)
    throw SceneError("column.diameter_m", "the column is too narrow for the particles");
  const double base = m.shutter_z_m + 1e-4;
  const auto bed = generate_bed(scene.particles, region, base, on_bed_progress);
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
// is a warning. "auto" is bounded by its own measurement and the stability cap
// (core/contact/resolved_step.hpp): it may pass the t_Hertz / 20 that the critical step
// estimates for accuracy.
void check_time_step(const Model& m, const Scene& scene, const SimulationOptions& options, State& state) {
  if (m.dt_s <= m.time_step.critical_s || m.time_step.dt_auto) return;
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

World::World(const Scene& scene, const SimulationOptions& options, const BedProgressCallback& on_bed_progress) {
  Model& m = model;
  m.scene = scene;
  m.g_mps2 = scene.gravity.g_mps2;
  set_contact_laws(m, scene);
  set_walls(m, scene);
  // particles: explicit ones, or the generated bed above the closed shutter
  const double fall_height =
      scene.particle.empty() ? place_generated_bed(m, scene, state, on_bed_progress) : place_explicit_bed(m, scene, state);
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
