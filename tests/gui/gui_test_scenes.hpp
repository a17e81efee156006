// Small scenes for the window's tests: cheap to build and to step, so that a ThreadSanitizer
// build (5-15x slower) still runs many steps.
#pragma once
#include "core/model/scene.hpp"
#include "tests/core/test_scenes.hpp"

namespace sievelab::gui_test {

// One 20 mm sphere resting on a floor vibrating at 28 Hz, 1.5 mm, under gravity, no column:
// no settling (explicit particles), the mesh moves from the first step.
inline Scene one_ball_on_floor() {
  Scene s = test::empty_scene();
  s.name = "one ball";
  s.mesh.kind = MeshKind::floor;
  s.gravity.g_mps2 = 9.81;
  s.vibration = {28, 1.5e-3};
  s.output.every_s = 1e-3;
  s.particle.push_back(test::ball(0, 0, 0.0101, 0, 0, 0, 0.02));
  return s;
}

// A generated bed of 20 spheres in the column over the woven mesh, not settled (the shutter is
// open at t = 0): what the window runs, scaled down.
inline Scene small_bed() {
  Scene s;
  s.name = "small bed";
  s.particles.small_count = 12;
  s.particles.large_count = 8;
  s.particles.settle = false;
  s.output.every_s = 2e-3;
  return s;
}

}  // namespace sievelab::gui_test
