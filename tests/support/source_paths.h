// Where the tests find the repository's own files and ../shared, without each test binary being
// compiled with the source folder's absolute path (one translation unit holds it, so a checkout
// elsewhere reuses the compiler cache for every other test file).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace flotilla::test_support {

// The repository's root folder (no trailing '/').
const std::string& source_dir();
// source_dir() + "/" + relative.
std::string source_path(std::string_view relative);
// ../shared next to the source tree, or FLOTILLA_SHARED_DIR from the environment (a git worktree
// elsewhere), followed by "/" + relative when relative is not empty.
std::string shared_path(std::string_view relative = {});

// One line of a simple CSV file (no quoting), split at commas; a trailing '\r' of a CRLF file is
// dropped from each cell.
std::vector<std::string> split_csv_line(const std::string& line);

}  // namespace flotilla::test_support
