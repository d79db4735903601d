# Golden hashes: the final state hash and the trace hash of three short runs (full fidelity,
# planar, a mission) against the values stored in tests/golden/hashes/.
flotilla_test(golden_tests
  SOURCES run_hash_test.cc
  DEPS flotilla::mission flotilla::test_support)
