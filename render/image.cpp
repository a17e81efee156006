#include "render/image.hpp"

#include <cstdlib>
#include <cstring>

#ifdef SIEVELAB_HAVE_ZLIB
#include <zlib.h>

namespace {
// stb's own deflate takes ~75 ms for a 1280x720 frame; zlib at level 1 with a fixed row
// filter about 25 ms for a file 15 % smaller. stb frees the buffer with free().
unsigned char* zlib_compress(unsigned char* data, int length, int* out_length, int level) {
  uLongf size = compressBound(static_cast<uLong>(length));
  auto* out = static_cast<unsigned char*>(std::malloc(size));
  if (!out || compress2(out, &size, data, static_cast<uLong>(length), level) != Z_OK) {
    std::free(out);
    return nullptr;
  }
  *out_length = static_cast<int>(size);
  return out;
}
}  // namespace
#define STBIW_ZLIB_COMPRESS zlib_compress
#endif

// Static copies of stb, so that they cannot clash with another copy in the program (ImGui).
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#include <stb_image.h>

namespace sievelab {

bool write_png(const RgbaImage& image, const std::string& path, std::string* error) {
  if (image.width <= 0 || image.height <= 0 ||
      image.pixels.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4) {
    if (error) *error = "write_png: empty or inconsistent image for " + path;
    return false;
  }
#ifdef SIEVELAB_HAVE_ZLIB
  stbi_write_png_compression_level = 1;
  stbi_write_force_png_filter = 2;  // "up": frames change little from row to row
#endif
  if (!stbi_write_png(path.c_str(), image.width, image.height, 4, image.pixels.data(), image.width * 4)) {
    if (error) *error = "cannot write " + path;
    return false;
  }
  return true;
}

bool read_png(const std::string& path, RgbaImage& out) {
  int w = 0, h = 0, channels = 0;
  stbi_uc* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
  if (!data) return false;
  out.width = w;
  out.height = h;
  out.pixels.assign(data, data + static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
  stbi_image_free(data);
  return true;
}

}  // namespace sievelab
