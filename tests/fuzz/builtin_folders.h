// What the loader fuzzers share: the repository's own files registered as builtin: files, so the
// paths an input names resolve among them and real files stay out of reach.
#pragma once

#include <deque>
#include <filesystem>
#include <string>

#include "engine/core/file_io.h"

namespace flotilla::fuzz {

// Registers every file (up to 1 MiB) under `folder` of the repository as
// builtin:fuzz/<folder>/<name>. `texts` keeps the contents: register_builtin_file keeps views, so
// the strings must stay put (a deque never moves its elements).
inline void register_builtin_folder(const std::string& folder, std::deque<std::string>& texts) {
  const std::filesystem::path root = std::filesystem::path(FLOTILLA_SOURCE_DIR);
  std::error_code ec;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root / folder, ec)) {
    if (!entry.is_regular_file() || entry.file_size() > (1 << 20)) continue;
    auto text = read_file(entry.path().string());
    if (!text) continue;
    texts.push_back(std::move(*text));
    const std::string rel = std::filesystem::relative(entry.path(), root).generic_string();
    register_builtin_file("fuzz/" + rel, texts.back());
  }
}

}  // namespace flotilla::fuzz
