// The CLI runners of the end-to-end tests: std::system with redirections, and fork + SIGINT.
#include "tests/support/cli.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <thread>

#include "engine/core/file_io.h"

namespace flotilla::test_support {
namespace {

int exit_code(int status) {
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

const char* flotilla_binary() {
  return FLOTILLA_BINARY;
}

CliResult run_flotilla(const std::string& args, const TempDir& dir) {
  const std::string out = dir.file("stdout.txt"), err = dir.file("stderr.txt");
  const std::string cmd = "cd '" + dir.path() + "' && '" + flotilla_binary() + "' " + args + " >'" +
                          out + "' 2>'" + err + "' </dev/null";
  CliResult r;
  r.code = exit_code(std::system(cmd.c_str()));
  r.out = read_file(out).value_or("");
  r.err = read_file(err).value_or("");
  return r;
}

int interrupt_flotilla(const std::vector<std::string>& args, const std::function<bool()>& ready,
                       std::chrono::milliseconds max_wait) {
  // Everything the child needs is prepared before fork(): after it, only exec and _exit.
  std::vector<std::string> words = {flotilla_binary()};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  argv.reserve(words.size() + 1);
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    dup2(null, STDOUT_FILENO);
    dup2(null, STDERR_FILENO);
    execv(argv[0], argv.data());
    _exit(127);
  }
  const auto step = std::chrono::milliseconds(25);
  for (auto waited = std::chrono::milliseconds(0); waited < max_wait && !ready(); waited += step) {
    std::this_thread::sleep_for(step);
  }
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  return exit_code(status);
}

std::function<bool()> file_reaches(const std::string& path, std::size_t bytes) {
  return [path, bytes] {
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    return !ec && size >= bytes;
  };
}

}  // namespace flotilla::test_support
