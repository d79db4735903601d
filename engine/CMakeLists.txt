# Engine libraries, one per layer; who may use whom: cmake/layers.txt (docs/architecture.md).
add_subdirectory(core)
foreach(layer spn verify world model fields physics sim planning mission session expect perf stats
              experiment plot queueing learning)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
