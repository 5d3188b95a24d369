# tools/: the multi-host run (tools/multihost-run makes its own network namespaces, root needed).
if(TARGET mrslam-slam AND TARGET mrslam-nav AND TARGET mrslam-merge AND TARGET mrslam-decide)
  mrslam_add_catch_test(multihost_test reliability SOURCES multihost_test.cc
    LIBS nlohmann_json::nlohmann_json)
  add_dependencies(multihost_test mrslam mrslam-sim mrslam-slam mrslam-nav mrslam-merge
    mrslam-decide)
endif()

# The repository carries no copy of the public data and no path of the machine it sits on.
add_test(NAME "tools.repository holds no shared data or machine paths"
  COMMAND ${CMAKE_SOURCE_DIR}/tools/check-no-shared-data ${MRSLAM_DATA_DIR})
set_tests_properties("tools.repository holds no shared data or machine paths" PROPERTIES
  SKIP_REGULAR_EXPRESSION "${MRSLAM_SKIP_REGEX}")
