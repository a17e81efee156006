#include "app/toml_guard.hpp"

#include <cstdint>

namespace sievelab {

namespace {

// Length of the UTF-8 sequence at text[i], or 0 when it is malformed (RFC 3629: no overlong
// forms, no surrogates, nothing above U+10FFFF).
std::size_t utf8_length(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<std::uint8_t>(text[k]); };
  const std::uint8_t b0 = byte(i);
  std::size_t n = 0;
  std::uint32_t code = 0;
  if (b0 < 0x80) return 1;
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

enum class Lex { plain, comment, basic, literal, ml_basic, ml_literal };

}  // namespace

std::optional<TextProblem> find_unsafe_toml_text(std::string_view text) {
  Lex state = Lex::plain;
  int line = 1;
  bool after_line_ending_backslash = false;  // ml_basic: "\" then a newline, white space skipped
  const auto starts = [&](std::size_t i, std::string_view s) { return text.substr(i, s.size()) == s; };
  for (std::size_t i = 0; i < text.size();) {
    const char c = text[i];
    const std::size_t n = utf8_length(text, i);
    if (n == 0) return TextProblem{line, "the text is not valid UTF-8"};
    if (n > 1) {
      if (state == Lex::plain)
        return TextProblem{line, "a non-ASCII character outside a string or comment (TOML allows them only there)"};
      if (state == Lex::ml_basic && after_line_ending_backslash)
        return TextProblem{line, "a non-ASCII character right after a line-ending backslash (not supported)"};
      i += n;
      continue;
    }
    if (c == '\n') ++line;
    switch (state) {
      case Lex::plain:
        if (c == '#') state = Lex::comment;
        else if (starts(i, "\"\"\"")) state = Lex::ml_basic, i += 2;
        else if (starts(i, "'''")) state = Lex::ml_literal, i += 2;
        else if (c == '"') state = Lex::basic;
        else if (c == '\'') state = Lex::literal;
        break;
      case Lex::comment:
        if (c == '\n') state = Lex::plain;
        break;
      case Lex::basic:
        if (c == '\\' && i + 1 < text.size() && text[i + 1] != '\n') {  // an escape: skip what it escapes
          const std::size_t escaped = utf8_length(text, i + 1);
          if (escaped == 0) return TextProblem{line, "the text is not valid UTF-8"};
          i += escaped;
        } else if (c == '"' || c == '\n') {
          state = Lex::plain;  // a newline ends it too (an error toml++ reports)
        }
        break;
      case Lex::literal:
        if (c == '\'' || c == '\n') state = Lex::plain;
        break;
      case Lex::ml_basic:
        if (after_line_ending_backslash && c != ' ' && c != '\t' && c != '\r' && c != '\n')
          after_line_ending_backslash = false;
        if (c == '\\') {
          std::size_t k = i + 1;
          while (k < text.size() && (text[k] == ' ' || text[k] == '\t' || text[k] == '\r')) ++k;
          if (k < text.size() && text[k] == '\n') after_line_ending_backslash = true;
          else if (k == i + 1 && k < text.size()) {  // an escape such as \" or \\ .
            const std::size_t escaped = utf8_length(text, k);
            if (escaped == 0) return TextProblem{line, "the text is not valid UTF-8"};
            i += escaped;
          }
        } else if (starts(i, "\"\"\"")) {
          state = Lex::plain;
          i += 2;
          while (i + 1 < text.size() && text[i + 1] == '"') ++i;  // up to two quotes may end the content
        }
        break;
      case Lex::ml_literal:
        if (starts(i, "'''")) {
          state = Lex::plain;
          i += 2;
          while (i + 1 < text.size() && text[i + 1] == '\'') ++i;
        }
        break;
    }
    ++i;
  }
  return std::nullopt;
}

}  // namespace sievelab
