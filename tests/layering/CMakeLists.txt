# The layer rules enforced: every #include of engine/ and render/ against cmake/layers.txt.
flotilla_test(layering_tests
  SOURCES layer_check.cc layering_test.cc
  DEPS flotilla::core)
