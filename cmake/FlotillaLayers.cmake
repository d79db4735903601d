# The libraries of the layers in cmake/layers.txt: flotilla_library() links each library to exactly
# the libraries its line there names (so the table cannot drift from the build), and refuses a
# library the table does not know or a flotilla:: dependency written by hand.
set(FLOTILLA_LAYER_TABLE ${CMAKE_CURRENT_LIST_DIR}/layers.txt)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${FLOTILLA_LAYER_TABLE})
file(STRINGS ${FLOTILLA_LAYER_TABLE} flotilla_layer_lines REGEX "^[a-z]")
set(FLOTILLA_LAYERS "")
foreach(line IN LISTS flotilla_layer_lines)
  if(NOT line MATCHES "^([a-z_]+) +[^:]+: *(.*)$")
    message(FATAL_ERROR "${FLOTILLA_LAYER_TABLE}: cannot read the line '${line}' "
                        "(expected: name prefixes... : uses...)")
  endif()
  set(layer ${CMAKE_MATCH_1})
  string(STRIP "${CMAKE_MATCH_2}" uses)
  if(uses STREQUAL "-")
    set(uses "")
  endif()
  separate_arguments(uses UNIX_COMMAND "${uses}")
  list(APPEND FLOTILLA_LAYERS ${layer})
  set(FLOTILLA_LAYER_USES_${layer} ${uses})
endforeach()

# flotilla_library(name SOURCES ... PUBLIC_DEPS ... PRIVATE_DEPS ...): a static library
# flotilla_<name> aliased flotilla::<name>, linked PUBLIC to the libraries cmake/layers.txt lets it
# use; the DEPS name third-party targets only. Without SOURCES: a header-only (INTERFACE) library.
function(flotilla_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  if(NOT name IN_LIST FLOTILLA_LAYERS)
    message(FATAL_ERROR "flotilla_library(${name}): no line for '${name}' in ${FLOTILLA_LAYER_TABLE}")
  endif()
  foreach(dep IN LISTS ARG_PUBLIC_DEPS ARG_PRIVATE_DEPS)
    if(dep MATCHES "^flotilla(::|_)")
      message(FATAL_ERROR "flotilla_library(${name}): ${dep} is written by hand; the libraries a "
                          "layer uses come from ${FLOTILLA_LAYER_TABLE}")
    endif()
  endforeach()
  set(uses "")
  foreach(dep IN LISTS FLOTILLA_LAYER_USES_${name})
    list(APPEND uses flotilla_${dep})
  endforeach()
  if(ARG_SOURCES)
    add_library(flotilla_${name} STATIC ${ARG_SOURCES})
    target_include_directories(flotilla_${name} PUBLIC ${PROJECT_SOURCE_DIR})
    target_link_libraries(flotilla_${name} PUBLIC ${uses} ${ARG_PUBLIC_DEPS}
                                           PRIVATE ${ARG_PRIVATE_DEPS})
    flotilla_warnings(flotilla_${name})
  else()
    add_library(flotilla_${name} INTERFACE)
    target_include_directories(flotilla_${name} INTERFACE ${PROJECT_SOURCE_DIR})
    target_link_libraries(flotilla_${name} INTERFACE ${uses} ${ARG_PUBLIC_DEPS})
  endif()
  add_library(flotilla::${name} ALIAS flotilla_${name})
endfunction()
