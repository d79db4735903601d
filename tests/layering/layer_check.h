// The layering check: reads the layer table (cmake/layers.txt) and reports every #include of a
// library's file that names a header of a library it may not use, as `path:line:col: error: ...`.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

namespace flotilla::layering {

struct Layer {
  std::string name;
  std::vector<std::string> prefixes;  // the files it owns, relative to the source root
  std::vector<std::string> uses;      // the libraries it may use directly
  int line = 0;                       // in the table
};

struct LayerTable {
  std::vector<Layer> layers;
  // The layer owning `path` (longest matching prefix), or nullptr.
  const Layer* owner(const std::string& path) const;
  // `layer` and every layer it uses, directly or through others.
  std::set<std::string> reachable(const std::string& layer) const;
};

// Parses the table text; a malformed line or a `uses` entry that names no layer is reported in
// `errors` as "<table_path>:<line>:1: error: ...".
LayerTable parse_layer_table(const std::string& text, const std::string& table_path,
                             std::vector<std::string>& errors);

// Checks `files` (path relative to the source root -> contents). Only files owned by a layer are
// checked; every `#include "..."` naming a file of a layer must name one that the file's layer
// reaches. Product code (engine/, render/, apps/) may not include a bench/ or tests/ header.
std::vector<std::string> check_includes(const LayerTable& table,
                                        const std::map<std::string, std::string>& files,
                                        const std::string& table_path);

}  // namespace flotilla::layering
