// assets/scenes/default.toml is the paper's default of DESIGN.md, key for key, and it is
// found by name as a preset.
#include <filesystem>

#include <gtest/gtest.h>

#include "app/scene/presets.hpp"
#include "app/scene/scene_file.hpp"
#include "app/scene/scene_keys.hpp"

namespace sievelab {
namespace {

namespace fs = std::filesystem;

const fs::path kDefault = fs::path(SIEVELAB_SOURCE_DIR) / "assets" / "scenes" / "default.toml";

TEST(DefaultScene, HoldsTheDesignTable) {
  const LoadedScene loaded = load_scene_file(kDefault);
  const Scene& s = loaded.scene;
  EXPECT_EQ(s.name, "default");
  EXPECT_EQ(s.time.dt_s, 1e-5);
  EXPECT_FALSE(s.time.dt_auto);
  EXPECT_EQ(s.time.duration_s, 2.0);
  EXPECT_EQ(s.output.every_s, 0.01);
  EXPECT_FALSE(s.output.particles);
  EXPECT_EQ(s.material.density_kgpm3, 2550.0);
  EXPECT_EQ(s.material.youngs_modulus_pa, 6.68e7);
  EXPECT_EQ(s.material.poisson_ratio, 0.3);
  EXPECT_EQ(s.wall.youngs_modulus_pa, 6.68e7);
  EXPECT_EQ(s.wall.poisson_ratio, 0.3);
  EXPECT_FALSE(s.wall.rigid);
  EXPECT_EQ(s.contact.friction_particle, 0.5);
  EXPECT_EQ(s.contact.friction_wall, 0.4663);
  EXPECT_EQ(s.contact.restitution_particle, 0.9);
  EXPECT_EQ(s.contact.restitution_wall, 0.9);
  EXPECT_EQ(s.gravity.g_mps2, 9.81);
  EXPECT_EQ(s.column.diameter_m, 0.20);
  EXPECT_EQ(s.column.height_m, 0.15);
  EXPECT_TRUE(s.column.enabled);
  EXPECT_EQ(s.mesh.kind, MeshKind::woven);
  EXPECT_EQ(s.mesh.aperture_m, 8.5e-3);
  EXPECT_EQ(s.mesh.wire_m, 2.125e-3);
  EXPECT_EQ(s.mesh.bead_diameter_m, 4.25e-3);
  EXPECT_EQ(s.vibration.frequency_hz, 28.0);
  EXPECT_EQ(s.vibration.amplitude_m, 1.5e-3);
  EXPECT_EQ(s.particles.seed, 1u);
  EXPECT_EQ(s.particles.arrangement, Arrangement::random);
  EXPECT_EQ(s.particles.small_diameter_m, 7.0e-3);
  EXPECT_EQ(s.particles.large_diameter_m, 10.5e-3);
  EXPECT_EQ(s.particles.small_count, 281);
  EXPECT_EQ(s.particles.large_count, 563);
  EXPECT_EQ(s.particles.small_count + s.particles.large_count, 844);
  EXPECT_TRUE(s.particles.settle);
  EXPECT_TRUE(s.particle.empty());
  EXPECT_TRUE(s.plane.empty());
}

TEST(DefaultScene, WritesEveryKeyAndAgreesWithTheSceneStruct) {
  // The file is the reference copy of the contract: each key is written (has a line), and the
  // core's Scene{} defaults say the same.
  const LoadedScene loaded = load_scene_file(kDefault);
  const Scene defaults;
  for (const SceneKey& key : scene_keys()) {
    EXPECT_TRUE(loaded.origins.count(key.path)) << key.path << " not in default.toml";
    EXPECT_TRUE(key.get(loaded.scene) == key.get(defaults)) << key.path;
  }
}

TEST(Presets, FindsDefaultByNameAndRefusesUnknownNames) {
  const auto found = find_preset("default");
  ASSERT_TRUE(found.has_value());
  EXPECT_TRUE(fs::equivalent(*found, kDefault));
  EXPECT_FALSE(find_preset("no_such_preset").has_value());
  EXPECT_FALSE(find_preset("../scenes/default").has_value());  // names, not paths
  EXPECT_TRUE(fs::equivalent(resolve_scene_argument("default"), kDefault));
  EXPECT_TRUE(fs::equivalent(resolve_scene_argument(kDefault.string()), kDefault));
  try {
    resolve_scene_argument("no_such_preset");
    FAIL();
  } catch (const SceneFileError& e) {
    EXPECT_NE(std::string(e.what()).find("presets: "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("default"), std::string::npos) << e.what();
  }
}

TEST(Presets, ListHasDefaultWithItsDescription) {
  bool seen = false;
  for (const Preset& p : list_presets())
    if (p.name == "default") {
      seen = true;
      EXPECT_NE(p.description.find("woven"), std::string::npos) << p.description;
    }
  EXPECT_TRUE(seen);
}

}  // namespace
}  // namespace sievelab

namespace sievelab {
namespace {

TEST(Presets, EveryPresetInTheSourceTreeIsAValidScene) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(SIEVELAB_SOURCE_DIR) / "assets" / "scenes")) {
    if (entry.path().extension() != ".toml") continue;
    ++count;
    EXPECT_NO_THROW(load_scene_file(entry.path())) << entry.path();
  }
  EXPECT_GE(count, 1);
}

}  // namespace
}  // namespace sievelab
