# Test suite: one GoogleTest binary per engine layer, mirroring the source tree.
include(GoogleTest)

# flotilla_test(name SOURCES ... DEPS ...): a GoogleTest binary registered with CTest.
function(flotilla_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  # The source and ../shared folders come from tests/support/source_paths.h, not from a definition
  # on every test file (which would make each checkout recompile all of them).
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} flotilla::test_support GTest::gtest GTest::gmock
                                        GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  flotilla_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS ${name})
endfunction()

add_subdirectory(support)

foreach(area core spn verify world model fields physics sim planning mission session expect scenarios
             render apps golden layering stats experiment queueing learning plot)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
