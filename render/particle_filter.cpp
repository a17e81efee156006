#include "render/particle_filter.hpp"

#include "core/sim/snapshot.hpp"
#include "render/snapshot_renderer.hpp"

namespace sievelab {

bool particle_drawn(const Snapshot& s, const RenderOptions& o, std::size_t i) {
  if (!o.show_particles) return false;
  const bool small = i < s.size_class.size() && s.size_class[i] == SizeClass::small;
  if (!(small ? o.show_small : o.show_large)) return false;
  return i < s.y_m.size() && s.y_m[i] <= o.cut_y_max_m;
}

bool particle_plugs(const Snapshot& s, std::size_t i) {
  if (i >= s.id.size()) return false;
  // a few hundred apertures: a scan per sphere costs less than drawing it
  for (const ApertureState& a : s.apertures)
    if (a.blocked && a.particle_id == s.id[i]) return true;
  return false;
}

}  // namespace sievelab
