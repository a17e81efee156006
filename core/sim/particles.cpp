#include "core/sim/particles.hpp"

#include <algorithm>

namespace sievelab {

namespace {
template <class T>
void permute(std::vector<T>& v, const std::vector<std::uint32_t>& order, std::vector<T>& scratch) {
  scratch.resize(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) scratch[k] = v[order[k]];
  v.swap(scratch);
}
}  // namespace

void Particles::resize(std::size_t n) {
  for (auto* v : {&x, &y, &z, &vx, &vy, &vz, &wx, &wy, &wz, &fx, &fy, &fz, &tx, &ty, &tz, &radius,
                  &mass, &inv_mass, &inv_inertia, &work_in, &dissipated, &x0, &y0, &z0})
    v->resize(n, 0.0);
  id.resize(n, 0);
  size_class.resize(n, SizeClass::small);
  wall.resize(n * kWallSlots);
  wall_live.resize(n, 0);
}

void Particles::reorder(const std::vector<std::uint32_t>& order) {
  for (auto* v : {&x, &y, &z, &vx, &vy, &vz, &wx, &wy, &wz, &fx, &fy, &fz, &tx, &ty, &tz, &radius,
                  &mass, &inv_mass, &inv_inertia, &work_in, &dissipated, &x0, &y0, &z0})
    permute(*v, order, spare.real);
  permute(id, order, spare.ids);
  permute(size_class, order, spare.classes);
  spare.live.resize(order.size());
  for (std::size_t k = 0; k < order.size(); ++k)  // unknown (never set): assume all slots used
    spare.live[k] = order[k] < wall_live.size() ? wall_live[order[k]] : static_cast<std::uint8_t>(kWallSlots);
  wall_live.swap(spare.live);
  // the wall history in place: order extended to a permutation of all n (the dropped
  // particles last), applied cycle by cycle, then cut to the kept ones
  const std::size_t n = wall.size() / kWallSlots;
  std::vector<std::uint32_t>& perm = spare.perm;
  std::vector<std::uint8_t>& done = spare.done;
  done.assign(n, 0);
  perm.assign(order.begin(), order.end());
  for (std::uint32_t src : order) done[src] = 1;
  for (std::size_t k = 0; k < n; ++k)
    if (!done[k]) perm.push_back(static_cast<std::uint32_t>(k));
  std::fill(done.begin(), done.end(), 0);
  WallHistory held[kWallSlots];
  for (std::size_t start = 0; start < n; ++start) {
    if (done[start] || perm[start] == start) continue;
    std::copy_n(&wall[start * kWallSlots], kWallSlots, held);
    std::size_t k = start;
    for (;;) {
      done[k] = 1;
      const std::size_t src = perm[k];
      if (src == start) { std::copy_n(held, kWallSlots, &wall[k * kWallSlots]); break; }
      std::copy_n(&wall[src * kWallSlots], kWallSlots, &wall[k * kWallSlots]);
      k = src;
    }
  }
  wall.resize(order.size() * kWallSlots);
}

}  // namespace sievelab
