// The guard in front of toml++ 3.3: the code points that make that version reach undefined
// behaviour reach it no more, and come back unchanged in what the loader returns.
#include <gtest/gtest.h>

#include "app/scene/scene_file.hpp"
#include "app/scene/toml_guard.hpp"

namespace sievelab {
namespace {

TEST(TomlGuard, MovesTheDangerousCodePointsOutOfTheBmpAndBack) {
  for (const char* text : {"\xc2\xa7", "\xc3\xa9", "\xcb\x9a", "\xcc\xaa", "\xcf\x80", "\xe3\x80\x81", "\xef\xb9\x90"}) {
    std::string out;
    ASSERT_FALSE(protect_toml_text(text, out));
    EXPECT_NE(out, text);
    EXPECT_EQ(static_cast<unsigned char>(out[0]), 0xF3u) << text;  // a 4-byte sequence, U+F0000 and up
    EXPECT_EQ(restore_toml_text(out), text);
  }
  // ASCII, U+00A0, U+2014 (a case toml++ handles), U+3000 and emoji pass as they are
  for (const char* text : {"a = 1", "\xc2\xa0", "\xe2\x80\x94", "\xe3\x80\x80", "\xf0\x9f\x99\x82"}) {
    std::string out;
    ASSERT_FALSE(protect_toml_text(text, out));
    EXPECT_EQ(out, text);
  }
}

TEST(TomlGuard, RefusesMalformedUtf8AndPrivateUse) {
  for (const char* bad : {"# \xff\n", "name = \"\xc0\xaf\"", "# \xed\xa0\x80", "name = \"\xe2\x82\"", "# \xf5\x80\x80\x80",
                          "# \xf3\xb0\x80\x80"}) {
    std::string out;
    EXPECT_TRUE(protect_toml_text(bad, out)) << bad;
  }
  std::string out;
  const auto p = protect_toml_text("a = 1\n\n# \xff", out);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->line, 3);
}

TEST(TomlGuard, TheFuzzersFindsAreRefusedCleanlyWithTheirLine) {
  // found by scene_parser_fuzz: U+02DA in a float; U+00E9 after a quote inside a number
  for (const char* text : {"[vibration]\namplitude_m = 1.\xcb\x9a-3\n", "[time]\ndt_s = 1e'www\xc3\xa9\n",
                           "s = \"\"\"\\\n\xc2\xa7\"\"\"\n" /* tomlplusplus #190 */}) {
    try {
      load_scene_text(text, "guard.toml");
      FAIL() << text;
    } catch (const SceneFileError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("guard.toml:", 0), 0u) << e.what();
    }
  }
}

TEST(TomlGuard, NonAsciiNamesAndCommentsLoadUnchanged) {
  const auto loaded = load_scene_text("# 5\xc2\xb0 tilt, \xcf\x80 r\xc2\xb2\nname = \"caf\xc3\xa9 \xc2\xa7 \xcf\x80\"\n", "guard.toml",
                                      {"particles.seed=3"});
  EXPECT_EQ(loaded.scene.name, "caf\xc3\xa9 \xc2\xa7 \xcf\x80");
  EXPECT_EQ(load_scene_text("", "guard.toml", {"name=caf\xc3\xa9"}).scene.name, "caf\xc3\xa9");
  // an unknown value is quoted back as it was written
  try {
    load_scene_text("[mesh]\nkind = \"w\xc3\xb6ven\"\n", "guard.toml");
    FAIL();
  } catch (const SceneFileError& e) {
    EXPECT_NE(std::string(e.what()).find("\"w\xc3\xb6ven\""), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sievelab
