// Registry of subcommands and the shared error/exit-code helpers of the CLI.
#include "apps/flotilla/command_registry.h"

#include <algorithm>
#include <iostream>
#include <utility>
#include <vector>

namespace flotilla {
void register_embedded_data();  // generated (cmake/embed_files.cmake)
}

namespace flotilla::cli {
namespace {

std::vector<std::pair<int, CommandSetup>>& registry() {
  static std::vector<std::pair<int, CommandSetup>> r;
  return r;
}

int g_exit_code = 0;

}  // namespace

CommandRegistration::CommandRegistration(int order, CommandSetup setup) {
  registry().emplace_back(order, std::move(setup));
}

void setup_all_commands(CLI::App& app) {
  auto& r = registry();
  std::stable_sort(r.begin(), r.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (auto& [order, setup] : r) setup(app);
}

void report_error(const std::string& message) {
  std::cerr << "flotilla: error: " << message << "\n";
}
void set_exit_code(int code) {
  g_exit_code = code;
}
int exit_code() {
  return g_exit_code;
}

void ensure_embedded_data() {
  static const bool done = [] {
    register_embedded_data();
    return true;
  }();
  (void)done;
}

}  // namespace flotilla::cli
