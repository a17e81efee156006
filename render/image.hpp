// An RGBA8 image in memory, rows from the top (as PNG files and screen pixels count them).
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace sievelab {

struct RgbaImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;  // (height x width x 4), row 0 at the top

  // Pixel (x right, y down from the top-left); no bounds check.
  std::array<std::uint8_t, 4> at(int x, int y) const {
    const std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 4;
    return {pixels[i], pixels[i + 1], pixels[i + 2], pixels[i + 3]};
  }
};

// Writes `image` as a PNG (stb_image_write). Returns false with the reason in *error.
bool write_png(const RgbaImage& image, const std::string& path, std::string* error = nullptr);

// Reads a PNG back (stb_image), for tests and tools; false when it cannot.
bool read_png(const std::string& path, RgbaImage& out);

}  // namespace sievelab
