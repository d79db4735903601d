// The source folder and ../shared, from the definitions this one file is compiled with.
#include "tests/support/source_paths.h"

#include <cstdlib>
#include <sstream>

namespace flotilla::test_support {

const std::string& source_dir() {
  static const std::string dir = FLOTILLA_SOURCE_DIR;
  return dir;
}

std::string source_path(std::string_view relative) {
  std::string path = source_dir();
  path += '/';
  path += relative;
  return path;
}

std::string shared_path(std::string_view relative) {
  const char* from_environment = std::getenv("FLOTILLA_SHARED_DIR");
  std::string path = from_environment != nullptr ? from_environment : FLOTILLA_SHARED_DIR;
  if (!relative.empty()) {
    path += '/';
    path += relative;
  }
  return path;
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) {
    if (!cell.empty() && cell.back() == '\r') cell.pop_back();
    cells.push_back(cell);
  }
  return cells;
}

}  // namespace flotilla::test_support
