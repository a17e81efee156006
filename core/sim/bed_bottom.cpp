#include "core/sim/bed_bottom.hpp"

#include <algorithm>

#include "core/sim/world.hpp"

namespace sievelab {

namespace {

bool touches_mesh(const Particles& p, std::size_t i) {
  const std::size_t live = std::min<std::size_t>(p.wall_live[i], kWallSlots);
  for (std::size_t k = 0; k < live; ++k)
    if (p.wall[i * kWallSlots + k].key & kKeyMeshBit) return true;
  return false;
}

}  // namespace

void mark_small_reached(World& w) {
  State& s = w.state;
  const Particles& p = s.particles;
  const double top = s.vibration.z_m() + w.model.mesh.top_z_m;
  const bool has_mesh = w.model.mesh.kind != MeshKind::none;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.size_class[i] != SizeClass::small) continue;
    const std::uint32_t id = p.id[i];
    if (id >= s.small_reached.size()) s.small_reached.resize(id + 1, 0);
    std::uint8_t& flags = s.small_reached[id];
    if (has_mesh && p.z[i] - top < w.model.large_diameter_m) flags |= kReachedBottom;
    if (touches_mesh(p, i)) flags |= kTouchedMesh;
  }
}

SmallReached small_reached_fractions(const World& w) {
  const State& s = w.state;
  SmallReached out;
  if (s.small_initial <= 0) return out;
  const Particles& p = s.particles;
  int bottom = s.small_sieved, mesh = s.small_sieved;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.size_class[i] != SizeClass::small || p.id[i] >= s.small_reached.size()) continue;
    const std::uint8_t flags = s.small_reached[p.id[i]];
    bottom += (flags & kReachedBottom) != 0;
    mesh += (flags & kTouchedMesh) != 0;
  }
  out.bottom = static_cast<double>(bottom) / s.small_initial;
  out.mesh = static_cast<double>(mesh) / s.small_initial;
  return out;
}

BedBottomSummary summarise_bed_bottom(const std::vector<Sample>& curve) {
  BedBottomSummary out;
  if (curve.empty()) return out;
  out.small_reached_bottom_final = curve.back().small_reached_bottom_fraction;
  out.small_touched_mesh_final = curve.back().small_touched_mesh_fraction;
  const double span_s = curve.back().t_s - curve.front().t_s;
  if (!(span_s > 0)) {
    out.small_bottom_mean = curve.back().small_bottom_fraction;
    out.small_reached_bottom_mean = out.small_reached_bottom_final;
    out.small_touched_mesh_mean = out.small_touched_mesh_final;
    return out;
  }
  for (std::size_t k = 1; k < curve.size(); ++k) {
    const Sample &a = curve[k - 1], &b = curve[k];
    const double h = 0.5 * (b.t_s - a.t_s) / span_s;
    out.small_bottom_mean += h * (a.small_bottom_fraction + b.small_bottom_fraction);
    out.small_reached_bottom_mean += h * (a.small_reached_bottom_fraction + b.small_reached_bottom_fraction);
    out.small_touched_mesh_mean += h * (a.small_touched_mesh_fraction + b.small_touched_mesh_fraction);
  }
  return out;
}

}  // namespace sievelab
