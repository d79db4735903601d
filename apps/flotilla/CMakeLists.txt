# The `flotilla` command line. Each cmd_*.cc registers one subcommand (see command_registry.h).
file(GLOB FLOTILLA_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cc)
set(FLOTILLA_EMBEDDED_FILES
  worlds/lake.yaml
  worlds/river.yaml
  worlds/bay.yaml
  worlds/bay_current.csv
  worlds/lake_windy.yaml
  worlds/clv_lake.yaml
  plans/clv_standard.yaml
  plans/clv_interrupts.yaml
  plans/clv_interrupts_reassign.yaml
  plans/clv_dangerous_area.yaml
  plans/connect_station_keep.yaml
  plans/assemble.yaml
  plans/recharge.yaml
  plans/traverse_dangerous_area.yaml
  plans/traverse_area_standalone.yaml
  plans/station_relocate.yaml
  models/airboat/airboat.urdf
  models/airboat/airboat.yaml
  models/airboat/meshes/hull.obj
  models/airboat/meshes/fan_guard.obj
  models/airboat_twin/airboat_twin.urdf
  models/airboat_twin/airboat_twin.yaml)
set(existing_embedded "")
foreach(f ${FLOTILLA_EMBEDDED_FILES})
  if(EXISTS ${PROJECT_SOURCE_DIR}/${f})
    list(APPEND existing_embedded ${f})
  endif()
endforeach()
flotilla_embed(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/embedded_data.cc FILES ${existing_embedded})
add_library(flotilla_embedded STATIC ${CMAKE_CURRENT_BINARY_DIR}/embedded_data.cc)
add_library(flotilla::embedded ALIAS flotilla_embedded)
target_link_libraries(flotilla_embedded PUBLIC flotilla::core)

add_executable(flotilla main.cc cli_options.cc command_registry.cc progress_bar.cc sanitizer_options.cc ${FLOTILLA_COMMAND_SOURCES})
target_link_libraries(flotilla PRIVATE flotilla::embedded CLI11::CLI11 nlohmann_json::nlohmann_json)
foreach(lib spn verify world model fields physics sim planning mission session expect perf render
            render_live stats plot experiment queueing learning balking)
  if(TARGET flotilla_${lib})
    target_link_libraries(flotilla PRIVATE flotilla::${lib})
  endif()
endforeach()
flotilla_warnings(flotilla)
# MPI (OpenMPI, scripts/setup.sh) for `mpirun -np N flotilla experiment`: optional at build time.
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  target_link_libraries(flotilla PRIVATE MPI::MPI_CXX)
  target_compile_definitions(flotilla PRIVATE FLOTILLA_HAVE_MPI=1)
else()
  message(STATUS "MPI not found: `flotilla experiment` runs in one process (no mpirun)")
endif()
