mrslam_add_catch_test(launcher_tools_test tools SOURCES monitor_test.cc run_monitor_test.cc
  LIBS mrslam_launcher NETNS)
add_dependencies(launcher_tools_test mrslam mrslam-sim mrslam_lcmtypes_jar mrslam_spy_jar)
mrslam_add_catch_test(launcher_evaluator_test tools SOURCES run_evaluator_test.cc log_maps_test.cc
  laser_coverage_test.cc
  experiment_command_test.cc report_writer_test.cc
  LIBS mrslam_launcher)
if(TARGET mrslam-merge AND TARGET mrslam-slam AND TARGET mrslam-nav AND TARGET mrslam-decide)
  mrslam_add_catch_test(launcher_replay_test tools SOURCES replay_test.cc
    LIBS mrslam::lcmtypes nlohmann_json::nlohmann_json NETNS)
  add_dependencies(launcher_replay_test mrslam mrslam-sim mrslam-slam mrslam-merge mrslam-nav
    mrslam-decide)
endif()
mrslam_add_catch_test(launcher_fault_schedule_test tools SOURCES fault_schedule_test.cc
  process_group_test.cc
  LIBS mrslam_launcher)

# A run that cannot write its output exits non-zero and names the file (root included).
if(TARGET mrslam AND TARGET mrslam-sim)
  mrslam_add_netns_test("tools.run exits non-zero naming an output it cannot write"
    ${CMAKE_CURRENT_SOURCE_DIR}/output_errors_test.sh ${CMAKE_BINARY_DIR}/bin
    ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/output_errors_test)
endif()
