#include "render/font_atlas.hpp"

#include <algorithm>
#include <cmath>

#define STBRP_STATIC  // static copies: ImGui carries stb too
#define STB_RECT_PACK_IMPLEMENTATION
#include <stb_rect_pack.h>
#define STBTT_STATIC
#define STB_TRUETYPE_IMPLEMENTATION
#include <stb_truetype.h>

#include "render/embedded_font.hpp"

namespace sievelab {
namespace {

// What plot text needs: ASCII, Latin-1 (degree, micro, superscripts), Greek, dashes, minus.
struct CodeRange {
  char32_t first, count;
};
constexpr CodeRange kRanges[] = {{0x20, 95}, {0xA0, 96}, {0x391, 57}, {0x2013, 2}, {0x2026, 1}, {0x2212, 1}};
constexpr int kRangeCount = sizeof kRanges / sizeof kRanges[0];
constexpr int kReservedRows = 2;  // row 0 is the opaque texel, row 1 a gap

}  // namespace

struct FontAtlas::Face {
  float size_px = 0;
  float ascent_px = 0;  // from the top of the line box to the baseline
  std::vector<stbtt_packedchar> glyphs[kRangeCount];

  const stbtt_packedchar* find(char32_t c) const {
    for (int r = 0; r < kRangeCount; ++r) {
      if (c >= kRanges[r].first && c < kRanges[r].first + kRanges[r].count) return &glyphs[r][c - kRanges[r].first];
    }
    return c == U'?' ? nullptr : find(U'?');
  }
};

FontAtlas::FontAtlas() = default;
FontAtlas::~FontAtlas() = default;
FontAtlas::FontAtlas(FontAtlas&&) noexcept = default;
FontAtlas& FontAtlas::operator=(FontAtlas&&) noexcept = default;

char32_t next_code_point(std::string_view s, std::size_t& i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char lead = byte(i++);
  if (lead < 0x80) return lead;
  const int extra = lead >= 0xF0 ? 3 : lead >= 0xE0 ? 2 : lead >= 0xC0 ? 1 : -1;
  if (extra < 0 || i + static_cast<std::size_t>(extra) > s.size()) return 0xFFFD;
  char32_t c = lead & (0x3F >> extra);
  for (int k = 0; k < extra; ++k) {
    if ((byte(i) & 0xC0) != 0x80) return 0xFFFD;
    c = (c << 6) | (byte(i++) & 0x3F);
  }
  return c;
}

bool FontAtlas::build(const std::vector<float>& sizes_px, std::string* error) {
  const FontBytes font = embedded_font();
  stbtt_fontinfo info;
  if (!font.data || !stbtt_InitFont(&info, font.data, stbtt_GetFontOffsetForIndex(font.data, 0))) {
    if (error) *error = font.data ? "the embedded font does not parse" : "built without a font (no DejaVuSans.ttf)";
    return false;
  }
  int ascent = 0, descent = 0, gap = 0;
  stbtt_GetFontVMetrics(&info, &ascent, &descent, &gap);
  // Grow the bitmap until every size fits (2x horizontal oversampling for crisp small text).
  for (int h = 256; h <= 4096; h *= 2) {
    width_ = 1024;
    height_ = h;
    coverage_.assign(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_), 0);
    stbtt_pack_context pack;
    if (!stbtt_PackBegin(&pack, coverage_.data() + kReservedRows * width_, width_, height_ - kReservedRows, width_, 1, nullptr)) break;
    stbtt_PackSetOversampling(&pack, 2, 1);
    faces_.assign(sizes_px.size(), Face{});
    bool fits = true;
    for (std::size_t f = 0; f < sizes_px.size() && fits; ++f) {
      Face& face = faces_[f];
      face.size_px = sizes_px[f];
      face.ascent_px = static_cast<float>(ascent) * stbtt_ScaleForPixelHeight(&info, sizes_px[f]);
      stbtt_pack_range ranges[kRangeCount];
      for (int r = 0; r < kRangeCount; ++r) {
        face.glyphs[r].resize(kRanges[r].count);
        ranges[r] = {};
        ranges[r].font_size = sizes_px[f];
        ranges[r].first_unicode_codepoint_in_range = static_cast<int>(kRanges[r].first);
        ranges[r].num_chars = static_cast<int>(kRanges[r].count);
        ranges[r].chardata_for_range = face.glyphs[r].data();
      }
      fits = stbtt_PackFontRanges(&pack, font.data, 0, ranges, kRangeCount) != 0;
    }
    stbtt_PackEnd(&pack);
    if (fits) {
      // The packer counted rows from its own origin; shift the glyphs below the reserved rows.
      for (Face& face : faces_) {
        for (auto& range : face.glyphs) {
          for (stbtt_packedchar& g : range) g.y0 += kReservedRows, g.y1 += kReservedRows;
        }
      }
      coverage_[0] = 255;
      coverage_[1] = 255;
      coverage_[static_cast<std::size_t>(width_)] = 255;
      coverage_[static_cast<std::size_t>(width_) + 1] = 255;
      sizes_px_ = sizes_px;
      return true;
    }
  }
  if (error) *error = "font sizes do not fit a 1024 x 4096 atlas";
  faces_.clear();
  sizes_px_.clear();
  return false;
}

bool FontAtlas::has_size(float size_px) const {
  return std::find(sizes_px_.begin(), sizes_px_.end(), size_px) != sizes_px_.end();
}

const FontAtlas::Face* FontAtlas::nearest_face(float size_px) const {
  const Face* best = nullptr;
  for (const Face& f : faces_) {
    if (!best || std::abs(f.size_px - size_px) < std::abs(best->size_px - size_px)) best = &f;
  }
  return best;
}

float FontAtlas::text_width(std::string_view utf8, float size_px) const {
  const Face* face = nearest_face(size_px);
  if (!face) return 0;
  float w = 0;
  for (std::size_t i = 0; i < utf8.size();) {
    if (const stbtt_packedchar* g = face->find(next_code_point(utf8, i))) w += g->xadvance;
  }
  return w * size_px / face->size_px;
}

void FontAtlas::layout(std::string_view utf8, float size_px, float x, float y,
                       const std::function<void(const GlyphQuad&)>& emit) const {
  const Face* face = nearest_face(size_px);
  if (!face) return;
  const float scale = size_px / face->size_px;
  const float inv_w = 1.0f / static_cast<float>(width_), inv_h = 1.0f / static_cast<float>(height_);
  float pen = 0;  // in the baked size's pixels
  for (std::size_t i = 0; i < utf8.size();) {
    const stbtt_packedchar* g = face->find(next_code_point(utf8, i));
    if (!g) continue;
    GlyphQuad q;
    q.x0 = x + (pen + g->xoff) * scale;
    q.x1 = x + (pen + g->xoff2) * scale;
    q.y0 = y + (face->ascent_px + g->yoff) * scale;
    q.y1 = y + (face->ascent_px + g->yoff2) * scale;
    q.u0 = g->x0 * inv_w, q.v0 = g->y0 * inv_h, q.u1 = g->x1 * inv_w, q.v1 = g->y1 * inv_h;
    emit(q);
    pen += g->xadvance;
  }
}

}  // namespace sievelab
