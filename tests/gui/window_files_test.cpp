// The window's numbered files (screenshots, recordings) and its recent-files list.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "app/gui/numbered_file.hpp"
#include "app/gui/recent_files.hpp"

namespace sievelab {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("sievelab_window_files_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void touch(const fs::path& p) { std::ofstream(p) << "x"; }

TEST(NumberedFile, StartsAtOneAndGoesPastTheHighestExisting) {
  const fs::path dir = fresh_dir("numbered");
  EXPECT_EQ(next_numbered_path(dir, "sievelab-gui", ".png").filename(), "sievelab-gui-0001.png");
  touch(dir / "sievelab-gui-0001.png");
  touch(dir / "sievelab-gui-0003.png");
  touch(dir / "sievelab-gui-0007.mp4");  // a recording's number is taken too
  touch(dir / "other-0099.png");         // another stem is not
  EXPECT_EQ(next_numbered_path(dir, "sievelab-gui", ".png").filename(), "sievelab-gui-0008.png");
  fs::create_directories(dir / "sievelab-gui-0012");  // a PNG recording's folder
  EXPECT_EQ(next_numbered_path(dir, "sievelab-gui", "").filename(), "sievelab-gui-0013");
  fs::remove_all(dir);
}

TEST(RecentFiles, NewestFirstWithoutRepeatsAndKeptBetweenSessions) {
  const fs::path dir = fresh_dir("recent");
  const fs::path store = dir / "config" / "recent-scenes.txt";
  {
    RecentFiles recent(store, 3);
    for (const char* name : {"a.toml", "b.toml", "a.toml", "c.toml", "d.toml"}) recent.add((dir / name).string());
    ASSERT_EQ(recent.entries().size(), 3u);
    EXPECT_EQ(fs::path(recent.entries()[0]).filename(), "d.toml");
    EXPECT_EQ(fs::path(recent.entries()[1]).filename(), "c.toml");
    EXPECT_EQ(fs::path(recent.entries()[2]).filename(), "a.toml");
  }
  const RecentFiles reopened(store, 3);
  ASSERT_EQ(reopened.entries().size(), 3u);
  EXPECT_EQ(fs::path(reopened.entries()[0]).filename(), "d.toml");
  EXPECT_TRUE(fs::path(reopened.entries()[0]).is_absolute());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sievelab
