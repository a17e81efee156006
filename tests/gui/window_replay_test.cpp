// The replay scrubber in the real window under Xvfb (scripted mode, --replay-check): the
// snapshot shown at t1 is written down, the run goes on, the replay bar's slider is moved back
// to t1 (the slider's own code path) and the snapshot then shown is written down, then End
// leaves the replay. The scrubbed one must be the one shown at t1, bit for bit, and the window
// must say it is replaying; after End it must show the live, later snapshot again.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/gui/window_test_support.hpp"

namespace sievelab {
namespace {

namespace fs = std::filesystem;
using namespace window_test;

// One block of app/gui/shown_dump.hpp's file.
struct Shown {
  std::string label, t_text;
  double t_s = 0;
  std::uint64_t step = 0;
  int replay = -1;
  std::vector<std::string> positions;  // "x y z" in hexadecimal floats: equal text, equal bits
};

std::vector<Shown> read_shown(const fs::path& path) {
  std::vector<Shown> out;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("snapshot ", 0) != 0) {
      if (!out.empty()) out.back().positions.push_back(line);
      continue;
    }
    Shown s;
    std::istringstream fields(line.substr(9));
    std::string field;
    fields >> s.label;
    while (fields >> field) {
      const std::string value = field.substr(field.find('=') + 1);
      if (field.rfind("t_s=", 0) == 0) s.t_text = value, s.t_s = std::stod(value);
      else if (field.rfind("step=", 0) == 0) s.step = std::stoull(value);
      else if (field.rfind("replay=", 0) == 0) s.replay = std::stoi(value);
    }
    out.push_back(std::move(s));
  }
  return out;
}

TEST(GuiWindowReplay, ScrubbingBackShowsTheSnapshotShownThenAndEndReturnsToTheLiveOne) {
  if (!have_display()) GTEST_SKIP() << "no display and no xvfb-run";
  const fs::path dir = fs::path(SIEVELAB_TEST_OUT_DIR) / "window_replay";
  fs::remove_all(dir);
  const double t1_s = 0.04, end_s = 0.12;
  // at most 1/20 of real time: the window sees (and its replay keeps) snapshots all along
  // the run, not just its end, however fast the machine
  const WindowRun run = run_window(dir, std::string(kSmallBed) + " --size 1024x768 --samples 0 --speed-limit 0.05"
                                            " --run-for 0.12 --replay-check 0.04,shown.txt");
  ASSERT_EQ(run.status, 0) << run.command << "\n" << run.output;
  const std::vector<Shown> shown = read_shown(dir / "shown.txt");
  ASSERT_EQ(shown.size(), 3u) << run.output;
  const Shown &mark = shown[0], &scrubbed = shown[1], &live = shown[2];
  EXPECT_EQ(mark.label, "mark");
  EXPECT_EQ(scrubbed.label, "scrubbed");
  EXPECT_EQ(live.label, "live");
  ASSERT_FALSE(mark.positions.empty());

  // t1: the first snapshot the replay kept at or after 0.04 s (it keeps one per 5 ms at most)
  EXPECT_EQ(mark.replay, 0);
  EXPECT_GE(mark.t_s, t1_s);
  EXPECT_LT(mark.t_s, end_s);
  // scrubbed back: the same snapshot, bit for bit, and the window in replay
  EXPECT_EQ(scrubbed.replay, 1);
  EXPECT_EQ(scrubbed.t_text, mark.t_text);
  EXPECT_EQ(scrubbed.step, mark.step);
  EXPECT_TRUE(scrubbed.positions == mark.positions) << "the scrubbed snapshot's positions differ from t1's";
  // End: live again, at the run's end (it paused there at 0.12 s, within half a step of 10 us)
  EXPECT_EQ(live.replay, 0);
  EXPECT_NEAR(live.t_s, end_s, 1e-5);
  EXPECT_GT(live.step, mark.step);
  // the spheres moved between t1 and the end, so the equality above is not of a bed at rest
  EXPECT_FALSE(live.positions == mark.positions);
}

}  // namespace
}  // namespace sievelab
