// Malformed scenes and --set overrides: each is refused with one message that names the key,
// where it was written (file and line, or the --set argument) and what is allowed, and the
// command line turns it into exit status 2.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "app/commands/info_commands.hpp"
#include "app/commands/run_command.hpp"
#include "app/scene/scene_file.hpp"
#include "tests/app/temp_dir.hpp"

namespace sievelab {
namespace {

namespace fs = std::filesystem;

fs::path write_scene(const std::string& name, const std::string& text) {
  const fs::path path = test_temp_dir("scene_validation_test") / (name + ".toml");
  std::ofstream(path) << text;
  return path;
}

struct BadScene {
  std::string name;
  std::string toml;
  std::vector<std::string> sets;
  std::string key;                    // SceneFileError::key()
  int line;                           // 0: the message names the --set argument instead
  std::vector<std::string> mentions;  // the problem and the allowed range, in the message
};

// A valid base for the override cases (the bed fits: 0.39 L of glass in a 4.7 L column).
const char* kValid = "[time]\ndt_s = 1e-5\n";

const std::vector<BadScene> kBadScenes = {
    // unknown keys, with their suggestion
    {"unknown_key", "[mesh]\nkindd = \"woven\"\n", {}, "mesh.kindd", 2, {"unknown key", "did you mean mesh.kind?", "allowed in [mesh]: kind, aperture_m"}},
    {"unknown_section", "[time]\ndt_s = 1e-5\n[vibrations]\nfrequency_hz = 20\n", {}, "vibrations", 3, {"did you mean vibration?"}},
    {"key_in_wrong_place", "dt_s = 1e-5\n", {}, "dt_s", 1, {"did you mean time.dt_s?"}},
    {"unknown_particle_key", "[[particle]]\nposition_m = [0, 0, 0.05]\ndiameter_m = 0.01\nradius_m = 0.005\n", {}, "particle[0].radius_m", 4, {"unknown key"}},
    // wrong types
    {"dt_word", "[time]\ndt_s = \"fast\"\n", {}, "time.dt_s", 2, {"wrong type, got a string", "(0, 0.01] s", "\"auto\""}},
    {"count_float", "[particles]\nsmall_count = 281.5\n", {}, "particles.small_count", 2, {"wrong type, got a float", "an integer in [0, 10000000]"}},
    {"bool_number", "\n[output]\nparticles = 1\n", {}, "output.particles", 3, {"wrong type, got an integer", "true or false"}},
    {"section_not_table", "time = 3\n", {}, "time", 1, {"wrong type", "a table [time]"}},
    {"vector_short", "[[particle]]\nposition_m = [0, 0]\ndiameter_m = 0.01\n", {}, "particle[0].position_m", 2, {"wrong type", "an array of 3 numbers"}},
    {"name_number", "name = 3\n", {}, "name", 1, {"wrong type", "a string"}},
    // outside the physical range
    {"restitution", "[contact]\nrestitution_particle = 1.5\n", {}, "contact.restitution_particle", 2, {"1.5 is out of range", "(0, 1]"}},
    {"restitution_zero", "[contact]\nrestitution_wall = 0.0\n", {}, "contact.restitution_wall", 2, {"out of range", "(0, 1]"}},
    {"poisson_half", "[material]\npoisson_ratio = 0.5\n", {}, "material.poisson_ratio", 2, {"out of range", "[0, 0.5)"}},
    {"modulus_low", "[wall]\nyoungs_modulus_pa = 10\n", {}, "wall.youngs_modulus_pa", 2, {"out of range", "[1000, 1e+13] Pa"}},
    {"dt_large", "[time]\ndt_s = 0.5\n", {}, "time.dt_s", 2, {"0.5 is out of range", "(0, 0.01] s"}},
    {"count_negative", "[particles]\nlarge_count = -1\n", {}, "particles.large_count", 2, {"out of range"}},
    {"friction_high", "[contact]\nfriction_wall = 11\n", {}, "contact.friction_wall", 2, {"out of range", "[0, 10]"}},
    {"frequency_nan", "[vibration]\nfrequency_hz = nan\n", {}, "vibration.frequency_hz", 2, {"nan is out of range", "Hz"}},
    {"mesh_kind", "[mesh]\nkind = \"wovn\"\n", {}, "mesh.kind", 2, {"unknown value \"wovn\"", "did you mean woven?", "one of \"woven\", \"plate\""}},
    {"arrangement", "[particles]\narrangement = \"smalltop\"\n", {}, "particles.arrangement", 2, {"did you mean small_top?"}},
    {"particle_diameter", "[[particle]]\nposition_m = [0, 0, 0.05]\ndiameter_m = -0.01\n", {}, "particle[0].diameter_m", 3, {"out of range", "(0, 1] m"}},
    {"particle_missing_position", "\n[[particle]]\ndiameter_m = 0.01\n", {}, "particle[0].position_m", 2, {"missing"}},
    {"plane_zero_normal", "[[plane]]\npoint_m = [0, 0, 0]\nnormal = [0, 0, 0]\n", {}, "plane[0].normal", 3, {"no direction", "not all 0"}},
    // inconsistent scenes
    {"bed_too_big", "[particles]\nlarge_count = 100000\n", {}, "particles.large_count", 2, {"inconsistent scene", "random loose packing", "at most 4192 large"}},
    {"column_too_short", "[column]\nheight_m = 0.01\n", {}, "column.height_m", 2, {"inconsistent scene", "random loose packing"}},
    {"aperture_too_big", "[mesh]\naperture_m = 0.5\n", {}, "mesh.aperture_m", 2, {"inconsistent scene", "column.diameter_m / sqrt(2) = 0.1414"}},
    {"small_not_small", "[particles]\nsmall_diameter_m = 0.012\n", {}, "particles.small_diameter_m", 2, {"not below the large diameter", "less than particles.large_diameter_m = 0.0105 m"}},
    {"particle_outside_column", "[[particle]]\nposition_m = [0.2, 0, 0.05]\ndiameter_m = 0.01\n", {}, "particle[0].position_m", 2, {"outside the column"}},
    // syntax
    {"syntax", "[time\ndt_s = 1e-5\n", {}, "", 1, {"TOML syntax error"}},
    // overrides
    {"set_unknown", kValid, {"mesh.kindd=woven"}, "mesh.kindd", 0, {"unknown key", "did you mean mesh.kind?"}},
    {"set_wrong_type", kValid, {"time.dt_s=fast"}, "time.dt_s", 0, {"wrong type, got a string", "(0, 0.01] s"}},
    {"set_out_of_range", kValid, {"contact.restitution_wall=2"}, "contact.restitution_wall", 0, {"2 is out of range", "(0, 1]"}},
    {"set_inconsistent", kValid, {"particles.large_count=100000"}, "particles.large_count", 0, {"inconsistent scene"}},
    {"set_entry", kValid, {"particle.0.diameter_m=0.01"}, "particle.0.diameter_m", 0, {"[[particle]]", "not supported"}},
    {"set_no_value", kValid, {"vibration.frequency_hz"}, "", 0, {"expected section.key=value"}},
    {"set_second_bad", kValid, {"vibration.frequency_hz=36", "vibration.amplitude_m=1"}, "vibration.amplitude_m", 0, {"out of range", "[0, 0.1] m"}},
};

void PrintTo(const BadScene& c, std::ostream* out) { *out << c.name; }

class BadSceneTest : public ::testing::TestWithParam<BadScene> {};

TEST_P(BadSceneTest, RefusedWithKeyPlaceAndAllowedRange) {
  const BadScene& c = GetParam();
  const fs::path path = write_scene(c.name, c.toml);
  try {
    load_scene_file(path, c.sets);
    FAIL() << "accepted: " << c.name;
  } catch (const SceneFileError& e) {
    const std::string message = e.what();
    EXPECT_EQ(e.key(), c.key) << message;
    if (!c.key.empty()) {
      EXPECT_NE(message.find(c.key), std::string::npos) << message;
    }
    if (c.line > 0) {
      EXPECT_EQ(message.rfind(path.string() + ":" + std::to_string(c.line) + ": ", 0), 0u) << message;
      EXPECT_EQ(e.origin().line, c.line);
    } else {
      EXPECT_EQ(message.rfind("--set '" + c.sets.back() + "': ", 0), 0u) << message;
    }
    for (const std::string& m : c.mentions) EXPECT_NE(message.find(m), std::string::npos) << "no '" << m << "' in: " << message;
  }
  // The command line's verdict on the same input: bad input.
  EXPECT_EQ(check_command(path.string(), c.sets, false), kExitBadInput);
}

INSTANTIATE_TEST_SUITE_P(Table, BadSceneTest, ::testing::ValuesIn(kBadScenes),
                         [](const auto& info) { return info.param.name; });

TEST(SceneValidation, FirstProblemInFileOrderIsReportedWithTheCountOfOthers) {
  const fs::path path = write_scene("two_problems", "[vibration]\nfrequency_hz = -1\n[contact]\nfriction_wall = -1\n");
  try {
    load_scene_file(path);
    FAIL();
  } catch (const SceneFileError& e) {
    EXPECT_EQ(e.key(), "vibration.frequency_hz");
    EXPECT_NE(std::string(e.what()).find("[and 1 more problem(s)]"), std::string::npos) << e.what();
  }
}

TEST(SceneValidation, MissingFileIsBadInput) {
  EXPECT_THROW(load_scene_file("/nonexistent/scene.toml"), SceneFileError);
  EXPECT_EQ(check_command("/nonexistent/scene.toml", {}, false), kExitBadInput);
}

TEST(SceneOverrides, ValuesAreTomlOrBareWords) {
  const fs::path path = write_scene("overrides", kValid);
  const Scene s = load_scene_file(path, {"mesh.kind=plate", "particles.arrangement=\"small_top\"",
                                         "vibration.frequency_hz=36", "vibration.amplitude_m=7.5e-4",
                                         "output.particles=true", "particles.seed=42", "name=my run"})
                      .scene;
  EXPECT_EQ(s.mesh.kind, MeshKind::plate);
  EXPECT_EQ(s.particles.arrangement, Arrangement::small_top);
  EXPECT_EQ(s.vibration.frequency_hz, 36.0);  // an integer where a number is wanted
  EXPECT_EQ(s.vibration.amplitude_m, 7.5e-4);
  EXPECT_TRUE(s.output.particles);
  EXPECT_EQ(s.particles.seed, 42u);
  EXPECT_EQ(s.name, "my run");
}

TEST(SceneOverrides, LastWinsAndAutoDt) {
  const fs::path path = write_scene("overrides_last", kValid);
  const LoadedScene loaded = load_scene_file(path, {"time.dt_s=2e-6", "time.dt_s=auto"});
  EXPECT_TRUE(loaded.scene.time.dt_auto);
  EXPECT_EQ(loaded.where("time.dt_s"), "--set 'time.dt_s=auto'");
}

TEST(SceneOverrides, AnOverrideCanRepairTheFilesInconsistency) {
  // Consistency is judged on the scene that would run: the file's and the flags' values.
  const fs::path path = write_scene("repaired", "[particles]\nlarge_count = 100000\n");
  EXPECT_THROW(load_scene_file(path), SceneFileError);
  EXPECT_EQ(load_scene_file(path, {"particles.large_count=563"}).scene.particles.large_count, 563);
}

TEST(SceneOrigins, WhereNamesFileLineOrDefault) {
  const fs::path path = write_scene("origins", "name = \"x\"\n\n[mesh]\nkind = \"bead\"\n");
  const LoadedScene loaded = load_scene_file(path);
  EXPECT_EQ(loaded.where("mesh.kind"), path.string() + ":4");
  EXPECT_EQ(loaded.where("mesh.wire_m"), path.string() + " (mesh.wire_m not set: default)");
  EXPECT_EQ(loaded.scene.name, "x");
}

TEST(SceneOrigins, UnnamedSceneTakesTheFilesName) {
  EXPECT_EQ(load_scene_file(write_scene("fig6_woven", kValid)).scene.name, "fig6_woven");
}

}  // namespace
}  // namespace sievelab
