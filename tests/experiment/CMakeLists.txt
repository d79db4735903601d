# The experiment runner: scenario overrides (--set), experiment files, job expansion, the sweep
# (identical CSVs for any --jobs, shards merged, resume after Ctrl-C), the report, and MPI.
flotilla_test(experiment_tests
  SOURCES ${PROJECT_SOURCE_DIR}/tests/support/fontconfig_leak_suppression.cc
          scenario_overrides_test.cc experiment_loader_test.cc sweep_test.cc cli_experiment_test.cc
          redraw_test.cc
  DEPS flotilla::experiment flotilla::test_support nlohmann_json::nlohmann_json)
add_dependencies(experiment_tests flotilla)  # runs it (tests/support/cli.h)

# The same sweep on 2 MPI ranks over loopback TCP must equal the single-process output byte for
# byte (mpirun as root needs --allow-run-as-root; --oversubscribe for a 1-core runner).
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE)
  add_test(NAME experiment_mpi_2_ranks
           COMMAND ${CMAKE_COMMAND} -DFLOTILLA=$<TARGET_FILE:flotilla>
                   -DMPIEXEC=${MPIEXEC_EXECUTABLE}
                   -DEXPERIMENT=${CMAKE_CURRENT_SOURCE_DIR}/data/small.yaml
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/mpi_work
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/mpi_two_ranks.cmake)
  set_tests_properties(experiment_mpi_2_ranks PROPERTIES LABELS experiment_tests TIMEOUT 300)
endif()
# Under ASan the MPI ranks run with leak detection off: OpenMPI's dlopen'ed components keep
# their state until exit and LeakSanitizer reports them as "<unknown module>", which no
# suppression can name. Address and UB errors are still reported.
if(FLOTILLA_SANITIZE AND TEST experiment_mpi_2_ranks)
  set_tests_properties(experiment_mpi_2_ranks PROPERTIES ENVIRONMENT "LSAN_OPTIONS=detect_leaks=0")
endif()
