// The scene reader: TOML trees (toml++) -> a LoadedScene, every problem collected with where it
// was written and the first in file order thrown as one SceneFileError by finish(). Internal to
// app/scene (scene_file.cpp gives it the text's trees).
#pragma once
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "app/scene/scene_file.hpp"

namespace sievelab {

// "file:line" of a toml++ node or error.
SceneOrigin origin_of(const toml::source_region& region, const std::string& file);

// load_scene_text with the text always read as one toml++ document: what reading the
// [[particle]] entries in batches is checked against (tests/app/entry_split_test.cpp,
// app/fuzz/scene_parser_fuzz.cpp).
LoadedScene load_scene_text_whole(std::string_view toml_text, const std::string& source_name,
                                  const std::vector<std::string>& overrides = {});

class SceneReader {
 public:
  explicit SceneReader(std::string file);
  ~SceneReader();
  void read_root(const toml::table& root);  // a document: sections, name, entries
  // A batch of [[particle]] entries cut from the text, a document whose line 1 is the file's
  // line `first_line`; its entries follow those read before.
  void read_entry_batch(const toml::table& batch, int first_line);
  void read_override(const std::string& arg);  // "section.key=value"
  LoadedScene finish();                        // throws SceneFileError

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sievelab
