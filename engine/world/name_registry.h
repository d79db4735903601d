// Unique names within one namespace (the world's points, areas and obstacles; the boats), with
// "first defined at" hints for duplicates.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "engine/core/diagnostics.h"

namespace flotilla::world {

class NameRegistry {
 public:
  explicit NameRegistry(std::string scope) : scope_(std::move(scope)) {}

  // Records `name` for a `kind` ("boat", "recharge station"); reports empty and duplicate names.
  // Returns false when the name was rejected.
  bool add(const std::string& name, const std::string& kind, const SourceLocation& where,
           DiagnosticSink& sink);
  bool contains(const std::string& name) const { return entries_.count(name) > 0; }
  std::vector<std::string> names() const;

 private:
  struct Entry {
    std::string kind;
    SourceLocation where;
  };
  std::string scope_;
  std::map<std::string, Entry> entries_;
};

// "path:line:col" of a location, for hints.
std::string format_location(const SourceLocation& where);

}  // namespace flotilla::world
