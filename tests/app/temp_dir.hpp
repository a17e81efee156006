// A scratch folder per test process: several build trees may run app_tests at the same time.
// Every folder handed out is removed when the process exits, passed or failed, so a test run
// leaves nothing behind in the system's temporary directory.
#pragma once
#include <filesystem>
#include <set>
#include <string>
#include <system_error>

#include <unistd.h>

namespace sievelab {

class TestTempDirs {
 public:
  static TestTempDirs& instance() {
    static TestTempDirs dirs;
    return dirs;
  }
  void add(const std::filesystem::path& dir) { dirs_.insert(dir); }
  ~TestTempDirs() {
    for (const auto& dir : dirs_) {
      std::error_code ignored;  // a folder a test already removed is fine
      std::filesystem::remove_all(dir, ignored);
    }
  }

 private:
  std::set<std::filesystem::path> dirs_;
};

inline std::filesystem::path test_temp_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("sievelab_" + name + "_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  TestTempDirs::instance().add(dir);
  return dir;
}

}  // namespace sievelab
