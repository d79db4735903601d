# The abstract help-queue model: queue ordering, policies, the team model and every closed-form
# oracle within 1 % over long runs.
flotilla_test(queueing_tests
  SOURCES help_queue_test.cc balking_policy_test.cc closed_forms_test.cc team_model_test.cc
          oracles_test.cc
  DEPS flotilla::queueing)
