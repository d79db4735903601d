# Flotilla: simulator for teams of robotic air-boats running SAMI Petri Net team plans.
cmake_minimum_required(VERSION 3.25)
project(flotilla VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(FLOTILLA_WERROR "Treat compiler warnings as errors" OFF)
option(FLOTILLA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FLOTILLA_BUILD_TESTS "Build the test suite" ON)
option(FLOTILLA_BUILD_BENCH "Build the Google Benchmark binaries" ON)
option(FLOTILLA_FUZZ "Build libFuzzer targets (needs clang)" OFF)

include(cmake/FlotillaWarnings.cmake)
include(cmake/FlotillaDeps.cmake)
include(cmake/FlotillaEmbed.cmake)

if(FLOTILLA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(engine)
add_subdirectory(apps)

if(FLOTILLA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FLOTILLA_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(FLOTILLA_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
