# libFuzzer targets (FLOTILLA_FUZZ=ON, clang): the plan loader (and a short run of plans that load),
# the PNML importer, the scenario loader, the trace reader and the experiment-file loader.
# The libraries under test get coverage instrumentation and the sanitizers; scripts/fuzz.sh runs them.
set(FLOTILLA_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
foreach(lib flotilla_core flotilla_spn flotilla_world flotilla_trace)
  target_compile_options(${lib} PRIVATE ${FLOTILLA_FUZZ_FLAGS})
endforeach()

# flotilla_fuzzer(<name> <library> [<source>...]): <name>.cc linked with the library it fuzzes; extra
# sources are compiled into the fuzzer itself (instrumented), for a loader whose own library pulls
# in far more than the loader needs.
function(flotilla_fuzzer name lib)
  add_executable(${name} ${name}.cc ${ARGN})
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
# The experiment loader needs only these two files of flotilla_experiment (whose library links the
# whole mission stack) and the world layer's YAML readers and overrides.
flotilla_fuzzer(experiment_loader_fuzzer flotilla::world
  ${PROJECT_SOURCE_DIR}/engine/experiment/experiment_loader.cc
  ${PROJECT_SOURCE_DIR}/engine/experiment/run_record.cc)
