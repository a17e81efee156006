// Small scenes shared by the core tests: explicit particles, no column, no mesh, no gravity
// unless a test asks for them.
#pragma once
#include "core/model/scene.hpp"

namespace sievelab::test {

inline Scene empty_scene() {
  Scene s;
  s.name = "test";
  s.column.enabled = false;
  s.mesh.kind = MeshKind::none;
  s.gravity.g_mps2 = 0;
  s.vibration.amplitude_m = 0;
  s.particles.small_count = 0;
  s.particles.large_count = 0;
  return s;
}

// 180 spheres of the paper's two sizes (60 small, 120 large) generated in a narrow column,
// settled on the shutter over the mesh kind given.
inline Scene small_bed(MeshKind kind) {
  Scene s;
  s.name = "hash";
  s.mesh.kind = kind;
  s.column.diameter_m = 0.08;
  s.particles.small_count = 60;
  s.particles.large_count = 120;
  s.particles.seed = 7;
  return s;
}

inline ExplicitParticle ball(double x, double y, double z, double vx, double vy, double vz, double d) {
  ExplicitParticle p;
  p.position_m = {x, y, z};
  p.velocity_mps = {vx, vy, vz};
  p.diameter_m = d;
  return p;
}

}  // namespace sievelab::test
