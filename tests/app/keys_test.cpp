// The key schema's helpers: ranges, edit distance and "did you mean".
#include <cmath>

#include <gtest/gtest.h>

#include "app/scene/scene_keys.hpp"

namespace sievelab {
namespace {

TEST(Range, OpenAndClosedEndsAndNaN) {
  const Range r{0, 1, true, false};
  EXPECT_FALSE(r.contains(0));
  EXPECT_TRUE(r.contains(1e-300));
  EXPECT_TRUE(r.contains(1));
  EXPECT_FALSE(r.contains(std::nextafter(1.0, 2.0)));
  EXPECT_FALSE(r.contains(NAN));
  EXPECT_FALSE(r.contains(INFINITY));
  EXPECT_EQ(r.describe(), "(0, 1]");
}

TEST(EditDistance, Levenshtein) {
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("mesh.kind", "mesh.kind"), 0u);
  EXPECT_EQ(edit_distance("mesh.kindd", "mesh.kind"), 1u);
}

TEST(Suggest, TyposAndMisplacedKeys) {
  const std::vector<std::string> keys{"time.dt_s", "time.duration_s", "mesh.kind", "mesh.wire_m"};
  EXPECT_EQ(suggest("mesh.knid", keys), "mesh.kind");
  EXPECT_EQ(suggest("dt_s", keys), "time.dt_s");           // right name, wrong section
  EXPECT_EQ(suggest("vibration.frequency", keys), "");     // nothing close: no guess
}

TEST(SceneKeys, EveryKeyHasAnAllowedRangeThatHoldsItsDefault) {
  const Scene defaults;
  for (const SceneKey& key : scene_keys()) {
    EXPECT_FALSE(describe_allowed(key).empty()) << key.path;
    const KeyValue v = key.get(defaults);
    if (const auto* d = std::get_if<double>(&v)) {
      EXPECT_TRUE(key.range.contains(*d)) << key.path;
    }
    if (const auto* i = std::get_if<std::int64_t>(&v)) {
      EXPECT_TRUE(key.range.contains(static_cast<double>(*i))) << key.path;
    }
    EXPECT_EQ(find_scene_key(key.path), &key);
  }
  EXPECT_EQ(find_scene_key("time.nope"), nullptr);
}

}  // namespace
}  // namespace sievelab
