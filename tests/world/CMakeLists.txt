# World and scenario loading: fields, includes, data files and one test per error message.
flotilla_test(world_tests
  SOURCES scenario_test_util.cc scenario_load_test.cc include_test.cc current_test.cc
          grid_csv_test.cc world_error_test.cc scenario_error_test.cc data_files_test.cc
          robustness_test.cc limits_error_test.cc
  DEPS flotilla::world flotilla::test_support)
