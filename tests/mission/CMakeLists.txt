# Mission: plans driving simulated boats (physics in the loop), the operator, incidents, loader
# errors.
flotilla_test(mission_tests
  SOURCES mission_alarm_test.cc mission_pullout_test.cc mission_danger_test.cc
          mission_standard_test.cc station_keep_test.cc mission_determinism_test.cc
          mission_loader_error_test.cc boat_proxy_test.cc operator_schedule_test.cc
          mission_observation_test.cc mission_reassign_test.cc simulated_operator_test.cc
          mission_trace_test.cc mission_baseline_keys_test.cc mission_models_test.cc
          battery_reserve_test.cc help_queue_test.cc help_queue_loader_test.cc boat_lost_test.cc
  DEPS flotilla::mission flotilla::session flotilla::test_support nlohmann_json::nlohmann_json)
