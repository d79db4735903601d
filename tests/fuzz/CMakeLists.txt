# libFuzzer targets (FLOTILLA_FUZZ=ON, clang): the plan loader (and a short run of plans that load),
# the PNML importer, the scenario loader and the trace reader.
# The libraries under test get coverage instrumentation and the sanitizers; scripts/fuzz.sh runs them.
set(FLOTILLA_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
foreach(lib flotilla_core flotilla_spn flotilla_world flotilla_trace)
  target_compile_options(${lib} PRIVATE ${FLOTILLA_FUZZ_FLAGS})
endforeach()

# flotilla_fuzzer(<name> <library>): <name>.cc linked with the library it fuzzes.
function(flotilla_fuzzer name lib)
  add_executable(${name} ${name}.cc)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${name} PRIVATE ${lib})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE FLOTILLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  flotilla_warnings(${name})
endfunction()

flotilla_fuzzer(plan_loader_fuzzer flotilla::spn)
flotilla_fuzzer(pnml_fuzzer flotilla::spn)
flotilla_fuzzer(scenario_loader_fuzzer flotilla::world)
flotilla_fuzzer(trace_reader_fuzzer flotilla::trace)
