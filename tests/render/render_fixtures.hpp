// Snapshots built by hand for the render tests (no simulation involved): the paper's meshes,
// a bed of spheres laid in layers, apertures from the lattice.
#pragma once
#include <cmath>
#include <cstdint>
#include <random>

#include "core/mesh/mesh.hpp"
#include "core/model/scene.hpp"
#include "core/sim/snapshot.hpp"

namespace sievelab::test {

inline MeshGeometry paper_mesh(MeshKind kind, double column_radius_m = 0.1) {
  MeshSection section;  // the paper's defaults: w = 8.5 mm, d_m = 2.125 mm
  section.kind = kind;
  return make_mesh_geometry(section, column_radius_m);
}

// Nothing at all: no particles, no mesh, no column.
inline Snapshot empty_snapshot() {
  Snapshot s;
  s.mesh.kind = MeshKind::none;
  s.mesh.top_z_m = s.mesh.bottom_z_m = -INFINITY;  // as make_mesh_geometry gives kind none
  s.column_enabled = false;
  return s;
}

inline void add_particle(Snapshot& s, float x, float y, float z, float radius_m, SizeClass size, float speed = 0) {
  s.x_m.push_back(x);
  s.y_m.push_back(y);
  s.z_m.push_back(z);
  s.radius_m.push_back(radius_m);
  s.speed_mps.push_back(speed);
  s.size_class.push_back(size);
  s.id.push_back(static_cast<std::uint32_t>(s.id.size()));
}

// Every countable aperture of the snapshot's mesh, unblocked.
inline void add_apertures(Snapshot& s) {
  for (ApertureIndex a : countable_apertures(s.mesh)) {
    ApertureState state;
    state.index = a;
    state.centre_x_m = static_cast<float>(a.i * s.mesh.pitch_m);
    state.centre_y_m = static_cast<float>(a.j * s.mesh.pitch_m);
    s.apertures.push_back(state);
  }
}

// The paper's bed (281 small 7 mm, 563 large 10.5 mm spheres, shuffled) laid on a square grid
// of large-diameter cells in layers over the woven mesh inside the 0.2 m column: no two
// spheres overlap. Speeds are arbitrary but fixed.
inline Snapshot paper_bed_snapshot(int small_count = 281, int large_count = 563, std::uint32_t seed = 7) {
  Snapshot s;
  s.t_s = 0.5;
  s.mesh = paper_mesh(MeshKind::woven);
  s.mesh_z_m = 1.0e-3;
  add_apertures(s);
  std::mt19937 rng(seed);
  std::vector<SizeClass> sizes(static_cast<std::size_t>(small_count), SizeClass::small);
  sizes.insert(sizes.end(), static_cast<std::size_t>(large_count), SizeClass::large);
  std::shuffle(sizes.begin(), sizes.end(), rng);
  std::uniform_real_distribution<float> jitter(-0.4e-3f, 0.4e-3f), speed(0.0f, 0.4f);
  const float cell = 10.6e-3f, inner = 0.1f - cell / 2;
  std::size_t next = 0;
  for (int layer = 0; next < sizes.size(); ++layer) {
    for (int i = -10; i <= 10 && next < sizes.size(); ++i) {
      for (int j = -10; j <= 10 && next < sizes.size(); ++j) {
        const float x = i * cell + (layer % 2) * cell / 2, y = j * cell + (layer % 2) * cell / 2;
        if (std::hypot(x, y) > inner) continue;
        const float r = sizes[next] == SizeClass::small ? 3.5e-3f : 5.25e-3f;
        const float z = static_cast<float>(s.mesh.top_z_m + s.mesh_z_m) + cell / 2 + layer * cell;
        add_particle(s, x + jitter(rng), y + jitter(rng), z, r, sizes[next], speed(rng));
        ++next;
      }
    }
  }
  return s;
}

}  // namespace sievelab::test
