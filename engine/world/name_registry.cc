// Duplicate and empty name detection for worlds and boats.
#include "engine/world/name_registry.h"

namespace flotilla::world {

std::string format_location(const SourceLocation& where) {
  std::string s = where.path.empty() ? "<input>" : where.path;
  if (where.line > 0) {  // appended piece by piece: GCC 12's bogus -Wrestrict (PR 105651)
    s += ':';
    s += std::to_string(where.line);
    s += ':';
    s += std::to_string(where.column);
  }
  return s;
}

bool NameRegistry::add(const std::string& name, const std::string& kind,
                       const SourceLocation& where, DiagnosticSink& sink) {
  if (name.empty()) {
    sink.error(where, kind + " has an empty name");
    return false;
  }
  auto it = entries_.find(name);
  if (it != entries_.end()) {
    sink.error(where, "duplicate name '" + name + "': already used by the " + it->second.kind,
               "first defined at " + format_location(it->second.where) + "; " + scope_ +
                   " names must be unique");
    return false;
  }
  entries_.emplace(name, Entry{kind, where});
  return true;
}

std::vector<std::string> NameRegistry::names() const {
  std::vector<std::string> out;
  for (const auto& [name, entry] : entries_) out.push_back(name);
  return out;
}

}  // namespace flotilla::world
