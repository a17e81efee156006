// Numbered output files that never overwrite: sievelab-gui-0001.png, sievelab-gui-0002.png, ...
// The next number is one past the highest already in the folder (so a deleted early file is
// not reused and a sequence reads in order).
#pragma once
#include <filesystem>
#include <string>

namespace sievelab {

// dir / (stem + "-" + 4-digit number + extension) for the first number above every existing
// "stem-NNNN*" entry of dir (file or folder). extension includes its dot (".png") or is empty
// (a folder name).
std::filesystem::path next_numbered_path(const std::filesystem::path& dir, const std::string& stem,
                                         const std::string& extension);

}  // namespace sievelab
