# End-to-end tests of the `flotilla` command line (runs the real binary).
flotilla_test(cli_tests
  SOURCES cli_run_test.cc cli_plan_test.cc
  DEPS flotilla::sim flotilla::test_support nlohmann_json::nlohmann_json)
add_dependencies(cli_tests flotilla)  # runs it (tests/support/cli.h)
