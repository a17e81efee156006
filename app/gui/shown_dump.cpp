#include "app/gui/shown_dump.hpp"

#include <algorithm>
#include <cstdio>

namespace sievelab {

bool append_shown_snapshot(const std::string& path, const std::string& label, const Snapshot& s, bool replay) {
  std::FILE* f = std::fopen(path.c_str(), "a");
  if (!f) return false;
  const std::size_t n = std::min({s.x_m.size(), s.y_m.size(), s.z_m.size()});
  std::fprintf(f, "snapshot %s t_s=%.17g step=%llu replay=%d particles=%zu\n", label.c_str(), s.t_s,
               static_cast<unsigned long long>(s.step), replay ? 1 : 0, n);
  for (std::size_t i = 0; i < n; ++i)
    std::fprintf(f, "%a %a %a\n", static_cast<double>(s.x_m[i]), static_cast<double>(s.y_m[i]),
                 static_cast<double>(s.z_m[i]));
  const bool written = std::ferror(f) == 0;
  return std::fclose(f) == 0 && written;
}

}  // namespace sievelab
