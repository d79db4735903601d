# Google Benchmark binaries (never part of the test suite; timings are reported, not asserted).
foreach(area spn ptnet verify physics sim mission render queueing)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
