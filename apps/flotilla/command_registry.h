// Subcommands of `flotilla` register themselves here, one file each (cmd_run.cc, cmd_plan.cc, ...),
// so adding a subcommand touches no shared file.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace flotilla::cli {

// Adds a subcommand to `app`. The callback it installs returns through CLI11; errors are reported
// with report_error() and exit codes set with set_exit_code().
using CommandSetup = std::function<void(CLI::App& app)>;

// Registers a setup function; `order` sorts the subcommands in --help.
struct CommandRegistration {
  CommandRegistration(int order, CommandSetup setup);
};

void setup_all_commands(CLI::App& app);

// Prints "flotilla: error: <message>" to stderr (message may hold several lines).
void report_error(const std::string& message);
// The process exit code after the command ran (default 0).
void set_exit_code(int code);
int exit_code();

// Loads the built-in data files (default scenario, models) into the builtin: file space.
void ensure_embedded_data();

}  // namespace flotilla::cli
