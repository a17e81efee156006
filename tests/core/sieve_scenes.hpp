// Shared by the sieve tests (tests/core/sieve_*_test.cpp): a sieve at rest under gravity with
// explicit particles, and look-ups of a particle by id and of an aperture by index.
#pragma once
#include <cstdint>

#include "core/mesh/mesh.hpp"
#include "core/sim/simulation.hpp"
#include "core/sim/world.hpp"
#include "test_scenes.hpp"

namespace sievelab::test {

// A mesh of `kind` at rest under gravity, no column, the paper's materials; the bead mesh with
// the paper's 9.6 mm opening between chains of 4.25 mm beads (Shimosaka et al.).
inline Scene still_mesh(MeshKind kind) {
  Scene s = empty_scene();
  s.gravity.g_mps2 = 9.81;
  s.mesh.kind = kind;
  if (kind == MeshKind::bead) s.mesh.aperture_m = 9.6e-3;
  return s;
}

// The mesh geometry the simulation will build from s.
inline MeshGeometry geometry_of(const Scene& s) { return make_mesh_geometry(s.mesh, 0.5 * s.column.diameter_m); }

// Index of the particle with this id (particles are reordered by the neighbour list); size() if gone.
inline std::size_t index_of(const Particles& p, std::uint32_t id) {
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.id[i] == id) return i;
  return p.size();
}

// The countable aperture (i, j) of the blocking map, or nullptr.
inline const ApertureState* find_aperture(const Simulation& sim, int i, int j) {
  for (const ApertureState& a : sim.apertures())
    if (a.index.i == i && a.index.j == j) return &a;
  return nullptr;
}

}  // namespace sievelab::test
