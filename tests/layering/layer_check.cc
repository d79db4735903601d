// Layer table parsing and the include scan of tests/layering.
#include "tests/layering/layer_check.h"

#include <initializer_list>
#include <sstream>

namespace flotilla::layering {
namespace {

std::vector<std::string> words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

std::string join(const std::set<std::string>& names) {
  std::string out;
  for (const std::string& n : names) {
    if (!out.empty()) out += ", ";
    out += n;
  }
  return out;
}

}  // namespace

const Layer* LayerTable::owner(const std::string& path) const {
  const Layer* best = nullptr;
  std::size_t best_length = 0;
  for (const Layer& l : layers) {
    for (const std::string& p : l.prefixes) {
      if (path.starts_with(p) && p.size() > best_length) {
        best = &l;
        best_length = p.size();
      }
    }
  }
  return best;
}

std::set<std::string> LayerTable::reachable(const std::string& layer) const {
  std::set<std::string> seen;
  std::vector<std::string> todo = {layer};
  while (!todo.empty()) {
    const std::string name = todo.back();
    todo.pop_back();
    if (!seen.insert(name).second) continue;
    for (const Layer& l : layers) {
      if (l.name == name) todo.insert(todo.end(), l.uses.begin(), l.uses.end());
    }
  }
  return seen;
}

LayerTable parse_layer_table(const std::string& text, const std::string& table_path,
                             std::vector<std::string>& errors) {
  LayerTable table;
  std::istringstream in(text);
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    const std::size_t colon = line.find(':');
    const std::vector<std::string> head = words(line.substr(0, colon));
    if (colon == std::string::npos || head.size() < 2) {
      std::ostringstream e;
      e << table_path << ':' << number
        << ":1: error: expected 'name prefix... : uses...' (uses '-' for none)";
      errors.push_back(e.str());
      continue;
    }
    Layer l;
    l.name = head[0];
    l.prefixes.assign(head.begin() + 1, head.end());
    l.line = number;
    for (const std::string& u : words(line.substr(colon + 1))) {
      if (u != "-") l.uses.push_back(u);
    }
    table.layers.push_back(l);
  }
  for (const Layer& l : table.layers) {
    for (const std::string& u : l.uses) {
      bool known = false;
      for (const Layer& other : table.layers) known = known || other.name == u;
      if (!known) {
        std::ostringstream e;
        e << table_path << ':' << l.line << ":1: error: layer '" << l.name << "' uses '" << u
          << "', which is not a layer of the table";
        errors.push_back(e.str());
      }
    }
  }
  return table;
}

namespace {

struct Include {
  int line = 0, col = 0;
  std::string header;  // as written between the quotes
};

// The `#include "..."` lines of a file (<system> headers left out).
std::vector<Include> quoted_includes(const std::string& text) {
  std::vector<Include> out;
  std::istringstream in(text);
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    const std::size_t hash = line.find_first_not_of(" \t");
    if (hash == std::string::npos || line.compare(hash, 1, "#") != 0) continue;
    const std::size_t word = line.find_first_not_of(" \t", hash + 1);
    if (word == std::string::npos || line.compare(word, 7, "include") != 0) continue;
    const std::size_t open = line.find('"', word + 7);
    const std::size_t close = open == std::string::npos ? open : line.find('"', open + 1);
    if (close == std::string::npos) continue;
    out.push_back({number, static_cast<int>(hash) + 1, line.substr(open + 1, close - open - 1)});
  }
  return out;
}

bool starts_with_any(const std::string& s, std::initializer_list<const char*> prefixes) {
  for (const char* p : prefixes) {
    if (s.starts_with(p)) return true;
  }
  return false;
}

}  // namespace

std::vector<std::string> check_includes(const LayerTable& table,
                                        const std::map<std::string, std::string>& files,
                                        const std::string& table_path) {
  std::vector<std::string> errors;
  for (const auto& [path, text] : files) {
    const bool product = starts_with_any(path, {"engine/", "render/", "apps/"});
    const Layer* from = table.owner(path);
    if (from == nullptr && !product) continue;
    const std::set<std::string> allowed =
        from != nullptr ? table.reachable(from->name) : std::set<std::string>{};
    for (const Include& inc : quoted_includes(text)) {
      std::ostringstream e;
      e << path << ':' << inc.line << ':' << inc.col << ": error: ";
      if (product && starts_with_any(inc.header, {"bench/", "tests/"})) {
        e << "product code may not include \"" << inc.header
          << "\" (bench/ and tests/ are not part of the product: move what both need into a "
             "library)";
        errors.push_back(e.str());
        continue;
      }
      const Layer* to = from != nullptr ? table.owner(inc.header) : nullptr;
      if (to == nullptr || allowed.count(to->name) != 0) continue;
      e << "'" << from->name << "' may not include \"" << inc.header << "\" (layer '" << to->name
        << "'); '" << from->name << "' reaches only " << join(allowed) << " (" << table_path << ")";
      errors.push_back(e.str());
    }
  }
  return errors;
}

}  // namespace flotilla::layering
