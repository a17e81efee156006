// A scene file's [[particle]] entries, cut out of its text so that toml++ holds a batch of them
// at a time. toml++ builds the whole document as a tree of about 3.5 KB per entry (each key,
// value and array a node with its source region): an 84,400-sphere bed as one document is
// ~300 MB, as batches of 256 entries ~1 MB.
//
// The cut is exact: a [[particle]] entry is its header line and the lines up to the next table
// header, and a table header is a line whose first character is `[` outside any value (TOML
// 1.0: strings, comments and arrays are scanned; a value never starts on the next line, inline
// tables are one line). Text this scan cannot judge by lines alone is not cut: multi-line
// strings (`"""`, `'''`), a quoted header key, a table under the entries' name ([particle.x]).
#pragma once
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sievelab {

// Consecutive entries of the text, bytes [begin, end), the first on line `first_line` (1-based).
struct EntryBatch {
  std::size_t begin = 0, end = 0;
  int first_line = 1;
};

struct EntrySplit {
  std::string rest;                  // the text without the entries, their lines left empty
  std::vector<EntryBatch> batches;   // in text order, each at most `entries_per_batch` entries
};

// The [[name]] entries of `text` apart from the rest; nullopt for text that is not cut (above).
// A cut that toml++ then refuses is the caller's to judge (the whole text gives the message).
std::optional<EntrySplit> split_entries(std::string_view text, std::string_view name,
                                        std::size_t entries_per_batch);

}  // namespace sievelab
