# Helpers shared by every test folder.
#
# mrslam_add_catch_test(NAME AREA SOURCES... [LIBS ...] [NETNS])
#   Builds a Catch2 binary and registers each TEST_CASE as "AREA.<test case name>" so that
#   `ctest -R '^AREA\.'` selects one area. NETNS runs it inside a private network namespace
#   (tools/netns-run), which every test touching a real LCM URL needs.
#
# mrslam_add_netns_test(NAME COMMAND...)
#   Registers a plain command test inside a private network namespace.

if(MRSLAM_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
  include(Catch)
  add_library(mrslam_catch_session STATIC ${CMAKE_SOURCE_DIR}/tests/catch_session.cc)
  target_link_libraries(mrslam_catch_session PUBLIC Catch2::Catch2)
  add_library(mrslam_catch_main STATIC ${CMAKE_SOURCE_DIR}/tests/catch_main.cc)
  target_link_libraries(mrslam_catch_main PUBLIC mrslam_catch_session)
  add_library(mrslam_catch_main_netns STATIC ${CMAKE_SOURCE_DIR}/tests/catch_main.cc)
  target_link_libraries(mrslam_catch_main_netns PUBLIC mrslam_catch_session)
  target_compile_definitions(mrslam_catch_main_netns PRIVATE
    MRSLAM_NETNS_RUN="${CMAKE_SOURCE_DIR}/tools/netns-run")
endif()

set(MRSLAM_NETNS_RUN ${CMAKE_SOURCE_DIR}/tools/netns-run)
# The real maps and logs (never committed; see the README's "Real data"). Tests read the
# environment's MRSLAM_DATA_DIR at run time first, then this.
if(DEFINED ENV{MRSLAM_DATA_DIR})
  set(MRSLAM_DATA_DIR_DEFAULT "$ENV{MRSLAM_DATA_DIR}")
else()
  get_filename_component(MRSLAM_DATA_DIR_DEFAULT "${CMAKE_SOURCE_DIR}/../shared" ABSOLUTE)
endif()
set(MRSLAM_DATA_DIR "${MRSLAM_DATA_DIR_DEFAULT}" CACHE PATH
  "folder of the real maps/ and logs/ (default ../shared beside the source tree)")
# A test that prints this marker found its data missing: ctest reports it as skipped.
set(MRSLAM_SKIP_REGEX "MRSLAM_SKIPPED:")

function(mrslam_add_catch_test name area)
  cmake_parse_arguments(ARG "NETNS" "" "SOURCES;LIBS" ${ARGN})
  if(ARG_NETNS)
    # This main re-execs the binary inside a private network namespace.
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE mrslam_catch_main_netns ${ARG_LIBS})
  else()
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE mrslam_catch_main ${ARG_LIBS})
  endif()
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    MRSLAM_DATA_DIR="${MRSLAM_DATA_DIR}"
    MRSLAM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    MRSLAM_BINARY_DIR="${CMAKE_BINARY_DIR}")
  catch_discover_tests(${name}
    TEST_PREFIX "${area}."
    # Hidden test cases (tag [.]) are opt-in: their folder registers them by hand under a label.
    TEST_SPEC "~[.]"
    # A test spec that matches no test case (a name CMake split, say) fails instead of passing.
    EXTRA_ARGS -w NoTests
    PROPERTIES TIMEOUT 600 SKIP_REGULAR_EXPRESSION "${MRSLAM_SKIP_REGEX}")
endfunction()

function(mrslam_add_netns_test name)
  add_test(NAME ${name} COMMAND ${MRSLAM_NETNS_RUN} ${ARGN})
  set_tests_properties(${name} PROPERTIES TIMEOUT 600
    SKIP_REGULAR_EXPRESSION "${MRSLAM_SKIP_REGEX}")
endfunction()
