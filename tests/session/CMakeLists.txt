# Session: one run with its outputs, stop request, end reasons, exit statuses and summary.
flotilla_test(session_tests
  SOURCES run_session_test.cc
  DEPS flotilla::session flotilla::test_support nlohmann_json::nlohmann_json)
