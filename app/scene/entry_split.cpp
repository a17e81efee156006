#include "app/scene/entry_split.hpp"

#include <algorithm>

namespace sievelab {

namespace {

bool blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

enum class Header { none, entry, other, not_cut };

// What the line is as a table header (asked only of lines outside any array).
Header classify(std::string_view line, std::string_view name) {
  std::size_t i = 0;
  while (i < line.size() && blank(line[i])) ++i;
  if (i == line.size() || line[i] != '[') return Header::none;
  const bool array = line.compare(i, 2, "[[") == 0;
  const std::size_t open = i + (array ? 2 : 1);
  const std::size_t close = line.find(']', open);
  if (close == std::string_view::npos) return Header::not_cut;  // malformed: let toml++ say so
  std::string_view key = line.substr(open, close - open);
  if (key.find_first_of("\"'") != std::string_view::npos) return Header::not_cut;
  while (!key.empty() && blank(key.front())) key.remove_prefix(1);
  while (!key.empty() && blank(key.back())) key.remove_suffix(1);
  if (key == name) return array ? Header::entry : Header::not_cut;
  // [name.x], [[name . y]]: a table inside an entry, which belongs to the entry before it.
  if (key.size() > name.size() && key.compare(0, name.size(), name) == 0 &&
      (key[name.size()] == '.' || blank(key[name.size()])))
    return Header::not_cut;
  return Header::other;
}

// The depth of open arrays after the value text of one line (a header line is not scanned).
int depth_after(std::string_view line, int depth) {
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (c == '#') break;  // a comment to the end of the line
    if (c == '"') {       // a basic string: to the next unescaped quote
      for (++i; i < line.size() && line[i] != '"'; ++i)
        if (line[i] == '\\') ++i;
    } else if (c == '\'') {  // a literal string: no escapes
      for (++i; i < line.size() && line[i] != '\''; ++i) {
      }
    } else if (c == '[') {
      ++depth;
    } else if (c == ']') {
      depth = std::max(0, depth - 1);
    }
  }
  return depth;
}

}  // namespace

std::optional<EntrySplit> split_entries(std::string_view text, std::string_view name,
                                        std::size_t entries_per_batch) {
  if (text.find("\"\"\"") != std::string_view::npos || text.find("'''") != std::string_view::npos)
    return std::nullopt;
  EntrySplit out;
  out.rest.reserve(text.size() / 8);
  bool in_entry = false;
  std::size_t in_batch = 0;
  int depth = 0, line_no = 1;
  for (std::size_t begin = 0; begin < text.size(); ++line_no) {
    const std::size_t newline = text.find('\n', begin);
    const std::size_t end = newline == std::string_view::npos ? text.size() : newline + 1;
    const std::string_view line = text.substr(begin, end - begin);
    const Header header = depth == 0 ? classify(line, name) : Header::none;
    if (header == Header::not_cut) return std::nullopt;
    if (header == Header::entry) {
      if (!in_entry || in_batch == entries_per_batch) {
        out.batches.push_back({begin, end, line_no});
        in_batch = 0;
      }
      in_entry = true;
      ++in_batch;
    } else if (header == Header::other) {
      in_entry = false;
    } else {
      depth = depth_after(line, depth);
    }
    if (in_entry) {
      out.batches.back().end = end;
      if (newline != std::string_view::npos) out.rest += '\n';
    } else {
      out.rest.append(line);
    }
    begin = end;
  }
  return out;
}

}  // namespace sievelab
