// A guard in front of toml++ 3.3 (Debian 12's libtomlplusplus-dev): that version reaches
// __builtin_unreachable() - undefined behaviour - in is_non_ascii_horizontal_whitespace() for
// some non-ASCII characters where it expects white space (marzer/tomlplusplus issues #190 and
// #295; found here by app/fuzz/scene_parser_fuzz.cpp). TOML allows non-ASCII text only inside
// strings and comments, so the guard refuses, before toml++ sees them: text that is not valid
// UTF-8, non-ASCII characters outside strings and comments, and a non-ASCII character right
// after a line-ending backslash in a multi-line string (the #190 case).
#pragma once
#include <optional>
#include <string>
#include <string_view>

namespace sievelab {

struct TextProblem {
  int line = 0;  // 1-based
  std::string what;
};

std::optional<TextProblem> find_unsafe_toml_text(std::string_view text);

}  // namespace sievelab
