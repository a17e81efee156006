// A whole file read into one string of the file's size: a large bed's scene or state (tens of
// MB) is held once, with no growth by doubling and no second copy in a stream.
#pragma once
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <system_error>

namespace sievelab {

// nullopt when the file cannot be opened, sized or read whole.
inline std::optional<std::string> read_file_bytes(const std::filesystem::path& path) {
  std::error_code ec;
  std::ifstream in(path, std::ios::binary);
  const auto size = std::filesystem::file_size(path, ec);
  if (ec || !in) return std::nullopt;
  std::string bytes(size, '\0');
  if (!in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()))) return std::nullopt;
  return bytes;
}

}  // namespace sievelab
