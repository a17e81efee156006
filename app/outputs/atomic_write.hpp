// A file written whole or not at all: the text goes to PATH.tmp, which is then renamed over
// PATH, so that a reader (or a run stopped half way) never finds half a file.
#pragma once
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace sievelab {

inline void write_file_atomically(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace sievelab
