// Glyphs of a TrueType font baked into one coverage bitmap with stb_truetype, at the few
// pixel sizes a plot uses; lays out UTF-8 text as textured quads. No GL here (the plot back
// end uploads `coverage` as a texture). Texel (0, 0) is opaque so that solid shapes can
// sample it (white_uv) and share one texture and one shader with the text.
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace sievelab {

struct GlyphQuad {
  float x0, y0, x1, y1;  // pixels, y down
  float u0, v0, u1, v1;  // atlas texture coordinates
};

class FontAtlas {
 public:
  FontAtlas();
  ~FontAtlas();
  FontAtlas(FontAtlas&&) noexcept;
  FontAtlas& operator=(FontAtlas&&) noexcept;

  // Bakes the embedded font (embedded_font.hpp) at each size (pixel height from the lowest
  // descender to the highest ascender, ImGui's convention). False when there is no font or
  // it does not parse.
  bool build(const std::vector<float>& sizes_px, std::string* error = nullptr);
  bool has_size(float size_px) const;
  const std::vector<float>& sizes() const { return sizes_px_; }

  // Advance width of the text at that size (a baked size; others are scaled from the nearest).
  float text_width(std::string_view utf8, float size_px) const;
  // Quads of the text with the top of its line box at y and its pen starting at x.
  void layout(std::string_view utf8, float size_px, float x, float y, const std::function<void(const GlyphQuad&)>& emit) const;

  int width() const { return width_; }
  int height() const { return height_; }
  const std::vector<std::uint8_t>& coverage() const { return coverage_; }  // (height x width)
  std::array<float, 2> white_uv() const { return {0.5f / static_cast<float>(width_), 0.5f / static_cast<float>(height_)}; }

 private:
  struct Face;
  const Face* nearest_face(float size_px) const;
  std::vector<float> sizes_px_;
  std::vector<Face> faces_;
  int width_ = 0, height_ = 0;
  std::vector<std::uint8_t> coverage_;
};

// Next code point of a UTF-8 string from position i (advanced); U+FFFD on bad bytes.
char32_t next_code_point(std::string_view text, std::size_t& i);

}  // namespace sievelab
