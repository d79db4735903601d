# Embeds data files (default scenario, boat models) into the binary so `flotilla run` works anywhere.
# flotilla_embed(target OUTPUT file.cc FILES rel/path ...): paths relative to the source root, looked up
# at run time as "builtin:rel/path" through flotilla::read_file.
function(flotilla_embed)
  cmake_parse_arguments(ARG "" "OUTPUT" "FILES" ${ARGN})
  set(abs_files "")
  foreach(f ${ARG_FILES})
    list(APPEND abs_files ${PROJECT_SOURCE_DIR}/${f})
  endforeach()
  string(REPLACE ";" "|" files_arg "${ARG_FILES}")
  add_custom_command(
    OUTPUT ${ARG_OUTPUT}
    COMMAND ${CMAKE_COMMAND} -DOUT=${ARG_OUTPUT} -DROOT=${PROJECT_SOURCE_DIR} "-DFILES=${files_arg}"
            -P ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
    DEPENDS ${abs_files} ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
    COMMENT "Embedding data files into ${ARG_OUTPUT}"
    VERBATIM)
endfunction()
