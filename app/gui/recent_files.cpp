#include "app/gui/recent_files.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <system_error>

namespace sievelab {

namespace fs = std::filesystem;

RecentFiles::RecentFiles(fs::path store, std::size_t max_entries) : store_(std::move(store)), max_entries_(max_entries) {
  if (store_.empty()) return;
  std::ifstream in(store_);
  for (std::string line; std::getline(in, line) && entries_.size() < max_entries_;)
    if (!line.empty() && std::find(entries_.begin(), entries_.end(), line) == entries_.end()) entries_.push_back(line);
}

void RecentFiles::add(const std::string& path) {
  std::error_code ec;
  fs::path absolute = fs::absolute(path, ec);
  const std::string entry = ec ? path : absolute.lexically_normal().string();
  entries_.erase(std::remove(entries_.begin(), entries_.end(), entry), entries_.end());
  entries_.insert(entries_.begin(), entry);
  if (entries_.size() > max_entries_) entries_.resize(max_entries_);
  save();
}

void RecentFiles::save() const {
  if (store_.empty()) return;
  std::error_code ec;
  fs::create_directories(store_.parent_path(), ec);
  // A list that cannot be written (read-only home) only costs the next session its entries.
  std::ofstream out(store_, std::ios::trunc);
  for (const std::string& e : entries_) out << e << '\n';
}

fs::path RecentFiles::default_store() {
  if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg) return fs::path(xdg) / "sievelab" / "recent-scenes.txt";
  if (const char* home = std::getenv("HOME"); home && *home) return fs::path(home) / ".config" / "sievelab" / "recent-scenes.txt";
  return {};
}

}  // namespace sievelab
