flotilla_test(sim_tests
  SOURCES battery_test.cc controller_loop_test.cc battery_loop_test.cc determinism_test.cc
          trace_test.cc trace_records_test.cc path_tracking_test.cc capsize_test.cc
          guidance_test.cc collision_avoidance_test.cc avoidance_loop_test.cc
          station_keeping_test.cc shore_back_off_test.cc contact_brake_test.cc
  DEPS flotilla::sim flotilla::world flotilla::test_support nlohmann_json::nlohmann_json)
