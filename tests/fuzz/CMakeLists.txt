# libFuzzer targets (FLOTILLA_FUZZ=ON, clang): the plan loader and, for plans that load, a short run.
# The libraries under test get coverage instrumentation and the sanitizers; scripts/fuzz.sh runs them.
set(FLOTILLA_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
foreach(lib flotilla_core flotilla_spn)
  target_compile_options(${lib} PRIVATE ${FLOTILLA_FUZZ_FLAGS})
endforeach()

add_executable(plan_loader_fuzzer plan_loader_fuzzer.cc)
target_compile_options(plan_loader_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)
target_link_options(plan_loader_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(plan_loader_fuzzer PRIVATE flotilla::spn)
target_include_directories(plan_loader_fuzzer PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(plan_loader_fuzzer PRIVATE FLOTILLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
flotilla_warnings(plan_loader_fuzzer)
