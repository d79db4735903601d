# End-to-end tests of the `flotilla` command line (runs the real binary).
flotilla_test(cli_tests
  SOURCES cli_run_test.cc cli_plan_test.cc
  DEPS flotilla::sim flotilla::test_support nlohmann_json::nlohmann_json)
add_dependencies(cli_tests flotilla)  # runs it (tests/support/cli.h)

# Command-line errors (one line, exit 2; bugs exit 1) and the shared option parsers.
flotilla_test(cli_error_tests
  SOURCES cli_errors_test.cc cli_options_test.cc ${PROJECT_SOURCE_DIR}/apps/flotilla/cli_options.cc
          ${PROJECT_SOURCE_DIR}/apps/flotilla/command_registry.cc
  DEPS flotilla::world flotilla::embedded flotilla::test_support CLI11::CLI11)
add_dependencies(cli_error_tests flotilla)  # runs it (tests/support/cli.h)

# `flotilla net analyse|philosophers`: the contest's answers through the CLI, errors, Ctrl-C.
flotilla_test(cli_net_tests
  SOURCES cli_net_test.cc
  DEPS flotilla::spn flotilla::test_support nlohmann_json::nlohmann_json)
add_dependencies(cli_net_tests flotilla)  # runs it (tests/support/cli.h)
