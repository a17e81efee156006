#include "core/sim/diagnostics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "core/sim/bed_bottom.hpp"
#include "core/sim/world.hpp"

namespace sievelab {

void init_apertures(World& w) {
  State& s = w.state;
  const MeshGeometry& g = w.model.mesh;
  s.apertures.clear();
  s.pluggers.clear();
  s.aperture_lookup.clear();
  s.lookup_half = 0;
  if (g.kind == MeshKind::none || g.kind == MeshKind::floor || g.pitch_m <= 0) return;
  for (const ApertureIndex& a : countable_apertures(g)) {
    ApertureState st;
    st.index = a;
    st.centre_x_m = static_cast<float>(a.i * g.pitch_m);
    st.centre_y_m = static_cast<float>(a.j * g.pitch_m);
    s.apertures.push_back(st);
    s.pluggers.emplace_back();
    s.lookup_half = std::max({s.lookup_half, std::abs(a.i), std::abs(a.j)});
  }
  const int side = 2 * s.lookup_half + 1;
  s.aperture_lookup.assign(static_cast<std::size_t>(side * side), -1);
  for (std::size_t k = 0; k < s.apertures.size(); ++k) {
    const ApertureIndex a = s.apertures[k].index;
    s.aperture_lookup[(a.j + s.lookup_half) * side + (a.i + s.lookup_half)] = static_cast<int>(k);
  }
}

namespace {

// A plug begins: another particle (or the first) in aperture k, seen at this observation.
void start_plug(State& s, std::size_t k, std::uint32_t id) {
  ApertureState& a = s.apertures[k];
  a.blocked_since_s = s.t_s;
  ++s.plug_starts;
  std::vector<std::uint32_t>& ids = s.pluggers[k];  // sorted: distinct particles so far
  const auto at = std::lower_bound(ids.begin(), ids.end(), id);
  if (at == ids.end() || *at != id) ids.insert(at, id);
  a.distinct_plugs = static_cast<std::uint32_t>(ids.size());
}

}  // namespace

void update_blocking(World& w) {
  State& s = w.state;
  if (s.apertures.empty()) return;
  const Particles& p = s.particles;
  const MeshGeometry& g = w.model.mesh;
  const double zm = s.vibration.z_m();
  const double depth = kBlockingDepthFraction * (g.top_z_m - g.bottom_z_m);
  const int side = 2 * s.lookup_half + 1;
  std::vector<long> blocker(s.apertures.size(), -1);  // smallest id that blocks, for a fixed choice
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (2 * p.radius[i] < w.model.passing_diameter_m) continue;
    const ApertureIndex a = aperture_of(g, p.x[i], p.y[i]);
    if (std::abs(a.i) > s.lookup_half || std::abs(a.j) > s.lookup_half) continue;
    const int k = s.aperture_lookup[(a.j + s.lookup_half) * side + (a.i + s.lookup_half)];
    if (k < 0) continue;
    if (p.z[i] - p.radius[i] >= zm + aperture_top_z_m(g, a) - depth) continue;
    if (blocker[k] < 0 || p.id[i] < blocker[k]) blocker[k] = p.id[i];
  }
  for (std::size_t k = 0; k < s.apertures.size(); ++k) {
    ApertureState& a = s.apertures[k];
    if (blocker[k] < 0) {
      a.blocked = false;
      a.dwell_s = 0;
      continue;
    }
    const std::uint32_t id = static_cast<std::uint32_t>(blocker[k]);
    if (!a.blocked || a.particle_id != id) start_plug(s, k, id);
    a.blocked = true;
    a.particle_id = id;
    a.dwell_s = s.t_s - a.blocked_since_s;
    a.longest_dwell_s = std::max(a.longest_dwell_s, a.dwell_s);
  }
}

void observe_bed(World& w) {
  update_blocking(w);
  mark_small_reached(w);
}

Sample take_sample(World& w) {
  observe_bed(w);
  const State& s = w.state;
  const Particles& p = s.particles;
  const double top = s.vibration.z_m() + w.model.mesh.top_z_m;
  Sample out;
  out.t_s = s.t_s;
  out.residue = s.small_initial > 0
                    ? static_cast<double>(s.small_initial - s.small_sieved) / s.small_initial
                    : 0.0;
  int blocked = 0;
  for (const ApertureState& a : s.apertures) blocked += a.blocked;
  out.blocked_apertures = blocked;
  out.blocked_fraction = s.apertures.empty() ? 0.0 : static_cast<double>(blocked) / s.apertures.size();
  double vz_small = 0, vz_large = 0;
  int n_small = 0, n_large = 0, n_bottom = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.size_class[i] == SizeClass::small) {
      vz_small += p.vz[i];
      ++n_small;
      if (p.z[i] - top < w.model.large_diameter_m) ++n_bottom;
    } else {
      vz_large += p.vz[i];
      ++n_large;
    }
  }
  out.rel_velocity_mps = (n_small > 0 && n_large > 0) ? vz_large / n_large - vz_small / n_small : 0.0;
  out.small_bottom_fraction = n_small > 0 ? static_cast<double>(n_bottom) / n_small : 0.0;
  const SmallReached reached = small_reached_fractions(w);
  out.small_reached_bottom_fraction = reached.bottom;
  out.small_touched_mesh_fraction = reached.mesh;
  out.particles_left = static_cast<int>(p.size());
  return out;
}

}  // namespace sievelab
