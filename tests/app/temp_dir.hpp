// A scratch folder per test process: several build trees may run app_tests at the same time.
#pragma once
#include <filesystem>
#include <string>

#include <unistd.h>

namespace sievelab {

inline std::filesystem::path test_temp_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("sievelab_" + name + "_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace sievelab
