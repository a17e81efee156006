#include "core/sim/auto_step.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "core/contact/time_step.hpp"
#include "core/mesh/woven_mesh.hpp"
#include "core/sim/world.hpp"
#include "core/util/number_text.hpp"

namespace sievelab {

namespace {

struct Size {
  double radius_m, mass_kg;
};

// The smallest and the largest particle (one size when they are equal).
std::vector<Size> sizes(const Model& m, const Particles& p) {
  const Scene& sc = m.scene;
  auto sphere = [&](double r) { return Size{r, sc.material.density_kgpm3 * (4.0 / 3.0) * M_PI * r * r * r}; };
  if (p.size() == 0) {
    const double a = 0.5 * sc.particles.small_diameter_m, b = 0.5 * sc.particles.large_diameter_m;
    return a == b ? std::vector<Size>{sphere(a)} : std::vector<Size>{sphere(std::min(a, b)), sphere(std::max(a, b))};
  }
  const auto [lo, hi] = std::minmax_element(p.radius.begin(), p.radius.end());
  const Size s{*lo, p.mass[lo - p.radius.begin()]}, l{*hi, p.mass[hi - p.radius.begin()]};
  return *lo == *hi ? std::vector<Size>{s} : std::vector<Size>{s, l};
}

bool has_flat_wall(const Model& m) {
  return m.column || !m.planes.empty() || m.scene.particles.settle || m.mesh.kind == MeshKind::plate ||
         m.mesh.kind == MeshKind::floor;
}

}  // namespace

std::vector<SceneImpact> scene_impacts(const Model& m, const Particles& p, double v_mps) {
  const std::vector<Size> s = sizes(m, p);
  std::vector<SceneImpact> out;
  auto add = [&](const std::string& name, bool on_wall, double r_eff, double m_eff) {
    out.push_back({name, ImpactKind{on_wall ? m.wall_law : m.particle_law, r_eff, m_eff, v_mps, v_mps}, on_wall});
  };
  for (std::size_t a = 0; a < s.size(); ++a)
    for (std::size_t b = a; b < s.size(); ++b)
      add(mm_text(2 * s[a].radius_m) + " on " + mm_text(2 * s[b].radius_m), false,
          s[a].radius_m * s[b].radius_m / (s[a].radius_m + s[b].radius_m),
          s[a].mass_kg * s[b].mass_kg / (s[a].mass_kg + s[b].mass_kg));
  for (const Size& z : s) {
    const std::string d = mm_text(2 * z.radius_m);
    if (m.mesh.kind == MeshKind::woven)
      add(d + " on a wire of the mesh", true, sphere_wire_hertz_radius_m(z.radius_m, 0.5 * m.mesh.wire_m), z.mass_kg);
    if (m.mesh.kind == MeshKind::bead) {
      const double rb = 0.5 * m.mesh.bead_diameter_m;
      add(d + " on a bead of the mesh", true, z.radius_m * rb / (z.radius_m + rb), z.mass_kg);
    }
    if (has_flat_wall(m)) add(d + " on a flat wall", true, z.radius_m, z.mass_kg);
  }
  return out;
}

void pick_auto_time_step(const Model& m, const Particles& p, TimeStepReport& ts, double extra_speed_mps) {
  const double v_mps = ts.impact_speed_mps + extra_speed_mps;
  const std::vector<SceneImpact> impacts = scene_impacts(m, p, v_mps);
  const ResolvedStep pick = resolved_time_step(impacts, kRayleighFraction * ts.rayleigh_s);
  TimeStepReport::Auto& a = ts.auto_step;
  a.cap_s = pick.cap_s;
  a.restitution_error = pick.at_pick.restitution;
  a.duration_error = pick.at_pick.duration;
  a.tangential_error = pick.at_pick.tangential;
  a.margin_energy_error = pick.at_pick.margin_energy;
  a.binding = pick.binding;
  a.worst_kind = pick.at_pick.worst_kind;
  a.kinds = static_cast<int>(impacts.size());
  a.probe_steps = pick.probe_steps;
  ts.dt_s = pick.dt_s;
  if (pick.resolved) return;
  const bool on_wall = pick.failing_kind >= 0 && impacts[static_cast<std::size_t>(pick.failing_kind)].on_wall;
  const ContactLaw& law = on_wall ? m.wall_law : m.particle_law;
  const std::string key = law.alpha > 0 ? (on_wall ? "contact.restitution_wall" : "contact.restitution_particle") : "time.dt_s";
  std::ostringstream os;
  os.precision(3);
  os << "time.dt_s = \"auto\" finds no time step that resolves this scene's impacts at " << v_mps
     << " m/s: its smallest candidate (the shortest Hertz contact / " << static_cast<int>(kMaxStepsPerContact) << ") still leaves a "
     << pick.binding;
  if (key != "time.dt_s") os << "; a larger " << key << " (less damping) resolves in fewer steps";
  os << ", or set time.dt_s to a number (the critical step is " << ts.critical_s << " s)";
  throw SceneError(key, os.str());
}

}  // namespace sievelab
