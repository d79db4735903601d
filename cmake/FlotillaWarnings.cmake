# Per-target warning flags: call flotilla_warnings(target) on every target we own.
function(flotilla_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                           -Wold-style-cast -Wcast-align -Wunused -Woverloaded-virtual
                                           -Wdouble-promotion -Wformat=2)
  if(FLOTILLA_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# flotilla_library(name SOURCES ... DEPS ...): a static library flotilla_<name> aliased flotilla::<name>.
function(flotilla_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(flotilla_${name} STATIC ${ARG_SOURCES})
  add_library(flotilla::${name} ALIAS flotilla_${name})
  target_include_directories(flotilla_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(flotilla_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  flotilla_warnings(flotilla_${name})
endfunction()
