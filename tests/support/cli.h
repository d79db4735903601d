// Runs the real `flotilla` binary from a test: with captured output, or interrupted as Ctrl-C
// would. A test binary that uses these adds `add_dependencies(<test> flotilla)`.
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "tests/support/temp_dir.h"

namespace flotilla::test_support {

// The flotilla binary of this build.
const char* flotilla_binary();

struct CliResult {
  int code = -1;  // the exit code; -1 when the process did not exit normally
  std::string out, err;
};

// Runs `flotilla <args>` (`args` is shell-quoted by the caller) in the folder `dir` with stdin from
// /dev/null, and returns its exit code, stdout and stderr (kept in dir/stdout.txt, dir/stderr.txt).
CliResult run_flotilla(const std::string& args, const TempDir& dir);

// Starts `flotilla <args...>` (no shell; stdout and stderr to /dev/null), waits until `ready()`
// holds (polled every 25 ms, at most `max_wait`), sends it SIGINT as Ctrl-C would and waits for it
// to end. Returns its exit code, or -1 when it did not exit normally (e.g. killed by the signal).
int interrupt_flotilla(const std::vector<std::string>& args, const std::function<bool()>& ready,
                       std::chrono::milliseconds max_wait);

// A `ready` condition: the file at `path` exists and holds at least `bytes` bytes.
std::function<bool()> file_reaches(const std::string& path, std::size_t bytes);

}  // namespace flotilla::test_support
