#include "app/gui/numbered_file.hpp"

#include <cctype>
#include <cstdio>
#include <system_error>

namespace sievelab {

std::filesystem::path next_numbered_path(const std::filesystem::path& dir, const std::string& stem,
                                         const std::string& extension) {
  namespace fs = std::filesystem;
  const std::string prefix = stem + "-";
  long highest = 0;
  std::error_code ec;
  for (fs::directory_iterator it(dir.empty() ? fs::path(".") : dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.compare(0, prefix.size(), prefix) != 0) continue;
    std::size_t k = prefix.size();
    long number = 0;
    while (k < name.size() && std::isdigit(static_cast<unsigned char>(name[k])) && number < 100000000)
      number = 10 * number + (name[k++] - '0');
    if (k > prefix.size() && number > highest) highest = number;
  }
  char digits[24];
  std::snprintf(digits, sizeof digits, "%04ld", highest + 1);
  return dir / (prefix + digits + extension);
}

}  // namespace sievelab
