// The [[particle]] entries read in batches (app/scene/entry_split.hpp): the cut follows TOML's
// tables exactly, keeps every line where it was, refuses what it cannot judge by lines; and a
// scene read in batches is the one, with the same problems at the same lines, that the text
// read as one document gives.
#include <algorithm>
#include <string>

#include <gtest/gtest.h>

#include "app/scene/entry_split.hpp"
#include "app/scene/scene_file.hpp"
#include "app/scene/scene_reader.hpp"

namespace sievelab {
namespace {

int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

std::string entry(int i, const char* diameter = nullptr) {
  const double x = -0.04 + 0.0001 * (i % 700), y = 0.0002 * (i / 700);
  return "[[particle]]\nposition_m = [" + std::to_string(x) + ", " + std::to_string(y) + ", 0.02]\n" +
         "diameter_m = " + (diameter ? std::string(diameter) : std::string("0.0005")) + "\n";
}

// A column wide enough for any of the entries below, `n` entries, `bad` (if >= 0) with a
// diameter out of range.
std::string bed(int n, int bad = -1) {
  std::string text = "name = \"batches\"\n[column]\ndiameter_m = 0.2\n";
  for (int i = 0; i < n; ++i) text += entry(i, i == bad ? "-1" : nullptr);
  return text;
}

TEST(EntrySplit, CutsAtTableHeadersOnlyAndKeepsTheLines) {
  const std::string text =
      "name = \"a [ # ]\"  # a string and a comment do not open an array\n"
      "[[particle]]\n"
      "position_m = [\n"
      "  0, 0,\n"
      "  0.01]\n"
      "diameter_m = 0.001\n"
      "[mesh]\n"
      "kind = 'plate'\n"
      "[[plane]]\n"
      "point_m = [0, 0, 0]\n"
      "normal = [\n"
      "[0], 0, 1]  # a line inside an array that starts with [ is not a header\n"
      "[[particle]]\n"
      "position_m = [0, 0, 0.02]\n"
      "diameter_m = 0.001";
  const auto split = split_entries(text, "particle", 256);
  ASSERT_TRUE(split);
  ASSERT_EQ(split->batches.size(), 2u);  // the [mesh] table between them ends the first run
  EXPECT_EQ(split->batches[0].first_line, 2);
  EXPECT_EQ(text.substr(split->batches[0].begin, split->batches[0].end - split->batches[0].begin),
            "[[particle]]\nposition_m = [\n  0, 0,\n  0.01]\ndiameter_m = 0.001\n");
  EXPECT_EQ(split->batches[1].first_line, 13);
  EXPECT_EQ(split->batches[1].end, text.size());
  EXPECT_EQ(lines(split->rest), lines(text));  // every line is still there, the entries empty
  EXPECT_NE(split->rest.find("[[plane]]\npoint_m"), std::string::npos);
  EXPECT_EQ(split->rest.find("particle"), std::string::npos);
}

TEST(EntrySplit, BatchesHoldAtMostTheirCount) {
  const std::string text = bed(600);
  const auto split = split_entries(text, "particle", 256);
  ASSERT_TRUE(split);
  ASSERT_EQ(split->batches.size(), 3u);
  EXPECT_EQ(split->batches[0].first_line, 4);
  EXPECT_EQ(split->batches[1].first_line, 4 + 3 * 256);
  EXPECT_EQ(split->batches[2].first_line, 4 + 3 * 512);
  EXPECT_EQ(split->batches[2].end, text.size());
}

TEST(EntrySplit, TextItCannotJudgeByLinesIsNotCut) {
  for (const std::string& text : {
           std::string("name = \"\"\"x\"\"\"\n") + entry(0),            // a multi-line string
           std::string("name = '''x'''\n") + entry(0),
           entry(0) + "[particle.extra]\nx = 1\n",                        // a table inside an entry
           entry(0) + "[[ particle . more ]]\nx = 1\n",
           entry(0) + "[\"column\"]\ndiameter_m = 0.2\n",                 // a quoted header key
           entry(0) + "[column\ndiameter_m = 0.2\n",                      // no closing bracket
       })
    EXPECT_FALSE(split_entries(text, "particle", 256)) << text;
}

TEST(EntrySplit, ABedReadInBatchesIsTheWholeTextsScene) {
  const std::string text = bed(600) + "[time]\nduration_s = 0.5\n" + entry(600);
  const LoadedScene batches = load_scene_text(text, "bed.toml");
  const LoadedScene whole = load_scene_text_whole(text, "bed.toml");
  ASSERT_EQ(batches.scene.particle.size(), 601u);
  EXPECT_EQ(scene_to_toml(batches.scene), scene_to_toml(whole.scene));
  for (const char* key : {"particle[0].position_m", "particle[255].diameter_m", "particle[256].position_m",
                          "particle[599].diameter_m", "particle[600].position_m", "particle", "time.duration_s",
                          "column.diameter_m", "particle[0].velocity_mps"})
    EXPECT_EQ(batches.where(key), whole.where(key)) << key;
  EXPECT_EQ(batches.where("particle[599].diameter_m"), "bed.toml:" + std::to_string(4 + 3 * 599 + 2));
  EXPECT_EQ(batches.where("particle[600].position_m"), "bed.toml:" + std::to_string(4 + 3 * 600 + 2 + 1));
}

std::string error_of(const std::string& text, bool in_batches = true) {
  try {
    if (in_batches) load_scene_text(text, "bed.toml");
    else load_scene_text_whole(text, "bed.toml");
  } catch (const SceneFileError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(EntrySplit, AProblemInALaterBatchIsNamedAsTheWholeTextNamesIt) {
  const std::string text = bed(600, 400);
  const std::string message = error_of(text);
  EXPECT_EQ(message, error_of(text, false));
  EXPECT_EQ(message.rfind("bed.toml:" + std::to_string(4 + 3 * 400 + 2) + ": particle[400].diameter_m: -1 is out of range", 0),
            0u)
      << message;
}

TEST(EntrySplit, ASyntaxErrorInABatchIsTheWholeTextsMessage) {
  std::string text = bed(600);
  text.insert(text.find("diameter_m", text.size() / 2), "oops ");  // a bare key with a space
  const std::string message = error_of(text);
  EXPECT_EQ(message, error_of(text, false));
  EXPECT_NE(message.find("TOML syntax error"), std::string::npos) << message;
}

TEST(EntrySplit, AKeyUnderTheEntriesNameOutsideThemIsTheWholeTextsError) {
  const std::string text = "particle.x = 1\n" + bed(3);
  EXPECT_EQ(error_of(text), error_of(text, false));
  EXPECT_NE(error_of(text), "(accepted)");
}

}  // namespace
}  // namespace sievelab
