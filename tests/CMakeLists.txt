# One folder per area, mirroring the source tree. Each registers its ctest names with its
# area prefix (sim., slam., merge., decide., e2e., tools., reliability., fuzz.).
foreach(area common lcmtypes lcmio launcher sim slam datasets merge nav decide e2e render tools)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
