// libFuzzer target for the LIGGGHTS exporter's user text. Input: a scene name, optionally
// followed by a NUL byte and an output folder's path. Properties checked on every input:
//   - the deck (in.sievelab) holds no command that the exporter did not write: every line is
//     printable ASCII, none ends in '&' (LIGGGHTS would join the next line to it), and every
//     line that is not blank or a comment starts with a word of liggghts_deck_commands();
//   - the deck and the data file (bed.data) have as many lines as for a plain name: no line
//     comes from user text;
//   - the shell lines (the run hint printed after an export, a sweep's job line) are one line
//     whose words, split as sh would split them, are exactly the words given; or the word is
//     refused (UsageError) and holds a control character.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "app/export/liggghts_deck.hpp"
#include "app/outputs/frame_hook.hpp"
#include "app/sweep/sweep_grid.hpp"

namespace {

using sievelab::ExportParticle;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  for (std::size_t end; (end = text.find('\n', start)) != std::string::npos; start = end + 1)
    lines.push_back(text.substr(start, end - start));
  if (start < text.size()) lines.push_back(text.substr(start));
  return lines;
}

bool is_command(const std::string& word) {
  for (const std::string& c : sievelab::liggghts_deck_commands())
    if (word == c) return true;
  return false;
}

void check_deck(const std::string& deck, std::size_t plain_lines) {
  const std::vector<std::string> lines = lines_of(deck);
  if (lines.size() != plain_lines) std::abort();  // a line came from user text
  for (const std::string& line : lines) {
    for (const char c : line)
      if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7e) std::abort();
    if (!line.empty() && line.back() == '&') std::abort();
    const std::size_t first = line.find_first_not_of(' ');
    if (first == std::string::npos || line[first] == '#') continue;
    if (!is_command(line.substr(first, line.find(' ', first) - first))) std::abort();
  }
}

// The words sh makes of a line of bare words and single-quoted parts ('\'' for a quote);
// anything else (a character sh would treat specially outside quotes) fails the property.
std::vector<std::string> sh_words(const std::string& line) {
  std::vector<std::string> words;
  std::string word;
  bool in_word = false, quoted = false, escaped = false;
  for (const char c : line) {
    if (quoted) {
      if (c == '\'') quoted = false;
      else word += c;
    } else if (escaped) {  // only as part of '\'' (an escaped quote)
      if (c != '\'') std::abort();
      word += c;
      escaped = false;
    } else if (c == '\\') {
      escaped = in_word = true;
    } else if (c == '\'') {
      quoted = in_word = true;
    } else if (c == ' ') {
      if (in_word) words.push_back(word);
      word.clear();
      in_word = false;
    } else {
      if (std::string_view("|&;<>()$`\"*?[#~\n\t").find(c) != std::string_view::npos) std::abort();
      word += c;
      in_word = true;
    }
  }
  if (quoted || escaped) std::abort();
  if (in_word) words.push_back(word);
  return words;
}

bool has_control(std::string_view text) {
  for (const char c : text)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) return true;
  return false;
}

void check_shell_line(const std::vector<std::string>& argv) {
  std::string line;
  try {
    line = sievelab::shell_command(argv);
  } catch (const sievelab::UsageError&) {
    for (const std::string& w : argv)
      if (has_control(w)) return;  // refused, rightly
    std::abort();
  }
  if (line.find('\n') != std::string::npos || sh_words(line) != argv) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const std::size_t nul = input.find('\0');
  const std::string name(input.substr(0, nul));
  const std::string path = nul == std::string_view::npos ? std::string("out") : std::string(input.substr(nul + 1));

  static const std::vector<ExportParticle> particles{{0, 0, 0.02, 0, 0, -0.5, 0, 0, 0, 0.005, true},
                                                     {0.01, 0, 0.04, 0, 0, 0, 0, 5, 0, 0.0035, false}};
  sievelab::Scene scene;
  scene.mesh.kind = sievelab::MeshKind::floor;  // the quickest mesh to build: the text around it is the same
  const sievelab::LiggghtsExportOptions options;
  static const std::size_t deck_lines = lines_of(sievelab::liggghts_deck_text(scene, particles, options, 1e-5)).size();
  static const std::size_t data_lines = lines_of(sievelab::liggghts_data_text(scene, particles)).size();
  scene.name = name;
  check_deck(sievelab::liggghts_deck_text(scene, particles, options, 1e-5), deck_lines);
  const std::vector<std::string> data_file = lines_of(sievelab::liggghts_data_text(scene, particles));
  if (data_file.size() != data_lines) std::abort();
  for (const char c : data_file.front())
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7e) std::abort();

  try {
    const std::string hint = sievelab::liggghts_run_hint(path);
    const std::string tail = " && mpirun -np N liggghts -in in.sievelab";  // the exporter's own words
    if (hint.size() < tail.size() || hint.compare(hint.size() - tail.size(), tail.size(), tail) != 0) std::abort();
    const std::vector<std::string> words = sh_words(hint.substr(0, hint.size() - tail.size()));
    if (hint.find('\n') != std::string::npos || words != std::vector<std::string>{"cd", path}) std::abort();
  } catch (const sievelab::UsageError&) {
    if (!has_control(path)) std::abort();
  }
  check_shell_line({"sievelab", "run", "--set", "name=\"" + name + "\"", "--out", path});
  return 0;
}
