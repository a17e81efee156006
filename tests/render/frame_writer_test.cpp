// Frame writing: numbered PNGs on the simulated-time grid, the ffmpeg pipe, and that writing
// frames leaves a simulation bit-identical to one run without them.
#include "render/frame_writer.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "core/sim/simulation.hpp"
#include "render/image.hpp"
#include "tests/render/render_fixtures.hpp"

namespace sievelab {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("sievelab_frames_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

TEST(FrameSize, ParsesWidthByHeight) {
  int w = 0, h = 0;
  EXPECT_TRUE(parse_frame_size("1280x720", w, h));
  EXPECT_EQ(w, 1280);
  EXPECT_EQ(h, 720);
  for (const char* bad : {"1280", "x720", "1280x", "0x10", "12a0x720", "1280x720x3", "99999x10", "-5x5"}) {
    EXPECT_FALSE(parse_frame_size(bad, w, h)) << bad;
  }
}

TEST(FrameWriter, WritesNumberedFramesOnTheSimulatedTimeGrid) {
  FrameSettings settings;
  settings.directory = fresh_dir("grid").string();
  settings.every_s = 0.02;
  settings.width_px = 96;
  settings.height_px = 64;
  settings.view = ViewPreset::top;
  std::string error;
  auto frames = FrameWriter::open(settings, &error);
  ASSERT_TRUE(frames) << error;
  Snapshot s = test::paper_bed_snapshot(5, 5);
  // Snapshots every 5 ms with the rounding of t = n dt: frames at 0, 0.02, ..., 0.1.
  for (int n = 0; n <= 20; ++n) {
    s.t_s = n * 0.005 * (1 + 1e-12 * (n % 3 - 1));
    if (frames->due(s.t_s)) {
      ASSERT_TRUE(frames->write(s, &error)) << error;
    }
  }
  EXPECT_EQ(frames->frames_written(), 6);
  for (int k = 0; k < 6; ++k) {
    RgbaImage image;
    ASSERT_TRUE(read_png(frames->frame_path(k), image)) << frames->frame_path(k);
    EXPECT_EQ(image.width, 96);
    EXPECT_EQ(image.height, 64);
  }
  EXPECT_EQ(fs::path(frames->frame_path(5)).filename(), "frame_000005.png");
  EXPECT_FALSE(fs::exists(frames->frame_path(6)));
  fs::remove_all(settings.directory);
}

TEST(FrameWriter, SkipsToTheNextGridTimeAfterAGap) {
  FrameSettings settings;
  settings.directory = fresh_dir("gap").string();
  settings.every_s = 0.02;
  settings.width_px = settings.height_px = 16;
  auto frames = FrameWriter::open(settings);
  ASSERT_TRUE(frames);
  Snapshot s = test::empty_snapshot();
  ASSERT_TRUE(frames->due(0.101));  // the first offer is always taken
  s.t_s = 0.101;
  ASSERT_TRUE(frames->write(s));
  EXPECT_FALSE(frames->due(0.119));
  s.t_s = 0.175;  // past 0.12, 0.14, 0.16: one frame, then the next one at 0.18
  ASSERT_TRUE(frames->due(s.t_s));
  ASSERT_TRUE(frames->write(s));
  EXPECT_FALSE(frames->due(0.179));
  EXPECT_TRUE(frames->due(0.18));
  fs::remove_all(settings.directory);
}

// Sets PATH for the scope of a test.
struct ScopedPath {
  explicit ScopedPath(const std::string& path) : old(std::getenv("PATH") ? std::getenv("PATH") : "") {
    ::setenv("PATH", path.c_str(), 1);
  }
  ~ScopedPath() { ::setenv("PATH", old.c_str(), 1); }
  std::string old;
};

TEST(FrameWriter, PipesEveryFrameToFfmpeg) {
  // A stand-in ffmpeg that stores what it is given: its arguments and the raw frames.
  const fs::path bin = fresh_dir("fake_ffmpeg");
  fs::create_directories(bin);
  {
    std::ofstream script(bin / "ffmpeg");
    script << "#!/bin/sh\nout=\"\"\nfor a in \"$@\"; do out=\"$a\"; done\necho \"$@\" > \"$out.args\"\ncat > \"$out\"\n";
  }
  fs::permissions(bin / "ffmpeg", fs::perms::owner_all);
  const ScopedPath path(bin.string() + ":/usr/bin:/bin");
  FrameSettings settings;
  settings.directory = (bin / "frames").string();
  settings.every_s = 0;
  settings.width_px = 40;
  settings.height_px = 30;
  settings.video_path = (bin / "it's a run.mp4").string();  // a quote in the name survives
  std::string error;
  auto frames = FrameWriter::open(settings, &error);
  ASSERT_TRUE(frames) << error;
  Snapshot s = test::paper_bed_snapshot(3, 3);
  for (int n = 0; n < 3; ++n) ASSERT_TRUE(frames->write(s, &error)) << error;
  ASSERT_TRUE(frames->finish(&error)) << error;
  EXPECT_EQ(fs::file_size(settings.video_path), 3u * 40 * 30 * 4) << "three raw RGBA frames";
  std::ifstream args(settings.video_path + ".args");
  std::string line;
  std::getline(args, line);
  EXPECT_NE(line.find("-pix_fmt rgba -s 40x30"), std::string::npos) << line;
  fs::remove_all(bin);
}

TEST(FrameWriter, VideoWithoutFfmpegIsAnErrorThatSaysSo) {
  const fs::path empty = fresh_dir("no_ffmpeg");
  fs::create_directories(empty);
  const ScopedPath path(empty.string());
  FrameSettings settings;
  settings.directory = (empty / "frames").string();
  settings.video_path = (empty / "run.mp4").string();
  std::string error;
  EXPECT_FALSE(FrameWriter::open(settings, &error));
  EXPECT_NE(error.find("ffmpeg"), std::string::npos) << error;
  fs::remove_all(empty);
}

// A dozen spheres, 12 mm apart, falling onto the woven mesh: within the 4 ms run they hit it,
// so that contact forces (the part a disturbance would change) are in play.
Scene small_drop_scene() {
  Scene scene;
  scene.time.dt_s = 1e-5;
  for (int k = 0; k < 12; ++k) {
    ExplicitParticle p;
    p.diameter_m = k % 2 ? 10.5e-3 : 7e-3;
    // Lowest point 0.6 mm above the mesh top (2.125 mm), which rises to meet them.
    p.position_m = {-0.066 + 0.012 * k, 0.004 * (k % 3), 0.5 * p.diameter_m + 2.7e-3};
    p.velocity_mps = {0.1 * (k % 2), 0, -0.3};
    scene.particle.push_back(p);
  }
  return scene;
}

TEST(FrameWriter, WritingFramesLeavesTheSimulationBitIdentical) {
  SimulationOptions options;
  options.threads = 1;
  Simulation plain(small_drop_scene(), options), filmed(small_drop_scene(), options);
  FrameSettings settings;
  settings.directory = fresh_dir("identical").string();
  settings.every_s = 0.0005;
  settings.width_px = 64;
  settings.height_px = 48;
  auto frames = FrameWriter::open(settings);
  ASSERT_TRUE(frames);
  for (int n = 0; n < 400; ++n) {
    plain.step();
    filmed.step();
    if (n % 25 == 0) {  // both sample alike; only one is filmed
      plain.sample();
      filmed.sample();
      const Snapshot snapshot = filmed.snapshot();
      if (frames->due(snapshot.t_s)) {
        ASSERT_TRUE(frames->write(snapshot));
      }
    }
  }
  EXPECT_GE(frames->frames_written(), 7);
  // Free fall alone would leave every sphere below -0.3 m/s: some must have hit the mesh.
  double fastest_up_mps = -1;
  for (const Simulation::ParticleRow& row : filmed.particle_rows()) fastest_up_mps = std::max(fastest_up_mps, row.vz_mps);
  EXPECT_GT(fastest_up_mps, -0.25) << "no contact happened; the test would prove little";
  EXPECT_EQ(plain.state_hash(), filmed.state_hash());
  EXPECT_EQ(plain.time_s(), filmed.time_s());
  fs::remove_all(settings.directory);
}

}  // namespace
}  // namespace sievelab
