#include "render/embedded_font.hpp"

#ifdef SIEVELAB_FONT_FILE
// GNU assembler's .incbin copies the file into read-only data: no generated megabyte-long
// array source, and no file to find at run time.
__asm__(".section .rodata\n"
        ".balign 16\n"
        ".global sievelab_font_begin\n.hidden sievelab_font_begin\n"
        "sievelab_font_begin:\n"
        ".incbin \"" SIEVELAB_FONT_FILE "\"\n"
        ".global sievelab_font_end\n.hidden sievelab_font_end\n"
        "sievelab_font_end:\n"
        ".byte 0\n"
        ".previous\n");
extern "C" const unsigned char sievelab_font_begin[] __asm__("sievelab_font_begin");
extern "C" const unsigned char sievelab_font_end[] __asm__("sievelab_font_end");
#endif

namespace sievelab {

FontBytes embedded_font() {
#ifdef SIEVELAB_FONT_FILE
  return {sievelab_font_begin, static_cast<std::size_t>(sievelab_font_end - sievelab_font_begin)};
#else
  return {};
#endif
}

}  // namespace sievelab
