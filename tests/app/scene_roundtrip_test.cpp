// save_scene / load_scene: a scene written and read back is the same scene, bit for bit,
// for every key, the explicit particles and planes, and awkward names.
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "app/scene/scene_file.hpp"
#include "app/scene/scene_keys.hpp"
#include "tests/app/temp_dir.hpp"

namespace sievelab {
namespace {

namespace fs = std::filesystem;

// A scene with no key at its default, and numbers that have no short decimal form.
Scene unusual_scene() {
  Scene s;
  s.name = "round \"trip\" \\ caf\xc3\xa9\n\ttab";
  s.time.dt_s = 0.1 * 3e-5;  // 3.0000000000000004e-06 in binary
  s.time.duration_s = 1.0 / 3.0;
  s.output.every_s = 0.0125;
  s.output.particles = true;
  s.material.density_kgpm3 = 2500.5;
  s.material.youngs_modulus_pa = 1.2345678901234567e9;
  s.material.poisson_ratio = 0.1 + 0.2;
  s.wall.youngs_modulus_pa = 2e11;
  s.wall.poisson_ratio = 0.28;
  s.wall.rigid = true;
  s.contact.friction_particle = 0.3;
  s.contact.friction_wall = 0.0;
  s.contact.restitution_particle = 0.1;
  s.contact.restitution_wall = 1.0;
  s.gravity.g_mps2 = 0.0;
  s.column.diameter_m = 0.3;
  s.column.height_m = 0.25;
  s.column.enabled = false;
  s.mesh.kind = MeshKind::bead;
  s.mesh.aperture_m = 9.6e-3;
  s.mesh.wire_m = 2e-3;
  s.mesh.bead_diameter_m = 4e-3;
  s.vibration.frequency_hz = 36;
  s.vibration.amplitude_m = 7.5e-4;
  s.particles.seed = 9007199254740993ull;  // 2^53 + 1: not a double, must stay an integer
  s.particles.arrangement = Arrangement::small_bottom;
  s.particles.small_diameter_m = 0.7 * 8.5e-3;
  s.particles.large_diameter_m = 1.3 * 8.5e-3;
  s.particles.small_count = 100;
  s.particles.large_count = 0;
  s.particles.settle = false;
  s.particle.push_back({{0.01, -0.02, 0.05}, {0, 0, -1.5}, {10, 0, -3.25}, 0.02});
  s.particle.push_back({{-0.0, 1e-9, 0.1}, {0.3, 0, 0}, {0, 0, 0}, 7e-3});
  s.plane.push_back({{0, 0, 0}, {0, std::sin(0.3), std::cos(0.3)}});
  return s;
}

void expect_same(const Scene& a, const Scene& b) {
  EXPECT_EQ(a.name, b.name);
  for (const SceneKey& key : scene_keys()) EXPECT_TRUE(key.get(a) == key.get(b)) << key.path;
  ASSERT_EQ(a.particle.size(), b.particle.size());
  for (std::size_t i = 0; i < a.particle.size(); ++i) {
    EXPECT_EQ(a.particle[i].position_m, b.particle[i].position_m);
    EXPECT_EQ(a.particle[i].velocity_mps, b.particle[i].velocity_mps);
    EXPECT_EQ(a.particle[i].angular_velocity_rps, b.particle[i].angular_velocity_rps);
    EXPECT_EQ(a.particle[i].diameter_m, b.particle[i].diameter_m);
  }
  ASSERT_EQ(a.plane.size(), b.plane.size());
  for (std::size_t i = 0; i < a.plane.size(); ++i) {
    EXPECT_EQ(a.plane[i].point_m, b.plane[i].point_m);
    EXPECT_EQ(a.plane[i].normal, b.plane[i].normal);
  }
}

TEST(SceneRoundTrip, SaveThenLoadGivesTheSameSceneBitForBit) {
  const Scene original = unusual_scene();
  const fs::path path = test_temp_dir("roundtrip_test") / "scene.toml";
  save_scene(original, path);
  const Scene loaded = load_scene_file(path).scene;
  expect_same(original, loaded);
  // the field the key table does not show directly
  EXPECT_EQ(loaded.time.dt_s, 0.1 * 3e-5);
  EXPECT_EQ(loaded.particles.seed, 9007199254740993ull);
  EXPECT_TRUE(std::signbit(loaded.particle[1].position_m[0]));  // -0 stays -0
  // and the text is a fixed point
  EXPECT_EQ(scene_to_toml(loaded), scene_to_toml(original));
}

TEST(SceneRoundTrip, AutoDtIsWrittenAsAuto) {
  Scene s;
  s.time.dt_auto = true;
  const std::string text = scene_to_toml(s);
  EXPECT_NE(text.find("dt_s = \"auto\""), std::string::npos) << text;
  EXPECT_TRUE(load_scene_text(text, "auto.toml").scene.time.dt_auto);
}

TEST(SceneRoundTrip, DefaultSceneIsWrittenWithEveryKey) {
  const std::string text = scene_to_toml(Scene{});
  for (const SceneKey& key : scene_keys()) {
    const std::string header = std::string("[").append(key.section()).append("]");
    const std::string line = std::string("\n").append(key.name()).append(" = ");
    EXPECT_NE(text.find(header), std::string::npos) << key.path;
    EXPECT_NE(text.find(line), std::string::npos) << key.path;
  }
}

}  // namespace
}  // namespace sievelab
