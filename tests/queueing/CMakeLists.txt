# The abstract help-queue model: queue ordering, policies, the team model and every closed-form
# oracle within 1 % over long runs.
flotilla_test(queueing_tests
  SOURCES help_queue_test.cc balking_policy_test.cc closed_forms_test.cc team_model_test.cc
          oracles_test.cc leave_test.cc bn_expression_test.cc
  DEPS flotilla::queueing)

# The commands: `flotilla queue simulate/check`, `learn balking`, `experiment balking` (runs the
# real binary).
flotilla_test(queueing_cli_tests
  SOURCES cli_queue_test.cc cli_figures_test.cc
  DEPS flotilla::test_support nlohmann_json::nlohmann_json)
add_dependencies(queueing_cli_tests flotilla)
