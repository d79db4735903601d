// Entry point of the `flotilla` command line: builds the CLI from the registered subcommands.
// Exit codes (README): 0 success, 2 bad input (one line per command-line error), 3 diverged
// physics, 130 Ctrl-C; anything unexpected is a bug: exit 1 with a message that says so.
#include <CLI/CLI.hpp>
#include <iostream>

#include "apps/flotilla/cli_options.h"
#include "apps/flotilla/command_registry.h"

int main(int argc, char** argv) {
  return flotilla::cli::run_guarded(
      [&] {
        flotilla::cli::ensure_embedded_data();
        CLI::App app{
            "Flotilla: simulator for teams of robotic air-boats running SAMI Petri Net plans"};
        app.require_subcommand(1);
        app.set_version_flag("--version", "flotilla 0.1.0");
        flotilla::cli::setup_all_commands(app);
        try {
          app.parse(argc, argv);
        } catch (const CLI::ParseError& e) {
          return flotilla::cli::report_parse_error(app, e);
        }
        return flotilla::cli::exit_code();
      },
      std::cerr);
}
