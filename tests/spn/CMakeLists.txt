# spn_tests: the SAMI Petri Net runtime, plan files, validation messages, interrupts, determinism.
flotilla_test(spn_tests
  SOURCES requirement_test.cc rules_test.cc lifecycle_test.cc clv_walkthrough_test.cc
          interrupt_test.cc reassign_test.cc semantics_test.cc semantics_basics_test.cc
          plan_rules_test.cc
          determinism_test.cc validation_test.cc dot_test.cc pnml_test.cc pt_state_space_test.cc
  DEPS flotilla::spn flotilla::test_support)
