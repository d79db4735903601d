# verify_tests: the plan verifier (engine/verify) on the shipped plans and the broken variants of
# data/, the runtime/verifier agreement, counterexample files, PNML export.
# verify_cli_tests: `flotilla plan verify/export/replay` through the binary.
flotilla_test(verify_tests
  SOURCES shipped_plans_test.cc broken_plans_test.cc agreement_test.cc trace_file_test.cc
          pnml_export_test.cc
  DEPS flotilla::verify flotilla::spn flotilla::test_support)
flotilla_test(verify_cli_tests
  SOURCES cli_verify_test.cc
  DEPS flotilla::test_support)
add_dependencies(verify_cli_tests flotilla)  # runs it (tests/support/cli.h)
