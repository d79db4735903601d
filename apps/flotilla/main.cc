// Entry point of the `flotilla` command line: builds the CLI from the registered subcommands.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "apps/flotilla/command_registry.h"

int main(int argc, char** argv) {
  flotilla::cli::ensure_embedded_data();
  CLI::App app{"Flotilla: simulator for teams of robotic air-boats running SAMI Petri Net plans"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "flotilla 0.1.0");
  flotilla::cli::setup_all_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    flotilla::cli::report_error(e.what());
    return 1;
  }
  return flotilla::cli::exit_code();
}
