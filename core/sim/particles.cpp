#include "core/sim/particles.hpp"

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
  std::vector<WallHistory>& slots = spare.wall;
  slots.resize(order.size() * kWallSlots);
  for (std::size_t k = 0; k < order.size(); ++k)
    for (int s = 0; s < kWallSlots; ++s) slots[k * kWallSlots + s] = wall[order[k] * kWallSlots + s];
  wall.swap(slots);
}

}  // namespace sievelab
