flotilla_test(core_tests
  SOURCES diagnostics_test.cc rng_test.cc yaml_reader_test.cc geometry_test.cc file_io_test.cc
          state_hasher_test.cc
  DEPS flotilla::core)
