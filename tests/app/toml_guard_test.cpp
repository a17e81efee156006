// The guard in front of toml++ 3.3: the inputs that make that version reach undefined
// behaviour are refused with a line number; ordinary scene text (non-ASCII in strings and
// comments included) passes.
#include <gtest/gtest.h>

#include "app/scene_file.hpp"
#include "app/toml_guard.hpp"

namespace sievelab {
namespace {

TEST(TomlGuard, RefusesTheInputsThatReachUnreachableInToml33) {
  // found by scene_parser_fuzz: U+02DA inside a float
  auto p = find_unsafe_toml_text("[vibration]\namplitude_m = 1.\xcb\x9a-3\n");
  ASSERT_TRUE(p);
  EXPECT_EQ(p->line, 2);
  EXPECT_NE(p->what.find("outside a string or comment"), std::string::npos);
  // tomlplusplus #190: a line-ending backslash, then U+00A7
  p = find_unsafe_toml_text("s = \"\"\"\\\n\xc2\xa7\"\"\"\n");
  ASSERT_TRUE(p);
  EXPECT_NE(p->what.find("line-ending backslash"), std::string::npos);
  // tomlplusplus #295: U+032A alone
  EXPECT_TRUE(find_unsafe_toml_text("\xcc\xaa"));
}

TEST(TomlGuard, RefusesMalformedUtf8) {
  for (const char* bad : {"# \xff\n", "name = \"\xc0\xaf\"", "# \xed\xa0\x80", "name = \"\xe2\x82\"", "# \xf5\x80\x80\x80"})
    EXPECT_TRUE(find_unsafe_toml_text(bad)) << bad;
}

TEST(TomlGuard, PassesNonAsciiInStringsAndComments) {
  for (const char* good : {"name = \"caf\xc3\xa9\"  # 5\xc2\xb0 tilt, \xc3\x97 2\n",
                           "name = 'caf\xc3\xa9'\n", "s = '''\n\xc2\xa7\n'''\n", "s = \"\"\"\n\xc2\xa7\\\"\xc2\xa7\"\"\"\n",
                           "s = \"\\\"\xc2\xa7\"\n", "\"k\xc3\xa9y\" = 1\n", "s = \"\"\"\\\n   x\xc2\xa7\"\"\"\n"})
    EXPECT_FALSE(find_unsafe_toml_text(good)) << good;
}

TEST(TomlGuard, LoaderReportsTheLine) {
  try {
    load_scene_text("[time]\ndt_s = 1e-5\n[mesh]\nkind = woven\xc2\xa7\n", "guard.toml");
    FAIL();
  } catch (const SceneFileError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("guard.toml:4: ", 0), 0u) << e.what();
  }
  // a --set value that is not safe TOML is taken as a word
  EXPECT_EQ(load_scene_text("", "guard.toml", {"name=caf\xc3\xa9"}).scene.name, "caf\xc3\xa9");
}

}  // namespace
}  // namespace sievelab
