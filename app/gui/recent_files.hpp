// The scene files opened in the window, newest first, kept between sessions in
// $XDG_CONFIG_HOME/sievelab/recent-scenes.txt (~/.config/... without it), one path a line.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace sievelab {

class RecentFiles {
 public:
  // store: the list's file; empty keeps the list in memory only.
  explicit RecentFiles(std::filesystem::path store = {}, std::size_t max_entries = 10);

  // Moves (or adds) an absolute form of path to the front and saves the list.
  void add(const std::string& path);
  const std::vector<std::string>& entries() const { return entries_; }

  // The default store: $XDG_CONFIG_HOME/sievelab/recent-scenes.txt, or $HOME/.config/...;
  // empty when neither variable is set.
  static std::filesystem::path default_store();

 private:
  void save() const;
  std::filesystem::path store_;
  std::size_t max_entries_;
  std::vector<std::string> entries_;
};

}  // namespace sievelab
