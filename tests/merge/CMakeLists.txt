# Tests of merge/ (area "merge").
mrslam_add_catch_test(merge_tests merge
  SOURCES
    corner_detector_test.cc
    cylindrical_descriptor_test.cc
    paper_matcher_test.cc
    staged_matcher_test.cc
    structural_walls_test.cc
    feature_matcher_test.cc
    grid_fusion_test.cc
    merger_checkpoint_test.cc
    merger_checkpoint_kill_test.cc
    merger_state_file_test.cc
    multi_map_merger_test.cc
    online_merger_test.cc
    transform_hysteresis_test.cc
    merge_command_test.cc
  LIBS mrslam::merge mrslam::merge_cli mrslam::common ${OpenCV_LIBS}
    nlohmann_json::nlohmann_json ZLIB::ZLIB)
target_include_directories(merge_tests PRIVATE ${CMAKE_SOURCE_DIR})
# The command tests run the standalone tool.
add_dependencies(merge_tests mrslam-merge-tool)
target_compile_definitions(merge_tests PRIVATE
  MRSLAM_MERGE_TOOL="$<TARGET_FILE:mrslam-merge-tool>")

# The online process over LCM, in a private network namespace.
if(TARGET mrslam-merge)
  mrslam_add_catch_test(merge_process_tests merge NETNS
    SOURCES merge_process_test.cc
    LIBS mrslam::merge mrslam::lcmio mrslam::common)
  target_include_directories(merge_process_tests PRIVATE ${CMAKE_SOURCE_DIR})
  add_dependencies(merge_process_tests mrslam-merge)
  target_compile_definitions(merge_process_tests PRIVATE
    MRSLAM_MERGE_PROCESS="$<TARGET_FILE:mrslam-merge>")
endif()

# The `merge:` section reader of the online process.
if(TARGET mrslam_merge_app_config)
  mrslam_add_catch_test(merge_config_tests merge SOURCES merge_config_test.cc
    LIBS mrslam::merge_app_config)
endif()
