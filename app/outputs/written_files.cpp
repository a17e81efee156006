#include "app/outputs/written_files.hpp"

#include <cstdio>

namespace sievelab {

namespace fs = std::filesystem;

namespace {

std::string size_text(std::uintmax_t bytes) {
  char text[32];
  if (bytes < 10'000) std::snprintf(text, sizeof text, "%ju B", bytes);
  else if (bytes < 10'000'000) std::snprintf(text, sizeof text, "%.0f kB", bytes / 1e3);
  else std::snprintf(text, sizeof text, "%.0f MB", bytes / 1e6);
  return text;
}

std::string describe(const fs::path& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    std::size_t files = 0;
    for (const auto& entry : fs::directory_iterator(path, ec))
      if (entry.is_regular_file(ec)) ++files;
    return path.string() + "/ (" + std::to_string(files) + " files)";
  }
  const std::uintmax_t bytes = fs::file_size(path, ec);
  return path.string() + (ec ? "" : " (" + size_text(bytes) + ")");
}

}  // namespace

std::vector<std::string> written_files_lines(const fs::path& dir, const std::vector<std::string>& names,
                                             const std::vector<fs::path>& extras) {
  std::string files;
  std::error_code ec;
  for (const std::string& name : names) {
    const fs::path path = dir / name;
    if (!fs::exists(path, ec)) continue;
    const std::uintmax_t bytes = fs::file_size(path, ec);
    files += (files.empty() ? "" : ", ") + name + (ec ? "" : " (" + size_text(bytes) + ")");
  }
  std::vector<std::string> lines{"wrote into " + dir.string() + ": " + (files.empty() ? "nothing" : files)};
  for (const fs::path& extra : extras)
    if (!extra.empty() && fs::exists(extra, ec)) lines.push_back("wrote " + describe(extra));
  return lines;
}

}  // namespace sievelab
