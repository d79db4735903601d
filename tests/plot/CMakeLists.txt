# The charts of engine/plot: files written, the line chart's band drawn, bad series refused.
flotilla_test(plot_tests
  SOURCES line_chart_test.cc ${PROJECT_SOURCE_DIR}/tests/support/fontconfig_leak_suppression.cc
  DEPS flotilla::plot)
