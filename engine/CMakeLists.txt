# Engine libraries, one per layer (see docs/architecture.md for who may depend on whom).
add_subdirectory(core)
foreach(layer spn world model fields physics sim planning mission session perf)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
