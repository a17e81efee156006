#include "app/scene/toml_guard.hpp"

#include <cstdint>

namespace sievelab {

namespace {

constexpr std::uint32_t kShift = 0xF0000;  // U+F0000: Supplementary Private Use Area-A

// The code points for which toml++ 3.3's is_non_ascii_horizontal_whitespace() falls into
// its unreachable default: in [U+00A0, U+FEFF], child (c - 0xA0) / 0x3FA with a clear bit in
// 0x7FFFFFFFFFFFF75E that is not case 5 or 7 - children 0, 11 and 63 - less the three code
// points it tests by name.
bool reaches_unreachable(std::uint32_t c) {
  if (c < 0xA0 || c > 0xFEFF || c == 0xA0 || c == 0x3000 || c == 0xFEFF) return false;
  const std::uint32_t child = (c - 0xA0) / 0x3FA;
  return child == 0 || child == 11 || child == 63;
}

// Decodes the UTF-8 sequence at text[i]: its length (0 when malformed, RFC 3629: no overlong
// forms, no surrogates, nothing above U+10FFFF) and its code point.
std::size_t decode(std::string_view text, std::size_t i, std::uint32_t& code) {
  const auto byte = [&](std::size_t k) { return static_cast<std::uint8_t>(text[k]); };
  const std::uint8_t b0 = byte(i);
  std::size_t n = 0;
  if (b0 < 0x80) return code = b0, 1;
  if (b0 >= 0xC2 && b0 <= 0xDF) n = 2, code = b0 & 0x1F;
  else if (b0 >= 0xE0 && b0 <= 0xEF) n = 3, code = b0 & 0x0F;
  else if (b0 >= 0xF0 && b0 <= 0xF4) n = 4, code = b0 & 0x07;
  else return 0;
  if (i + n > text.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
    code = (code << 6) | (byte(i + k) & 0x3F);
  }
  const std::uint32_t smallest[] = {0, 0, 0x80, 0x800, 0x10000};
  if (code < smallest[n] || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return 0;
  return n;
}

void encode(std::uint32_t c, std::string& out) {
  if (c < 0x80) {
    out += static_cast<char>(c);
  } else if (c < 0x800) {
    out += static_cast<char>(0xC0 | (c >> 6));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else if (c < 0x10000) {
    out += static_cast<char>(0xE0 | (c >> 12));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (c >> 18));
    out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  }
}

}  // namespace

std::optional<TextProblem> protect_toml_text(std::string_view text, std::string& out) {
  out.clear();
  out.reserve(text.size());
  int line = 1;
  for (std::size_t i = 0; i < text.size();) {
    std::uint32_t c = 0;
    const std::size_t n = decode(text, i, c);
    if (n == 0) return TextProblem{line, "the text is not valid UTF-8"};
    if (c >= kShift && c <= kShift + 0xFFFF)
      return TextProblem{line, "private-use characters U+F0000-U+FFFFF are not supported in scene files"};
    if (c == '\n') ++line;
    if (reaches_unreachable(c)) encode(kShift + c, out);
    else out.append(text.substr(i, n));
    i += n;
  }
  return std::nullopt;
}

std::string restore_toml_text(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    std::uint32_t c = 0;
    const std::size_t n = decode(text, i, c);
    if (n == 0) {  // not ours to judge: pass the byte through
      out += text[i++];
      continue;
    }
    if (c >= kShift && c <= kShift + 0xFFFF && reaches_unreachable(c - kShift)) encode(c - kShift, out);
    else out.append(text.substr(i, n));
    i += n;
  }
  return out;
}

}  // namespace sievelab
