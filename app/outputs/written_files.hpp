// The closing lines of `sievelab run`: the files it wrote, so that a user need not look.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace sievelab {

// "wrote into OUT: timeseries.csv (12 kB), ..." then one line per extra folder or file
// (frames, video, VTK) that exists; `names` are looked for in dir, absent ones left out.
std::vector<std::string> written_files_lines(const std::filesystem::path& dir, const std::vector<std::string>& names,
                                             const std::vector<std::filesystem::path>& extras);

}  // namespace sievelab
