// builtin: test files; the registry keeps string_views, so the bytes live in a static deque.
#include "tests/support/builtin_files.h"

#include <deque>

#include "engine/core/file_io.h"

namespace flotilla::test_support {
namespace {

std::string_view keep(const std::string& text) {
  static std::deque<std::string> storage;  // a deque never moves its elements
  storage.push_back(text);
  return storage.back();
}

}  // namespace

std::string add_builtin_file(const std::string& name, const std::string& text) {
  register_builtin_file("test/" + name, keep(text));
  return "builtin:test/" + name;
}

void register_source_file(const std::string& rel) {
  register_builtin_file(rel,
                        keep(read_file(std::string(FLOTILLA_SOURCE_DIR) + "/" + rel).value_or("")));
}

}  // namespace flotilla::test_support
