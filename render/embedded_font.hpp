// The TrueType font of the plots, embedded at build time (see render/CMakeLists.txt).
#pragma once
#include <cstddef>

namespace sievelab {

struct FontBytes {
  const unsigned char* data = nullptr;  // nullptr when the build found no font
  std::size_t size = 0;
};

FontBytes embedded_font();

}  // namespace sievelab
