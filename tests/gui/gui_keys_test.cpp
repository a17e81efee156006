// The key table that the handler, the F1 help and the scripted --press share: every chord
// is bound once, every action has a key, and the names the help shows parse back to the key.
#include "app/gui/gui_keys.hpp"

#include <set>
#include <utility>

#include <gtest/gtest.h>

namespace sievelab {
namespace {

TEST(GuiKeys, EveryChordOnceEveryActionBoundAndTheHelpNamesParse) {
  std::set<std::pair<int, int>> chords;
  std::set<int> actions;
  for (const KeyBinding& b : key_bindings()) {
    EXPECT_TRUE(chords.insert({b.key, b.mods}).second) << b.keys << " bound twice";
    actions.insert(static_cast<int>(b.action));
    const std::string name = std::string(b.keys) == "Esc" ? "escape" : b.keys;  // the parser takes any case
    int key = 0, mods = 0;
    ASSERT_TRUE(parse_key_chord(name, key, mods)) << b.keys;
    EXPECT_EQ(key, b.key) << b.keys;
    EXPECT_EQ(mods, b.mods) << b.keys;
    EXPECT_EQ(action_for(key, mods), b.action) << b.keys;
  }
  EXPECT_EQ(actions.size(), static_cast<std::size_t>(KeyAction::escape) + 1) << "an action without a key";
  int key = 0, mods = 0;
  EXPECT_FALSE(parse_key_chord("ctrl+nothing", key, mods));
  EXPECT_TRUE(parse_key_chord("ctrl+s", key, mods));
  EXPECT_FALSE(action_for(key, 0).has_value()) << "S alone does nothing; Ctrl+S is the screenshot";
}

}  // namespace
}  // namespace sievelab
