// Particle state as structure of arrays: one array per quantity, all of length n (spaced in
// memory for the step's two cores, core/util/spaced_array.hpp).
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "core/sim/snapshot.hpp"
#include "core/util/spaced_array.hpp"

namespace sievelab {

// Tangential history of one particle-wall / particle-mesh contact.
struct WallHistory {
  std::uint64_t key = 0;   // 0: free slot; else which wall or mesh feature (see wall_key)
  double xi[3] = {0, 0, 0};
};
inline constexpr int kWallSlots = 8;  // contacts with walls and mesh one particle can remember

struct Particles {
  SpacedArray<double> x, y, z;          // position, m
  SpacedArray<double> vx, vy, vz;       // velocity, m/s
  SpacedArray<double> wx, wy, wz;       // angular velocity, rad/s
  SpacedArray<double> fx, fy, fz;       // force of the last evaluation, N
  SpacedArray<double> tx, ty, tz;       // torque of the last evaluation, N m
  SpacedArray<double> radius;           // m
  SpacedArray<double> mass;             // kg
  SpacedArray<double> inv_mass;         // 1/kg
  SpacedArray<double> inv_inertia;      // 1/(kg m^2), solid sphere 2/5 m r^2
  SpacedArray<double> work_in;          // J done on it by moving walls and mesh since t = 0
  SpacedArray<double> dissipated;       // J lost in its contacts since t = 0 (half of each pair's)
  SpacedArray<double> x0, y0, z0;       // position at the last neighbour-list build
  SpacedArray<std::uint32_t> id;        // stable id, 0..n0-1 in creation order
  SpacedArray<SizeClass> size_class;
  SpacedArray<WallHistory> wall;        // (n x kWallSlots)
  // (n) every used slot of particle i is below wall_live[i] (0: skip them); the step keeps the
  // used slots first and wall_live their count, anything else may leave holes below the bound
  SpacedArray<std::uint8_t> wall_live;

  // The arrays of doubles above, in one list (the order the state file stores them in):
  // resize, reorder and the state file walk it, so a new array of doubles is added here.
  template <class Self>
  static auto real_arrays(Self& p) {
    return std::array{&p.x,  &p.y,  &p.z,  &p.vx, &p.vy, &p.vz,     &p.wx,   &p.wy,       &p.wz,
                      &p.fx, &p.fy, &p.fz, &p.tx, &p.ty, &p.tz,     &p.radius, &p.mass,   &p.inv_mass,
                      &p.inv_inertia, &p.work_in, &p.dissipated, &p.x0, &p.y0, &p.z0};
  }

  std::size_t size() const { return x.size(); }
  void resize(std::size_t n);
  // Keeps the particles whose keep[i] is true, in the order given by order (a permutation of a
  // subset of indices): the neighbour list uses it to sort by cell and drop sieved particles.
  void reorder(const std::vector<std::uint32_t>& order);

  // work space of reorder; not part of the state
  struct Spare {
    std::vector<std::uint32_t> perm;
    std::vector<std::uint8_t> done;
    SpacedArray<double> gathered;  // one array of doubles, gathered into order, then swapped in
  } spare;
};

}  // namespace sievelab
